"""The Blender add-on, headless (run by run_blender.py: blender -b --factory-startup --python
THIS -- ZIP JIANZHI_BINARY OUTDIR): install the zip, enable it, import the bull, place an eye at a
surface point, read the evaluated mesh's boundary loops, change a parameter, undo, keyframe a
parameter and step frames, export the scene and cut it with the command line to the same
triangles, render a frame with the paper material (Cycles on the CPU), restore the original;
then a smooth, UV-mapped sphere keeps its UVs, weights and attributes on the cut, and a
duplicate of it has a document of its own.
Any failed check raises: Blender exits with status 1 (--python-exit-code)."""
import json
import os
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_check import binary, check, out, source, zip_path  # noqa: E402


def evaluated_arrays(obj):
    dg = bpy.context.evaluated_depsgraph_get()
    me = obj.evaluated_get(dg).to_mesh()
    v = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", v)
    me.calc_loop_triangles()
    t = np.empty(len(me.loop_triangles) * 3, np.int32)
    me.loop_triangles.foreach_get("vertices", t)
    obj.evaluated_get(dg).to_mesh_clear()
    return v.reshape(-1, 3), t.reshape(-1, 3)


def triangle_keys(v, f):
    """The triangles as a sorted list of corner positions, each starting at its smallest corner
    (orientation kept): the same for the same triangles in any order (the engine's guarantee:
    an edited document gives a fresh cut's triangles, in the order its edits left them)."""
    rows = []
    for tri in v[f].tolist():
        k = min(range(3), key=lambda i: tri[i])
        rows.append(tri[k:] + tri[:k])
    rows.sort()
    return rows


def boundary_loops(obj):
    """(number of boundary loops, their total length) of obj's evaluated mesh."""
    v, t = evaluated_arrays(obj)
    e = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    keys, counts = np.unique(e[:, 0].astype(np.int64) * len(v) + e[:, 1], return_counts=True)
    b = keys[counts == 1]
    a, c = b // len(v), b % len(v)
    parent = {}

    def find(x):
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for x, y in zip(a.tolist(), c.tolist()):
        parent[find(x)] = find(y)
    loops = len({find(x) for x in parent})
    return loops, float(np.linalg.norm(v[a] - v[c], axis=1).sum())


# install and enable the zip, as Preferences > Add-ons > Install does
bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
bpy.ops.preferences.addon_enable(module="jianzhi_blender")
check(hasattr(bpy.ops.jianzhi, "place") and hasattr(bpy.types.Object, "jianzhi"), "the add-on is enabled")
import jianzhi_blender  # noqa: E402
from jianzhi_blender import document  # noqa: E402
from jianzhi_blender.core import jianzhi  # noqa: E402
check(jianzhi.__file__.startswith(os.path.dirname(jianzhi_blender.__file__)), "the zip carries the jianzhi module")

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
bpy.ops.wm.obj_import(filepath=os.path.join(source, "examples/cgal_bull.obj"))
bull = bpy.context.selected_objects[0]
name = bull.name  # undo replaces the Python objects: find it again by name
bpy.context.view_layer.objects.active = bull
original = len(bull.data.polygons)
check(boundary_loops(bull)[0] == 0, f"the bull comes in closed ({original} faces)")

# place an eye at a surface point: where a ray from the side meets the bull's flank
hit, point, _, _, _, _ = bpy.context.scene.ray_cast(bpy.context.evaluated_depsgraph_get(),
                                                    (0.05, -3.0, 0.0), (0.0, 1.0, 0.0))
check(hit, f"a ray from the side meets the flank at {tuple(round(x, 3) for x in point)}")
bpy.ops.jianzhi.place(pattern="eye1", location=tuple(point), scale=0.05, rotation=10, params_json='{"r_e": 0.12}')
jz = bull.jianzhi
check(jz.enabled and len(jz.placements) == 1, "place made one placement")
p = jz.placements[0]
check(p.status.startswith("cut"), "the eye is cut: " + p.status)
status = document.session(bull).status[0]
loops1, length1 = boundary_loops(bull)
check(loops1 == status["report"]["loops"] and loops1 >= 2,
      f"the evaluated mesh has the eye's {status['report']['loops']} boundary loops ({loops1})")
