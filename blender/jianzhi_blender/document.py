"""The document on an object and the live cut: Blender properties -> scene dict ->
jianzhi.Session.update -> the object's mesh.

An object jianzhi decorates keeps its original mesh (obj.jianzhi.base_mesh, a copy with a fake
user) and shows the cut result in obj.data. The document is a function of the object's
properties, so whatever changes them (the panel, a script, keyframes, drivers, undo) brings the
mesh up to date through the same rebuild(); the engine re-cuts only the placements that changed.
"""
import json
import time
import uuid

import bpy
import numpy as np

from . import attributes, schema
from .core import jianzhi

# Per object (obj.jianzhi.uid): its session and what it last cut. Not saved: a session is made
# again from the base mesh and the document when a file is opened.
_live = {}
_suspended = 0
SCENE_PROP = "jianzhi_scene"  # the scene JSON on the object (custom property)
# Whether the cut mesh takes the base mesh's UVs, smooth flags, materials, weights and
# attributes (attributes.py); off only to measure what that costs (bench/blender_live.py).
carry_attributes = True


class _Live:
    def __init__(self):
        self.session = None
        self.base = None        # (vertices float64 n x 3, triangles int32 m x 3) of the base mesh
        self.key = None         # the JSON of the document last cut
        self.timings = {}
        self.attributes = None  # attributes.BaseAttributes of the base mesh, read on first use
        self.owner = None       # the name of the object the uid belongs to (see live)


class suspended:
    """No rebuild while many properties change at once (import, place); rebuild after."""

    def __enter__(self):
        global _suspended
        _suspended += 1

    def __exit__(self, *exc):
        global _suspended
        _suspended -= 1


def forget_all():
    _live.clear()


def forget(obj):
    _live.pop(obj.jianzhi.uid, None)


def live(obj):
    """obj's session state. A duplicate (Shift+D, obj.copy()) comes with its original's uid and
    base mesh: the first time it is seen here while the original still holds that uid, it gets
    a uid, a base mesh and (after a linked duplicate) a cut mesh of its own."""
    jz = obj.jianzhi
    if not jz.uid:
        jz.uid = uuid.uuid4().hex
    lv = _live.get(jz.uid)
    if lv is not None and lv.owner != obj.name:
        other = bpy.data.objects.get(lv.owner) if lv.owner else None
        if other is not None and other.as_pointer() != obj.as_pointer() and other.jianzhi.uid == jz.uid:
            _separate(obj, other)
            lv = None
        else:
            lv.owner = obj.name  # renamed, or the original is gone: obj holds the uid now
    if lv is None:
        lv = _live[jz.uid] = _Live()
        lv.owner = obj.name
    return lv


def live_timings(obj):
    """The timings of obj's last rebuild ({} if none), changing nothing (for drawing)."""
    lv = _live.get(obj.jianzhi.uid) if obj.jianzhi.uid else None
    return lv.timings if lv is not None else {}


def _separate(obj, original):
    """obj, a copy of original, takes its own uid, base mesh and cut mesh where it shares them."""
    jz = obj.jianzhi
    jz.uid = uuid.uuid4().hex
    base = jz.base_mesh
    if base is not None and original.jianzhi.base_mesh is not None and \
            base.as_pointer() == original.jianzhi.base_mesh.as_pointer():
        own = base.copy()
        own.name = obj.data.name + ".jianzhi_base"
        own.use_fake_user = True
        jz.base_mesh = own
    if obj.data is not None and original.data is not None and obj.data.as_pointer() == original.data.as_pointer():
        obj.data = obj.data.copy()


# --- the base mesh --------------------------------------------------------------------------

def mesh_triangles(me):
    """(vertices float64 n x 3, triangles int32 m x 3) of a Blender mesh in local coordinates:
    Blender's own triangulation (loop_triangles), so that face i of the document is triangle i."""
    me.calc_loop_triangles()
    v = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", v)
    t = np.empty(len(me.loop_triangles) * 3, np.int32)
    me.loop_triangles.foreach_get("vertices", t)
    return v.reshape(-1, 3).astype(np.float64), t.reshape(-1, 3)


