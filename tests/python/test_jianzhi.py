"""The jianzhi Python module against the command line it wraps: the same meshes bit for bit,
the same errors, the same files."""
import copy
import json
import os
import subprocess

import numpy as np
import pytest

import jianzhi
from conftest import BINARY, SOURCE

BULL = os.path.join(SOURCE, "examples/cgal_bull.obj")
CAMERA = json.load(open(os.path.join(SOURCE, "examples/bull.scene.json")))["camera"]


def read_obj(path):
    """Vertices (float64, the file's 17 digits read back exactly) and 0-based triangles."""
    v, f = [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("v "):
                v.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                f.append([int(x.split("/")[0]) - 1 for x in line.split()[1:4]])
    return np.array(v, np.float64), np.array(f, np.int64)


def triangle_keys(v, f):
    """The mesh as a sorted array of triangles, each its three corner positions starting at the
    smallest corner (orientation kept): equal for the same triangles in any order."""
    corners = v[f]  # m x 3 x 3
    rows = []
    for tri in corners.tolist():
        k = min(range(3), key=lambda i: tri[i])
        rows.append(tri[k:] + tri[:k])
    rows.sort()
    return np.array(rows)


def sourced_triangle_keys(v, f, source):
    """triangle_keys with each triangle's base face after its corners: equal for the same
    triangles lying in the same base faces, in any order."""
    rows = []
    for tri, src in zip(v[f].tolist(), source.tolist()):
        k = min(range(3), key=lambda i: tri[i])
        rows.append(sum(tri[k:] + tri[:k], []) + [src])
    rows.sort()
    return np.array(rows)


def bull_arrays():
    return read_obj(BULL)


def anchors_on(v, f, count):
    """count surface anchors spread over the bull's side (faces whose normal points to +z)."""
    p = v[f]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n /= np.linalg.norm(n, axis=1)[:, None]
    side = np.where(n[:, 2] > 0.9)[0]
    picks = side[np.linspace(0, len(side) - 1, count + 2).astype(int)[1:-1]]
    return [{"face": int(t), "barycentric": [1 / 3, 1 / 3, 1 / 3]} for t in picks]


def scene(mesh, anchors):
    patterns = ["eye1", "flower", "circular", "eye2"]
    return {"version": 1, "mesh": mesh, "camera": CAMERA, "placements": [
        {"pattern": patterns[i % 4], "anchor": a, "scale": 0.05, "rotation_deg": 15 * i}
        for i, a in enumerate(anchors)]}


def run(*args, check=True):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="module")
def bull():
    v, f = bull_arrays()
    return v, f, anchors_on(v, f, 3)


def write_scene(tmp_path, doc, name="s.scene.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


def test_patterns_is_what_the_cli_lists():
    assert jianzhi.patterns() == json.loads(run("patterns", "--json").stdout)


def test_patterns_without_buildable_ranges_is_the_rest_of_the_schema():
    full = jianzhi.patterns()
    table = jianzhi.patterns(buildable_ranges=False)
    assert all("buildable_at_defaults" in p for p in full)
    assert table == [{k: v for k, v in p.items() if k != "buildable_at_defaults"} for p in full]


def test_read_mesh_gives_the_file_as_written():
    v, f = jianzhi.read_mesh(BULL)
    rv, rf = bull_arrays()
    assert v.dtype == np.float64 and f.dtype == np.int32
    assert np.array_equal(v, rv) and np.array_equal(f, rf)


def test_session_from_arrays_is_apply_bit_for_bit(bull, tmp_path):
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f.astype(np.int32)}, anchors))
    assert all(st["cut"] for st in s.status), s.status
    path = write_scene(tmp_path, scene(BULL, anchors))
    run("apply", path, "-o", tmp_path / "cut.obj")
    cv, cf = read_obj(tmp_path / "cut.obj")
    assert s.vertices.shape == cv.shape and s.faces.shape == cf.shape
    assert np.array_equal(s.vertices, cv)  # every bit: the file has 17 significant digits
    assert np.array_equal(s.faces, cf)
    assert len(s.face_source) == len(cf) and s.face_source.max() < len(f)
    # int64 faces and a scene file give the same
    s64 = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors))
    assert np.array_equal(s64.vertices, s.vertices) and np.array_equal(s64.faces, s.faces)
    sf = jianzhi.Session(str(path))
    assert np.array_equal(sf.vertices, s.vertices) and np.array_equal(sf.faces, s.faces)