check(abs(p.p_eye1__r_e - 0.12) < 1e-6, "params_json set the pupil radius")
for bad, why in (('{"r_x": 0.1}', "no parameter 'r_x'"), ('{"l_e": 99}', "out of range")):
    try:
        bpy.ops.jianzhi.place(pattern="eye1", location=tuple(point), scale=0.05, params_json=bad)
        message = ""
    except RuntimeError as e:  # the operator's error report
        message = str(e)
    check(why in message and len(jz.placements) == 1,
          f"place refuses params_json {bad} (not dropped or clamped by the property): {message.strip()}")
bpy.ops.ed.undo_push(message="after place")

# change a parameter: the loops change (the live update path: a property write)
p.p_eye1__l_e = 1.6
loops2, length2 = boundary_loops(bull)
check(loops2 == loops1 and length2 > 1.2 * length1, f"a longer eye: rim length {length1:.4f} -> {length2:.4f}")
bpy.ops.ed.undo_push(message="longer eye")
p.scale = 0.08
loops3, length3 = boundary_loops(bull)
check(length3 > length2 * 1.4, f"scale 0.08: rim length {length3:.4f}")
bpy.ops.ed.undo_push(message="scale")

# undo steps back through the edits (the properties, then the session and the mesh)
bpy.ops.ed.undo()
bull = bpy.data.objects[name]
check(abs(bull.jianzhi.placements[0].scale - 0.05) < 1e-9, "undo: the scale is back")
check(abs(boundary_loops(bull)[1] - length2) < 1e-6, "undo: the mesh is the one before the scale change")
bpy.ops.ed.undo()
bull = bpy.data.objects[name]
check(abs(boundary_loops(bull)[1] - length1) < 1e-6, "undo again: the first eye")
p = bull.jianzhi.placements[0]

# keyframes animate the cut
scene = bpy.context.scene
path = "jianzhi.placements[0].p_eye1__l_e"
p.p_eye1__l_e = 1.0
bull.keyframe_insert(path, frame=1)
p.p_eye1__l_e = 2.0
bull.keyframe_insert(path, frame=11)
lengths = []
for frame in (1, 6, 11):
    scene.frame_set(frame)
    lengths.append(boundary_loops(bull)[1])
check(lengths[0] < lengths[1] < lengths[2], f"frames 1, 6, 11 cut a growing eye: {lengths}")
scene.frame_set(6)
doc = document.document(bull, mesh={"vertices": document.base_arrays(bull)[0], "faces": document.base_arrays(bull)[1]})
fresh = jianzhi.Session(doc, keep_going=True)
v6, t6 = evaluated_arrays(bull)
check(len(t6) == len(fresh.faces) and
      triangle_keys(v6, t6) == triangle_keys(fresh.vertices.astype(np.float32), fresh.faces),
      f"frame 6 shows the {len(t6)} triangles a fresh session cuts from the document at frame 6")

# a driver animates the cut too: the scale follows an empty's X location
scene.frame_set(1)
ad = bull.animation_data
ad.action.fcurves.remove(ad.action.fcurves.find(path))
empty = bpy.data.objects.new("scale driver", None)
scene.collection.objects.link(empty)
empty.location.x = 0.05
drv = bull.driver_add("jianzhi.placements[0].scale").driver
drv.type = "SCRIPTED"
var = drv.variables.new()
var.name = "x"
var.targets[0].id = empty
var.targets[0].data_path = "location.x"
drv.expression = "x"
bpy.context.view_layer.update()
driven_before = boundary_loops(bull)[1]
empty.location.x = 0.07
bpy.context.view_layer.update()
p = bull.jianzhi.placements[0]
check(abs(p.scale - 0.07) < 1e-6 and boundary_loops(bull)[1] > 1.2 * driven_before,
      f"a driver on the scale re-cuts: rim length {driven_before:.4f} -> {boundary_loops(bull)[1]:.4f}")