def base_arrays(obj):
    lv = live(obj)
    if lv.base is None:
        lv.base = mesh_triangles(obj.jianzhi.base_mesh)
    return lv.base


def default_camera(obj):
    """A camera on the base mesh, Blender's Z up: it sets the patterns' "up" (screen up)."""
    v, _ = base_arrays(obj)
    lo, hi = v.min(axis=0), v.max(axis=0)
    centre = (lo + hi) / 2
    diag = float(np.linalg.norm(hi - lo)) or 1.0
    eye = centre + np.array([0.0, -2.2 * diag, 0.4 * diag])
    return {"eye": eye.tolist(), "target": centre.tolist(), "up": [0, 0, 1], "fov_deg": 30,
            "width": 1280, "height": 720, "near": 0.05 * diag, "far": 6 * diag}


def enable(obj):
    """Makes obj a jianzhi object: keeps its mesh as the base, shows the cut in obj.data."""
    jz = obj.jianzhi
    if jz.enabled:
        return
    base = obj.data.copy()
    base.name = obj.data.name + ".jianzhi_base"
    base.use_fake_user = True
    jz.base_mesh = base
    jz.enabled = True
    live(obj)
    if not jz.camera_json:
        jz.camera_json = json.dumps(default_camera(obj))


def restore_original(obj):
    """Removes jianzhi's data from obj: the original mesh comes back as it was."""
    jz = obj.jianzhi
    if not jz.enabled:
        return
    cut, base = obj.data, jz.base_mesh
    name = cut.name
    forget(obj)
    from . import material
    material.remove_rim(obj)
    if base is not None:
        obj.data = base
        base.use_fake_user = False
        if cut.users == 0:
            bpy.data.meshes.remove(cut)
        base.name = name
    _clear(obj)


def bake(obj):
    """Keeps the cut as a plain mesh and removes jianzhi's data (the base mesh included)."""
    jz = obj.jianzhi
    if not jz.enabled:
        return
    base = jz.base_mesh
    forget(obj)
    _clear(obj)
    if base is not None and base.users <= 1:
        base.use_fake_user = False
        bpy.data.meshes.remove(base)


def _clear(obj):
    jz = obj.jianzhi
    with suspended():
        if obj.animation_data and obj.animation_data.action:
            act = obj.animation_data.action
            for fc in [fc for fc in act.fcurves if fc.data_path.startswith("jianzhi.")]:
                act.fcurves.remove(fc)
        jz.placements.clear()
        jz.base_mesh = None
        jz.enabled = False
        jz.camera_json = ""
        jz.look_json = ""
        jz.report = ""
    if SCENE_PROP in obj:
        del obj[SCENE_PROP]


# --- the document ---------------------------------------------------------------------------

def _anchor(a):
    return {"face": int(a.face), "barycentric": [float(x) for x in a.barycentric]}


def placement_dict(p):
    pattern = p.pattern
    d = {"pattern": pattern,
         "params": {q["name"]: getattr(p, schema.param_prop(pattern, q["name"])) for q in schema.params_of(pattern)},
         "anchor": _anchor(p.anchor), "scale": float(p.scale), "rotation_deg": float(p.rotation_deg)}
    extra = json.loads(p.extra_json or "{}")
    region = dict(extra.pop("region", {}))
    if p.region_mode != "circle" or p.region_k != 1.5 or region:
        region["mode"] = p.region_mode
        if p.region_mode == "circle":  # the scene reader takes k with a circle only
            region["k"] = float(p.region_k)
        elif p.region_mode == "strip":
            if p.region_width > 0:
                region["width"] = float(p.region_width)
            region["curve"] = [_anchor(a) for a in p.curve]
        elif p.region_mode == "boundary":
            region["boundary"] = [_anchor(a) for a in p.boundary]
        d["region"] = region
    if p.mirror:
        d["mirror"] = {"plane": p.mirror_plane}
        if p.mirror_plane == "principal":
            d["mirror"]["axis"] = int(p.mirror_axis)
        elif p.mirror_plane == "given":
            d["mirror"]["point"] = [float(x) for x in p.mirror_point]
            d["mirror"]["normal"] = [float(x) for x in p.mirror_normal]
    d.update(extra)
    return d