def test_status_reports_each_placement(bull):
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors))
    assert len(s.status) == len(anchors) == len(s)
    for st in s.status:
        r = st["report"]
        assert st["cut"] and st["error"] is None
        assert r["loops"] > 0 and r["region_faces"] > 0 and 0.5 < r["area_ratio"] < 2 and r["chart"]
    # the cut has as many new rim vertices as the holes' loops need: one rim per loop, closed mesh
    assert s.rim.dtype == np.uint8 and len(s.rim) == len(s.vertices) and s.rim.sum() > 0
    assert s.anchors == [{"face": a["face"], "barycentric": a["barycentric"]} for a in anchors]


def test_edges_and_corner_edges(bull):
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors))
    faces, edges, corners = s.faces, s.edges, s.corner_edges
    pairs = np.sort(np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
    unique = np.unique(pairs, axis=0)
    assert len(edges) == len(unique) and np.array_equal(np.unique(edges, axis=0), unique)
    assert np.all(edges[:, 0] < edges[:, 1])
    # corner k of face i names the edge from its corner k to corner k + 1
    assert np.array_equal(edges[corners.ravel()], pairs)
    # a closed bull with holes: every edge two faces but the rims'; rim vertices are theirs
    uses = np.bincount(corners.ravel(), minlength=len(edges))
    assert set(np.unique(uses)) == {1, 2}
    assert np.array_equal(np.unique(edges[uses == 1]), np.flatnonzero(s.rim))


def test_live_arrays_are_the_same_triangles(bull):
    v, f, anchors = bull
    doc = scene({"vertices": v, "faces": f}, anchors)
    s = jianzhi.Session(doc)
    for edit in range(3):
        lv, lf, le, lc = s.live_arrays()
        assert lf.dtype == np.int32 and not lv.flags.writeable
        assert len(lf) == len(s.faces) and len(lv) == len(s.vertices)  # welded as apply welds
        assert np.array_equal(triangle_keys(lv, lf), triangle_keys(s.vertices, s.faces))
        pairs = np.sort(np.stack([lf, np.roll(lf, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
        assert np.array_equal(le[lc.ravel()], pairs) and len(le) == len(np.unique(pairs, axis=0))
        assert s.live_arrays()[0].__array_interface__["data"][0] == lv.__array_interface__["data"][0]
        # live_face_source: per live face the base face it lies in, as face_source says of the
        # same triangle in the compacted order
        ls = s.live_face_source()
        assert ls.dtype == np.int32 and len(ls) == len(lf) and not ls.flags.writeable
        assert np.array_equal(sourced_triangle_keys(lv, lf, ls), sourced_triangle_keys(s.vertices, s.faces, s.face_source))
        # live_vertex_source: a base vertex where it is one (the same point), -1 where a cut made it
        vs = s.live_vertex_source()
        assert vs.dtype == np.int32 and len(vs) == len(lv) and not vs.flags.writeable
        kept = vs >= 0
        assert np.array_equal(lv[kept], v[vs[kept]]) and len(np.unique(vs[kept])) == kept.sum()
        assert (~kept).any()
        doc = copy.deepcopy(doc)
        doc["placements"][edit]["scale"] *= 1.2
        s.update(doc)


def test_update_after_an_edit_equals_a_fresh_session(bull):
    v, f, anchors = bull
    doc = scene({"vertices": v, "faces": f}, anchors)
    s = jianzhi.Session(doc)
    edited = copy.deepcopy(doc)
    edited["placements"][1]["scale"] = 0.06
    edited["placements"][2]["params"] = {"n": 5}
    del edited["mesh"]  # update keeps the session's mesh
    stats = s.update(edited)
    assert stats["recut"] >= 2 and stats["kept"] >= 1  # placement 0 stays
    edited["mesh"] = {"vertices": v, "faces": f}
    fresh = jianzhi.Session(edited)
    # the same triangles, every corner bit for bit (the engine's guarantee; the order of the
    # faces an edit re-cut is where the engine put them)
    assert len(s.faces) == len(fresh.faces) and len(s.vertices) == len(fresh.vertices)
    assert np.array_equal(triangle_keys(s.vertices, s.faces), triangle_keys(fresh.vertices, fresh.faces))
    assert not np.array_equal(triangle_keys(s.vertices, s.faces),
                              triangle_keys(jianzhi.Session(doc).vertices, jianzhi.Session(doc).faces))
    # each face still lies in its base face: the source's triangle holds the face's centroid
    c = s.vertices[s.faces].mean(axis=1)
    b = v[f[s.face_source]]
    n = np.cross(b[:, 1] - b[:, 0], b[:, 2] - b[:, 0])
    assert np.all(np.abs(np.einsum("ij,ij->i", c - b[:, 0], n / np.linalg.norm(n, axis=1)[:, None])) < 1e-9)
    # back to the first document: the first mesh again
    s.update(doc)
    first = jianzhi.Session(doc)
    assert np.array_equal(triangle_keys(s.vertices, s.faces), triangle_keys(first.vertices, first.faces))


def test_views_are_read_only_and_stay_valid(bull):
    v, f, anchors = bull
    doc = scene({"vertices": v, "faces": f}, anchors)
    s = jianzhi.Session(doc)
    verts, faces = s.vertices, s.faces
    kept_v, kept_f = verts.copy(), faces.copy()
    assert not verts.flags.writeable and not faces.flags.writeable
    with pytest.raises(ValueError):
        verts[0, 0] = 1.0
    assert s.vertices.__array_interface__["data"][0] == verts.__array_interface__["data"][0]  # a view, no copy
    doc2 = copy.deepcopy(doc)
    doc2["placements"][0]["scale"] = 0.07
    s.update(doc2)
    del s  # the arrays keep their snapshot alive
    assert np.array_equal(verts, kept_v) and np.array_equal(faces, kept_f)


def test_errors_carry_key_path_and_class(bull, tmp_path):
    v, f, anchors = bull
    doc = scene({"vertices": v, "faces": f}, anchors)
    bad = copy.deepcopy(doc)
    bad["placements"][1]["scale"] = -1
    with pytest.raises(jianzhi.InputError) as e:
        jianzhi.Session(bad)
    assert e.value.key == "placements[1].scale" and e.value.exit_code == 2 and e.value.error_class == "user"
    assert isinstance(e.value, ValueError) and isinstance(e.value, jianzhi.Error)
    # the same message as the command line for the same file
    bad["mesh"] = BULL
    path = write_scene(tmp_path, bad)
    with pytest.raises(jianzhi.InputError) as ef:
        jianzhi.Session(str(path))
    cli = run("apply", path, "-o", tmp_path / "x.obj", check=False)
    assert cli.returncode == ef.value.exit_code == 2
    assert ef.value.message in cli.stderr
    assert ef.value.key == "placements[1].scale"
    for mesh, key in [({"vertices": v[:, :2], "faces": f}, "mesh.vertices"),
                      ({"vertices": v, "faces": f + len(v)}, "mesh.faces[0]"),
                      ({"vertices": v, "faces": f.astype(float)}, "mesh.faces"),
                      ({"faces": f}, "mesh.vertices")]:
        with pytest.raises(jianzhi.InputError) as em:
            jianzhi.Session(scene(mesh, anchors))
        assert em.value.key == key, em.value.message
    with pytest.raises(jianzhi.InputError) as eu:
        jianzhi.Session({**doc, "placements": [{"pattern": "eye1", "anchor": anchors[0], "colour": 1}]})
    assert eu.value.key == "placements[0].colour"


def test_a_failed_strict_update_leaves_the_session(bull):
    v, f, anchors = bull
    doc = scene({"vertices": v, "faces": f}, anchors)
    s = jianzhi.Session(doc)
    before_v, before_f, before_status = s.vertices.copy(), s.faces.copy(), s.status
    huge = copy.deepcopy(doc)
    huge["placements"][2]["scale"] = 50.0
    with pytest.raises(jianzhi.InputError) as e:
        s.update(huge)
    assert e.value.key == "placements[2]" and "placement 2" in e.value.message
    # the same mesh (same triangles, bit for bit; the engine may have re-cut them in another order)
    assert np.array_equal(triangle_keys(s.vertices, s.faces), triangle_keys(before_v, before_f))
    assert s.status == before_status
    # keep_going: the others are cut, the one that cannot be is reported
    s.update(huge, keep_going=True)
    assert s.keep_going and [st["cut"] for st in s.status] == [True, True, False]
    assert s.status[2]["error"]


def test_closest_anchor_and_anchor_point_agree(bull):
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors))
    rng = np.random.default_rng(3)
    for t in rng.integers(0, len(f), 20):
        w = rng.dirichlet([2, 2, 2])
        p = w @ v[f[t]]
        a = s.closest_anchor(p)
        assert a["distance"] < 1e-12
        assert np.allclose(s.anchor_point(a), p, atol=1e-12)
    with pytest.raises(jianzhi.InputError):
        s.anchor_point({"face": len(f)})


def test_update_refuses_another_mesh(bull):
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors))
    with pytest.raises(jianzhi.InputError) as e:
        s.update(scene({"vertices": v * 2, "faces": f}, anchors))
    assert e.value.key == "mesh"


def test_exports_match_apply(bull, tmp_path):
    v, f, anchors = bull
    path = write_scene(tmp_path, scene(BULL, anchors))
    s = jianzhi.Session(str(path))
    run("apply", path, "-o", tmp_path / "cli.obj", "--svg", tmp_path / "cli_svg")
    s.export(tmp_path / "py.obj")
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    for ext in ("ply", "glb", "gltf"):
        run("apply", path, "-o", tmp_path / f"cli.{ext}")
        s.export(str(tmp_path / f"py.{ext}"))
        if ext != "gltf":  # a .gltf names its .bin, which differs with the file name
            assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes(), ext
    written = s.export_cut_svgs(tmp_path / "py_svg")
    names = sorted(os.listdir(tmp_path / "cli_svg"))
    assert sorted(os.path.basename(w) for w in written) == names and len(names) == len(anchors)
    for n in names:
        assert (tmp_path / "py_svg" / n).read_bytes() == (tmp_path / "cli_svg" / n).read_bytes()
    with pytest.raises(jianzhi.InputError):
        s.export(BULL)  # never over an input
    with pytest.raises(jianzhi.InputError):
        s.export(tmp_path / "x.stl")


def test_render_and_pick_match_the_cli(bull, tmp_path):
    v, f, anchors = bull
    path = write_scene(tmp_path, {**scene(BULL, anchors[:1]), "look": {"style": "paper"}})
    run("render", path, "-o", tmp_path / "cli.png")
    jianzhi.render(str(path), tmp_path / "py.png")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    img = jianzhi.render(str(path))
    assert img.shape == (CAMERA["height"], CAMERA["width"], 4) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 10  # a picture, not a blank
    px = (640, 360)
    hit = jianzhi.pick(str(path), px)
    cli = json.loads(run("pick", BULL, "--pixel", "640,360", "--camera", path, "--json").stdout)
    assert hit["triangle"] == cli["triangle"]
    assert np.allclose(hit["barycentric"], cli["barycentric"], atol=1e-8)
    # a pixel anchor is resolved to the anchor pick gives
    doc = scene(BULL, anchors[:1])
    doc["placements"][0]["anchor"] = {"pixel": list(px)}
    s = jianzhi.Session(write_scene(tmp_path, doc, "p.scene.json"))
    assert s.anchors[0]["face"] == hit["anchor"]["face"]
    assert np.allclose(s.anchors[0]["barycentric"], hit["anchor"]["barycentric"], atol=1e-12)
    with pytest.raises(jianzhi.InputError) as e:
        jianzhi.pick(str(path), (2, 2))
    assert e.value.code == "pixel on background"


def test_docstrings_everywhere():
    assert jianzhi.__doc__ and jianzhi.Session.__doc__
    for name in ("patterns", "read_mesh", "pick", "render", "pattern_outline"):
        assert getattr(jianzhi, name).__doc__, name
    for name in ("update", "vertices", "faces", "face_source", "status", "export", "export_cut_svgs",
                 "render", "closest_anchor", "rim", "anchors", "live_arrays", "live_face_source",
                 "live_vertex_source"):
        assert getattr(jianzhi.Session, name).__doc__, name
    stub = os.path.join(os.path.dirname(jianzhi.__file__), "jianzhi.pyi")
    assert os.path.exists(stub)
    text = open(stub).read()
    for name in ("class Session", "def patterns", "def pick", "def render", "def read_mesh", "class InputError"):
        assert name in text


def test_the_stub_names_everything_the_module_has():
    text = open(os.path.join(os.path.dirname(jianzhi.__file__), "jianzhi.pyi")).read()
    for name in dir(jianzhi):
        if not name.startswith("_"):
            assert f"def {name}(" in text or f"class {name}(" in text or f"class {name}:" in text, name
    session = text[text.index("class Session"):]
    for name in dir(jianzhi.Session):
        if not name.startswith("_"):
            assert f"def {name}(" in session, "Session." + name


def test_every_error_the_module_raises_names_its_key_and_class(bull, tmp_path):
    """Errors the module's own checks raise carry the key path in their context (not parsed
    back out of the message) and the class of the command line's exit status."""
    v, f, anchors = bull
    s = jianzhi.Session(scene({"vertices": v, "faces": f}, anchors[:1]))
    cases = [
        (lambda: s.anchor_point({"face": len(f)}), "anchor.face"),
        (lambda: s.anchor_point({"barycentric": [1, 0, 0]}), "anchor"),
        (lambda: s.anchor_point({"face": 0, "barycentric": [1, 0]}), "anchor.barycentric"),
        (lambda: s.closest_anchor([0, 0]), "point"),
        (lambda: s.export_cut_svgs(tmp_path / "svg", mm_per_unit=0), "mm_per_unit"),
        (lambda: s.update(scene({"vertices": v + 1, "faces": f}, anchors[:1])), "mesh"),
        (lambda: jianzhi.pattern_outline("eye9"), "pattern"),
        (lambda: jianzhi.pattern_outline("eye1", {"l_e": 99}), "params"),
        (lambda: jianzhi.pattern_outline("eye1", {"l_e": "long"}), "params.l_e"),
        (lambda: jianzhi.pick(write_scene(tmp_path, scene(BULL, anchors[:1])), (-1, 5)), "pixel"),
        (lambda: jianzhi.pick(write_scene(tmp_path, scene(BULL, anchors[:1])), (1,)), "pixel"),
    ]
    for call, key in cases:
        with pytest.raises(jianzhi.InputError) as e:
            call()
        assert e.value.key == key, (key, e.value.message)
        assert e.value.error_class == "user" and e.value.exit_code == 2 and e.value.code == "invalid argument"
        assert key.split(".")[-1] in e.value.message  # the message names it too
    with pytest.raises(jianzhi.InputError) as e:
        jianzhi.pick(write_scene(tmp_path, scene(BULL, anchors[:1])), (2, 2))
    assert e.value.key is None and e.value.code == "pixel on background"


def test_pattern_outline_is_the_patterns_loops():
    loops = jianzhi.pattern_outline("eye1")
    assert len(loops) >= 2 and all(l.ndim == 2 and l.shape[1] == 2 and len(l) >= 3 for l in loops)
    wider = jianzhi.pattern_outline("eye1", {"l_e": 1.5})
    assert np.ptp(np.concatenate(wider)[:, 0]) > 1.2 * np.ptp(np.concatenate(loops)[:, 0])
    # the same loops the scene cuts: an eye's outline spans its pattern radius at scale 1
    assert np.linalg.norm(np.concatenate(loops), axis=1).max() < 2.0