bull.driver_remove("jianzhi.placements[0].scale")
p.scale = 0.05

# the tool's pick: a ray on the cut mesh gives the base face under it (face_source) and the
# point's barycentric coordinates there
from jianzhi_blender import tool  # noqa: E402
import mathutils  # noqa: E402
base_faces = len(document.base_arrays(bull)[1])
hit_ = tool.hit_anchor(bull, mathutils.Vector((0.0, -3.0, 0.02)), mathutils.Vector((0.0, 1.0, 0.0)))
check(hit_ is not None and 0 <= hit_[0]["face"] < base_faces, "the tool's ray cast gives a base face")
back = tool.anchor_point(bull, hit_[0])
check((back - hit_[1]).length < 1e-5 and abs(sum(hit_[0]["barycentric"]) - 1) < 1e-9,
      f"its anchor is the point the ray met ({(back - hit_[1]).length:.2e} apart)")

# export the scene and cut it with the command line: the same triangles
v6, t6 = evaluated_arrays(bull)  # the mesh as the document is now
scene_path = os.path.join(out, "bull_eye.scene.json")
bpy.ops.jianzhi.export_scene(filepath=scene_path)
exported = json.load(open(scene_path))
check(exported["placements"][0]["params"]["l_e"] == p.p_eye1__l_e, "the exported scene holds the frame's value")
cli_obj = os.path.join(out, "cli_cut.obj")
subprocess.run([binary, "apply", scene_path, "-o", cli_obj], check=True)
cv, cf = [], []
for line in open(cli_obj):
    if line.startswith("v "):
        cv.append([float(x) for x in line.split()[1:4]])
    elif line.startswith("f "):
        cf.append([int(x) - 1 for x in line.split()[1:4]])
cv, cf = np.array(cv), np.array(cf)
check(len(cf) == len(t6) and triangle_keys(cv.astype(np.float32), cf) == triangle_keys(v6, t6),
      f"apply of the exported scene: the same {len(cf)} triangles")

# cut files
svg_dir = os.path.join(out, "cut_svgs")
bpy.ops.jianzhi.export_cut_svgs(directory=svg_dir)
check(len([f for f in os.listdir(svg_dir) if f.endswith(".svg")]) == 1, "one cut file per placement")

# the paper material, rendered with Cycles on the CPU, looking at the eye along its normal
ok_, loc_, normal_, _ = bull.closest_point_on_mesh(bull.matrix_world.inverted() @ point)
normal_dir = (bull.matrix_world.to_3x3() @ normal_).normalized()
bpy.ops.jianzhi.paper_material()
check(bull.data.materials[0].get("jianzhi_paper") == 1, "the paper material is on the cut mesh")
check(bull.modifiers.get("jianzhi rim") is not None, "the gold rim modifier is on the object")
dg = bpy.context.evaluated_depsgraph_get()
ev = bull.evaluated_get(dg).to_mesh()
gold_faces = sum(1 for poly in ev.polygons if ev.materials[poly.material_index].name == "jianzhi gold")
check(gold_faces >= 6 * 3 and len(ev.polygons) == len(bull.data.polygons) + gold_faces,
      f"the rims are swept in gold ({gold_faces} faces along the eye's 3 loops)")