def document(obj, mesh=None):
    """The scene dict of obj's document. mesh: what "mesh" says (left out by default: the
    session keeps its base mesh)."""
    jz = obj.jianzhi
    doc = {"version": 1, "camera": json.loads(jz.camera_json) if jz.camera_json else default_camera(obj),
           "placements": [placement_dict(p) for p in jz.placements]}
    if jz.look_json:
        doc["look"] = json.loads(jz.look_json)
    if mesh is not None:
        doc["mesh"] = mesh
    return doc


def set_placement(p, d):
    """Fills placement p from a scene file's placement dict (its anchors surface points)."""
    p.pattern = d["pattern"]
    for name, value in d.get("params", {}).items():
        prop = schema.param_prop(d["pattern"], name)
        if hasattr(p, prop):
            setattr(p, prop, value)
    a = d.get("anchor", {})
    if "face" in a:
        p.anchor.face = a["face"]
        p.anchor.barycentric = a.get("barycentric", (1 / 3, 1 / 3, 1 / 3))
    p.scale = d.get("scale", 1.0)
    p.rotation_deg = d.get("rotation_deg", 0.0)
    region = dict(d.get("region", {}))
    p.region_mode = region.pop("mode", "circle")
    p.region_k = region.pop("k", 1.5)
    p.region_width = region.pop("width", 0.0)
    for key, coll in (("curve", p.curve), ("boundary", p.boundary)):
        coll.clear()
        for q in region.pop(key, []):
            item = coll.add()
            item.face = q["face"]
            item.barycentric = q.get("barycentric", (1 / 3, 1 / 3, 1 / 3))
    m = d.get("mirror")
    p.mirror = m is not None
    if m:
        # As the scene reader: no "plane" but a "normal" is a given plane.
        p.mirror_plane = m.get("plane") or ("given" if "normal" in m else "auto")
        p.mirror_axis = m.get("axis", 0)
        if p.mirror_plane == "given":
            p.mirror_point = m["point"]
            p.mirror_normal = m["normal"]
    extra = {k: v for k, v in d.items()
             if k not in ("pattern", "params", "anchor", "scale", "rotation_deg", "region", "mirror")}
    if region:
        extra["region"] = region  # keys the panel does not show (distance, seed)
    p.extra_json = json.dumps(extra)


# --- the live cut ---------------------------------------------------------------------------

def placement_changed(p):
    if _suspended:
        return
    obj = p.id_data
    if isinstance(obj, bpy.types.Object) and obj.jianzhi.enabled:
        rebuild(obj)


def session(obj):
    lv = live(obj)
    if lv.session is None:
        v, f = base_arrays(obj)
        lv.session = jianzhi.Session(document(obj, mesh={"vertices": v, "faces": f}), keep_going=True)
        lv.key = None
    return lv.session