bull.evaluated_get(dg).to_mesh_clear()
cam_data = bpy.data.cameras.new("cam")
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
scene.camera = cam
cam.location = point + normal_dir * 0.35
cam.rotation_euler = (-normal_dir).to_track_quat("-Z", "Z").to_euler()
cam_data.lens = 60
light = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
light.rotation_euler = (-normal_dir).to_track_quat("-Z", "Y").to_euler()
light.data.energy = 3.0
scene.collection.objects.link(light)
scene.world = scene.world or bpy.data.worlds.new("w")
scene.world.use_nodes = True
scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.9, 0.85, 0.75, 1)
scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.8
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 32
scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
scene.render.resolution_x, scene.render.resolution_y = 640, 480
png = os.path.join(out, "paper_eye.png")
scene.render.filepath = png
bpy.ops.render.render(write_still=True)
check(os.path.getsize(png) > 10000, "rendered " + png)

# the blooming head: animate's tracks come in as keyframes and the timeline plays the bloom
bpy.ops.jianzhi.import_scene(filepath=os.path.join(source, "examples/blooming.scene.json"))
head = bpy.context.active_object
curves = head.animation_data.action.fcurves
check(len(head.jianzhi.placements) == 5 and len(curves) == 10 and
      all(fc.data_path.startswith("jianzhi.placements[") for fc in curves),
      "import_scene: 5 flowers, their 10 tracks as F-curves")
check(all(st["cut"] for st in document.session(head).status), "every flower is cut")
scene.frame_set(scene.frame_start)
closed = boundary_loops(head)[1]
scene.frame_set(scene.frame_end)
check(boundary_loops(head)[1] > 2 * closed, f"the bloom opens over the timeline: rims {closed:.1f} -> "
      f"{boundary_loops(head)[1]:.1f} (frames {scene.frame_start}-{scene.frame_end})")
bpy.context.view_layer.objects.active = bull

# an export never writes over a mesh file it did not write (the artist's own model beside it)
mine = os.path.join(out, "mine.obj")
with open(mine, "w") as fh:
    fh.write("# the artist's own model\nv 0 0 0\n")
try:
    bpy.ops.jianzhi.export_scene(filepath=os.path.join(out, "mine.json"))
    message = ""
except RuntimeError as e:
    message = str(e)
check("not written over" in message and open(mine).read().startswith("# the artist's") and
      not os.path.exists(os.path.join(out, "mine.json")), "export_scene leaves a mesh file it did not write: " +
      message.strip())
bpy.ops.jianzhi.export_scene(filepath=scene_path)
check(json.load(open(scene_path))["mesh"] == "bull_eye.obj", "export_scene writes over its own earlier export")

# a given mirror plane comes in from a scene file and goes out again (not made "auto")
plane = {"plane": "given", "point": [-0.0105, 0.0176, 0.0049], "normal": [-0.0147, -0.6615, 0.7498]}
mirrored = {"version": 1, "mesh": os.path.join(source, "examples/cgal_bull.obj"),
            "camera": json.load(open(os.path.join(source, "examples/bull.scene.json")))["camera"],
            "placements": [{"pattern": "eye1", "scale": 0.05, "mirror": plane,
                            "anchor": {"face": 8421, "barycentric": [0.0206, 0.8148, 0.1646]}}]}
mirrored_path = os.path.join(out, "mirrored.scene.json")
with open(mirrored_path, "w") as fh:
    json.dump(mirrored, fh)
bpy.ops.jianzhi.import_scene(filepath=mirrored_path)
twin = bpy.context.active_object
st = document.session(twin).status[0]
check(twin.jianzhi.placements[0].mirror_plane == "given" and st["partner_report"] is not None and
      st["mirror_plane"]["how"] == "the given plane", "import_scene keeps the given mirror plane: " +
      str(st["mirror_plane"]["how"]))
bpy.ops.jianzhi.export_scene(filepath=os.path.join(out, "mirrored_again.scene.json"))
back = json.load(open(os.path.join(out, "mirrored_again.scene.json")))["placements"][0]["mirror"]
check(back["plane"] == "given" and np.allclose(back["point"], plane["point"], atol=1e-6) and
      np.allclose(back["normal"], plane["normal"], atol=1e-6), f"export_scene writes the given plane back: {back}")