def rebuild(obj, force=False):
    """Brings obj's mesh to its document: Session.update (only what changed is re-cut), then
    the cut mesh into obj.data. Returns the timings {"doc", "cut", "transfer"} in ms, or None
    when nothing changed."""
    jz = obj.jianzhi
    if not jz.enabled or jz.base_mesh is None:
        return None
    lv = live(obj)
    t0 = time.perf_counter()
    doc = document(obj)
    key = json.dumps(doc, sort_keys=True)
    if key == lv.key and not force:
        return None
    t1 = time.perf_counter()
    try:
        if lv.session is None:
            session(obj)
        else:
            lv.session.update(doc)
    except jianzhi.Error as e:
        jz.report = e.message
        lv.key = key
        return None
    t2 = time.perf_counter()
    carried = [0.0]

    def carry(me):
        c0 = time.perf_counter()
        if lv.attributes is None:
            lv.attributes = attributes.BaseAttributes(jz.base_mesh, base_arrays(obj)[1])
        attributes.transfer(obj, me, lv.attributes, *base_arrays(obj), lv.session)
        carried[0] = (time.perf_counter() - c0) * 1e3

    steps = {}
    write_mesh(obj.data, lv.session, carry if carry_attributes else None, steps)
    t3 = time.perf_counter()
    lv.key = key
    statuses = lv.session.status
    with suspended():
        for p, st in zip(jz.placements, statuses):
            text = _status_text(st)
            if p.status != text:
                p.status = text
        cut = sum(1 for st in statuses if st["cut"])
        report = f"{cut} of {len(statuses)} placements cut"
        if jz.report != report:
            jz.report = report
        # compact: an indent would take json's Python encoder (docs/blender.md, Speed)
        scene_json = json.dumps({**doc, "mesh": jz.base_mesh.name}, sort_keys=True)
        if obj.get(SCENE_PROP) != scene_json:
            obj[SCENE_PROP] = scene_json
    t4 = time.perf_counter()
    lv.timings = {"doc": (t1 - t0) * 1e3, "cut": (t2 - t1) * 1e3, "transfer": (t3 - t2) * 1e3,
                  "attributes": carried[0], "engine": lv.session.last_update["ms"],
                  "status": (t4 - t3) * 1e3, "steps": steps}
    return lv.timings


def _status_text(st):
    if not st["cut"]:
        return "not cut: " + (st["error"] or "")
    r = st["report"]
    return f"cut: {r['loops']} loops, region {r['region_faces']} faces, area ratio {r['area_ratio']:.3f}, {r['chart']}"


class _Steps:
    """Times the steps of write_mesh into a dict (or nothing without one)."""

    def __init__(self, into):
        self.into = into
        self.t = time.perf_counter()

    def __call__(self, name):
        if self.into is not None:
            t = time.perf_counter()
            self.into[name] = self.into.get(name, 0.0) + (t - self.t) * 1e3
            self.t = t


_ranges = {}


def _steps(m):
    r = _ranges.get(m)
    if r is None:
        r = (np.arange(0, 3 * m, 3, dtype=np.int32), np.full(m, 3, np.int32))
        _ranges.clear()
        _ranges[m] = r
    return r


_layout = None  # how Blender 3.4's loops and edges lie in memory, learned once (_raw_layout)


def _raw_layout():
    """Blender up to 3.5 keeps a mesh's loops as (vertex, edge) int pairs, its edges as 12-byte
    records (v1, v2, then crease, bevel weight and flags) and its polygons as 12-byte records
    (loop start, loop total, flags), and foreach_set takes them one item at a time. Checked here
    on a small mesh against foreach_get, with the record tail calc_edges writes: when anything
    differs, None, and write_mesh keeps to the API."""
    global _layout
    if _layout is not None:
        return _layout or None
    _layout = False
    if bpy.app.version >= (3, 6, 0):
        return None
    import ctypes
    me = bpy.data.meshes.new("jianzhi layout probe")
    try:
        me.vertices.add(4)
        me.vertices.foreach_set("co", np.array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], np.float32))
        me.loops.add(6)
        me.loops.foreach_set("vertex_index", np.array([0, 1, 2, 2, 1, 3], np.int32))
        me.polygons.add(2)
        me.polygons.foreach_set("loop_start", np.array([0, 3], np.int32))
        me.polygons.foreach_set("loop_total", np.array([3, 3], np.int32))
        me.update(calc_edges=True)
        if me.loops[1].as_pointer() - me.loops[0].as_pointer() != 8 or \
                me.edges[1].as_pointer() - me.edges[0].as_pointer() != 12 or \
                me.polygons[1].as_pointer() - me.polygons[0].as_pointer() != 12:
            return None
        # polygons: (loop start, loop total, then an int16 Blender 3.4 no longer uses (the material
        # index is an attribute), the flags byte and a pad byte), smooth shading the flags' bit 0:
        # seen from fresh polygons, then one smooth
        polys = _raw(me.polygons, 2, 3)
        fresh = polys.copy()
        me.polygons.foreach_set("use_smooth", np.array([True, False]))
        smooth = polys.copy()
        if not (np.array_equal(fresh[:, :2], [[0, 3], [3, 3]]) and np.array_equal(fresh[:, 2], [0, 0]) and
                np.array_equal(smooth[:, 2], [1 << 16, 0])):
            return None
        loops = np.ctypeslib.as_array((ctypes.c_int32 * 12).from_address(me.loops[0].as_pointer())).reshape(6, 2)
        raw = np.ctypeslib.as_array((ctypes.c_int32 * (3 * len(me.edges))).from_address(me.edges[0].as_pointer()))
        raw = raw.reshape(-1, 3)
        lv, le = np.empty(6, np.int32), np.empty(6, np.int32)
        me.loops.foreach_get("vertex_index", lv)
        me.loops.foreach_get("edge_index", le)
        ev = np.empty(2 * len(me.edges), np.int32)
        me.edges.foreach_get("vertices", ev)
        if not (np.array_equal(loops[:, 0], lv) and np.array_equal(loops[:, 1], le) and
                np.array_equal(raw[:, :2].ravel(), ev) and len(np.unique(raw[:, 2])) == 1):
            return None
        _layout = {"edge_tail": int(raw[0, 2])}
    finally:
        bpy.data.meshes.remove(me)
    return _layout