bpy.data.objects.remove(twin)
bpy.context.view_layer.objects.active = bull

# removing the add-on's data gives the original mesh back
bpy.ops.jianzhi.remove()
check(not bull.jianzhi.enabled and len(bull.data.polygons) == original and boundary_loops(bull)[0] == 0,
      "remove: the original mesh is back")
# apply (bake) on a second placement
bpy.ops.jianzhi.place(pattern="flower", location=tuple(point), scale=0.05)
n_cut = len(bull.data.polygons)
bpy.ops.jianzhi.apply()
check(not bull.jianzhi.enabled and len(bull.data.polygons) == n_cut and boundary_loops(bull)[0] > 0,
      "apply: the cut stays as a plain mesh")
# the artist's data on the cut: a smooth UV sphere of two materials, with a vertex group, a point
# attribute and a corner colour, keeps them all. Expected values from the base mesh alone: each
# cut face's base triangle is the one that holds its centre (a BVH of the base's own triangles,
# so a quad's two triangles keep their polygon's loops), a corner's values the base's at a corner
# the cut kept and the barycentric mix of its triangle's at a new one
from mathutils.bvhtree import BVHTree  # noqa: E402
from mathutils.geometry import barycentric_transform  # noqa: E402

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=1.0, location=(4.0, 0.0, 0.0))
ball = bpy.context.active_object
me = ball.data
rng = np.random.default_rng(3)
me.polygons.foreach_set("use_smooth", np.ones(len(me.polygons), bool))
for mat_name in ("ball red", "ball blue"):
    me.materials.append(bpy.data.materials.new(mat_name))
centres = np.empty(3 * len(me.polygons), np.float32)
me.polygons.foreach_get("center", centres)
me.polygons.foreach_set("material_index", (centres.reshape(-1, 3)[:, 0] > 0.02).astype(np.int32))
spine = ball.vertex_groups.new(name="spine")
base_weights = rng.random(len(me.vertices)).astype(np.float32)
for i, wt in enumerate(base_weights.tolist()):
    spine.add([i], wt, "REPLACE")
base_weights = np.array([v.groups[0].weight for v in me.vertices])  # as Blender keeps them
base_heat = rng.random(len(me.vertices)).astype(np.float32)
me.attributes.new("heat", "FLOAT", "POINT").data.foreach_set("value", base_heat)
base_paint = rng.random(4 * len(me.loops)).astype(np.float32)
me.attributes.new("paint", "FLOAT_COLOR", "CORNER").data.foreach_set("color", base_paint)
base_paint = base_paint.reshape(-1, 4)
me.attributes.new("tint", "BYTE_COLOR", "CORNER").data.foreach_set(
    "color_srgb", (rng.integers(0, 256, 4 * len(me.loops)) / 255).astype(np.float32))
base_tint = np.array([d.color_srgb for d in me.attributes["tint"].data], np.float64)  # bytes / 255
me.update()
me.calc_loop_triangles()
base_co = np.array([v.co for v in me.vertices], np.float64)
base_tris = [(tuple(t.vertices), tuple(t.loops), t.polygon_index) for t in me.loop_triangles]
base_uv = np.array([d.uv for d in me.uv_layers[0].data], np.float64)
base_material = [p.material_index for p in me.polygons]
base_faces = len(me.polygons)
check(len(me.uv_layers) == 1 and len(base_tris) > base_faces, f"a UV sphere of {base_faces} polygons "
      f"({len(base_tris)} triangles), smooth, two materials, a vertex group, a point and a corner attribute")
bpy.ops.jianzhi.place(pattern="eye1", location=(4.0, -1.0, 0.1), scale=0.12)
from jianzhi_blender import attributes  # noqa: E402
check(bpy.app.version >= (3, 6, 0) or (document._raw_layout() is not None and attributes._uvs_raw() and
                                       attributes._bytes_raw() and attributes._material_attribute),
      "Blender 3.4's loops, edges, polygons, UVs, byte colours and material indices are written in place "
      "(the layouts checked at run time are recognised)")
check(ball.jianzhi.placements[0].status.startswith("cut"), "an eye is cut into the sphere: " +
      ball.jianzhi.placements[0].status)
cut = ball.data
check(len(cut.polygons) != base_faces and boundary_loops(ball)[0] >= 2, f"the cut mesh has {len(cut.polygons)} faces")
smooth = np.empty(len(cut.polygons), bool)
cut.polygons.foreach_get("use_smooth", smooth)
check(smooth.all(), "every cut face is smooth, as the sphere's faces were")
check([uv.name for uv in cut.uv_layers] == ["UVMap"] and [g.name for g in ball.vertex_groups] == ["spine"] and
      "heat" in cut.attributes and "paint" in cut.attributes, "the cut mesh has the UV map, the vertex group and "
      "the attributes by name")
bvh = BVHTree.FromPolygons(base_co.tolist(), [t[0] for t in base_tris])
cut_co = np.array([v.co for v in cut.vertices], np.float64)
cut_uv = np.array([d.uv for d in cut.uv_layers["UVMap"].data], np.float64)
cut_paint = np.array([d.color for d in cut.attributes["paint"].data], np.float64)
cut_heat = np.array([d.value for d in cut.attributes["heat"].data], np.float64)
cut_tint = np.array([d.color_srgb for d in cut.attributes["tint"].data], np.float64)
cut_weights = np.array([v.groups[0].weight if len(v.groups) else 0.0 for v in cut.vertices])
base_index = {tuple(p): i for i, p in enumerate(base_co.astype(np.float32).tolist())}


def mixed(p, tri, values):
    """The values at triangle tri's corners mixed at point p (each component by itself)."""
    a, b, c = (mathutils.Vector(base_co[k]) for k in tri[0])
    out = []
    for comp in range(values.shape[1]):
        va, vb, vc = (mathutils.Vector((values[k, comp], 0, 0)) for k in tri[1])
        out.append(barycentric_transform(mathutils.Vector(p), a, b, c, va, vb, vc)[0])
    return np.array(out)


kept_err = new_err = tint_kept = tint_new = 0.0
new_corners = wrong_material = 0
vertex_tri = {}
for poly in cut.polygons:
    ids = list(poly.vertices)
    _, _, t, dist = bvh.find_nearest(mathutils.Vector(cut_co[ids].mean(axis=0)))
    tri = base_tris[t]
    wrong_material += poly.material_index != base_material[tri[2]]
    for li, vi in zip(poly.loop_indices, ids):
        vertex_tri.setdefault(vi, tri)
        at = [k for k, bv in enumerate(tri[0]) if base_index.get(tuple(cut_co[vi].astype(np.float32).tolist())) == bv]
        if at:  # a corner the cut kept: the base's values as they were
            base_loop = tri[1][at[0]]
            kept_err = max(kept_err, np.abs(cut_uv[li] - base_uv[base_loop]).max(),
                           np.abs(cut_paint[li] - base_paint[base_loop]).max())
            tint_kept = max(tint_kept, np.abs(cut_tint[li] - base_tint[base_loop]).max())
        else:
            new_corners += 1
            uv_expected = mixed(cut_co[vi], (tri[0], tri[1]), base_uv)
            paint_expected = mixed(cut_co[vi], (tri[0], tri[1]), base_paint)
            new_err = max(new_err, np.abs(cut_uv[li] - uv_expected).max(), np.abs(cut_paint[li] - paint_expected).max())
            tint_new = max(tint_new, np.abs(cut_tint[li] - mixed(cut_co[vi], (tri[0], tri[1]), base_tint)).max())