def _raw(collection, count, ints):
    import ctypes
    return np.ctypeslib.as_array((ctypes.c_int32 * (count * ints)).from_address(collection[0].as_pointer())).reshape(
        count, ints)


def write_mesh(me, s, carry=None, steps=None):
    """The session's cut mesh into Blender mesh me without a Python object per element, from
    Session.live_arrays (the live mesh as the engine holds it, no compaction): the vertices
    through foreach_set's buffer path (converted once to Blender's float32), the polygons,
    loops and edges written into Blender's arrays where _raw_layout knows them, else through
    foreach_set and calc_edges. carry(me), when given, writes the rest (the
    base mesh's attributes) before the one me.update(). steps: a dict that gets each step's
    milliseconds (for bench/blender_live.py)."""
    clock = _Steps(steps)
    v, f, edges, corner_edges = s.live_arrays()
    clock("live_arrays")
    n, m = len(v), len(f)
    me.clear_geometry()
    clock("clear")
    me.vertices.add(n)
    me.loops.add(3 * m)
    me.polygons.add(m)
    clock("add")
    me.vertices.foreach_set("co", v.astype(np.float32).ravel())
    starts, totals = _steps(m)
    layout = _raw_layout() if m > 0 else None
    if layout is None:
        me.polygons.foreach_set("loop_start", starts)
        if not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly:  # derived from loop_start in 4.0
            me.polygons.foreach_set("loop_total", totals)
    else:  # foreach_set takes them one item at a time
        polys = _raw(me.polygons, m, 3)
        polys[:, 0] = starts
        polys[:, 1] = totals
        polys[:, 2] = 0  # flat: attributes.transfer writes the smooth flags (raw_polygons)
    clock("vertices_polygons")
    if layout is None:
        me.loops.foreach_set("vertex_index", f.ravel())
        if carry is not None:
            carry(me)
        me.update(calc_edges=True)
        return
    me.edges.add(len(edges))
    loops = _raw(me.loops, 3 * m, 2)
    loops[:, 0] = f.ravel()
    loops[:, 1] = corner_edges.ravel()
    raw_edges = _raw(me.edges, len(edges), 3)
    raw_edges[:, :2] = edges
    raw_edges[:, 2] = layout["edge_tail"]
    clock("loops_edges")
    if carry is not None:
        carry(me)
        clock("attributes")
    me.update()
    clock("update")


def raw_polygons(me):
    """me's polygons as m x 3 int32 in place (loop start, loop total, flags << 16) where
    _raw_layout knows them, else None."""
    if len(me.polygons) == 0 or _raw_layout() is None:
        return None
    return _raw(me.polygons, len(me.polygons), 3)


def all_objects():
    return [o for o in bpy.data.objects if o.type == "MESH" and o.jianzhi.enabled]