check(wrong_material == 0, "each cut face has the material of the polygon its base triangle came from")
check(kept_err == 0.0, "UVs and corner colours at the corners the cut kept are the base's, bit for bit")
check(tint_kept == 0.0 and tint_new <= 0.5 / 255 + 1e-6, f"a byte colour: the base's bytes at kept corners, "
      f"its sRGB bytes mixed and rounded at new ones (largest difference {tint_new * 255:.2f} of a byte)")
check(new_corners > 0 and new_err < 1e-6, f"at the {new_corners} corners the cut made they are interpolated in "
      f"their base triangle (largest difference {new_err:.1e})")
wkept = wnew = 0.0
new_vertices = 0
for vi, tri in vertex_tri.items():
    bv = base_index.get(tuple(cut_co[vi].astype(np.float32).tolist()))
    if bv is not None:
        wkept = max(wkept, abs(cut_weights[vi] - base_weights[bv]), abs(cut_heat[vi] - base_heat[bv]))
    else:
        new_vertices += 1
        per_vertex = np.stack([base_weights, base_heat], axis=1)
        e = mixed(cut_co[vi], (tri[0], tri[0]), per_vertex)
        wnew = max(wnew, abs(cut_weights[vi] - e[0]), abs(cut_heat[vi] - e[1]))
check(wkept == 0.0 and new_vertices > 0 and wnew < 1e-6, f"vertex weights and the point attribute: the base's at "
      f"kept vertices, interpolated at the {new_vertices} new ones (largest difference {wnew:.1e})")
ball.jianzhi.placements[0].scale = 0.14
check(boundary_loops(ball)[0] >= 2 and [g.name for g in ball.vertex_groups] == ["spine"] and
      len(ball.data.uv_layers) == 1 and all(p.use_smooth for p in ball.data.polygons),
      "after a live edit the data is carried again")

# a duplicate (Shift+D) gets its own uid, session and base mesh: edited alone it leaves the
# original's mesh as it was, and Remove gives each its own original mesh back
bpy.ops.object.select_all(action="DESELECT")
ball.select_set(True)
bpy.context.view_layer.objects.active = ball
bpy.ops.object.duplicate()
twin = bpy.context.active_object
check(twin.name != ball.name and twin.jianzhi.enabled, f"duplicate: {twin.name}")
ball_mesh = np.array([v.co for v in ball.data.vertices])
ball_rim = boundary_loops(ball)[1]
twin.jianzhi.placements[0].scale = 0.2
bpy.context.view_layer.update()  # the depsgraph handler rebuilds every jianzhi object
check(twin.jianzhi.uid != ball.jianzhi.uid and document.session(twin) is not document.session(ball) and
      twin.jianzhi.base_mesh != ball.jianzhi.base_mesh and twin.data != ball.data,
      "the duplicate has its own uid, session, base mesh and cut mesh")
check(boundary_loops(twin)[1] > 1.2 * ball_rim, "the duplicate's edit re-cut it")
check(np.array_equal(np.array([v.co for v in ball.data.vertices]), ball_mesh) and
      abs(boundary_loops(ball)[1] - ball_rim) < 1e-9, "the original's mesh is as it was")
bpy.context.view_layer.objects.active = twin
bpy.ops.jianzhi.remove()
check(len(twin.data.polygons) == base_faces and twin.data != ball.jianzhi.base_mesh and ball.jianzhi.enabled,
      "remove on the duplicate: its own original mesh back, the original's base mesh untouched")
bpy.context.view_layer.objects.active = ball
bpy.ops.jianzhi.remove()
check(len(ball.data.polygons) == base_faces and ball.data != twin.data and len(ball.data.uv_layers) == 1,
      "remove on the original: its original mesh, not the duplicate's")

bpy.ops.preferences.addon_disable(module="jianzhi_blender")
check(not hasattr(bpy.types.Object, "jianzhi") and not hasattr(bpy.types, "VIEW3D_PT_jianzhi"),
      "the add-on disables cleanly")
print("JZ_BLENDER_TEST passed", flush=True)
