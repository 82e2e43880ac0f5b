"""Live editing in Blender, measured (docs/blender.md has the figures):
    blender -b --factory-startup --python bench/blender_live.py -- build/jianzhi_blender.zip
1. The 75k-face bunny (cgal_bunny00.obj of JZ_SHARED_MESHES) with 20 placements: 40 edits (a
   parameter or the scale of one placement, as a panel slider writes it), each timed from the
   property write to the cut mesh in Blender's mesh (the add-on's rebuild: document, engine,
   transfer); the transfer alone is also timed. The bunny carries smooth faces, a UV map, four
   vertex groups and two attributes, and the edits run without and with them carried onto
   the cut (document.carry_attributes), in turn, in the same run.
2. The blooming head (examples/blooming.scene.json, 5 flowers, keyframes imported from its
   tracks): every frame of the bloom through scene.frame_set, as the timeline plays it.
Medians and 90th percentiles in ms, wall clock and CPU time (the process's, every thread: on a
shared machine the wall clock also counts the time other processes hold the cores); Blender's
viewport redraw is not included (no window)."""
import os
import random
import statistics
import sys
import tempfile
import time

import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
zip_path = args[0] if args else "build/jianzhi_blender.zip"
root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
bunny_path = os.path.join(root, "..", "shared", "meshes", "cgal_bunny00.obj")
if not os.path.exists(bunny_path):
    bunny_path = "/work/shared/meshes/cgal_bunny00.obj"

os.environ.setdefault("BLENDER_USER_SCRIPTS", tempfile.mkdtemp())
bpy.ops.preferences.addon_install(filepath=os.path.abspath(zip_path), overwrite=True)
bpy.ops.preferences.addon_enable(module="jianzhi_blender")
from jianzhi_blender import document, operators  # noqa: E402
from jianzhi_blender.core import jianzhi  # noqa: E402
import numpy as np  # noqa: E402


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def line(name, xs):
    print(f"JZ_BENCH {name}: median {statistics.median(xs):.1f} ms, p90 {pct(xs, 0.9):.1f} ms, n {len(xs)}")


for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
v, f = jianzhi.read_mesh(bunny_path)
me = bpy.data.meshes.new("bunny")
me.vertices.add(len(v))
me.loops.add(3 * len(f))
me.polygons.add(len(f))
me.vertices.foreach_set("co", v.astype(np.float32).ravel())
me.loops.foreach_set("vertex_index", f.ravel())
me.polygons.foreach_set("loop_start", np.arange(0, 3 * len(f), 3, dtype=np.int32))
me.polygons.foreach_set("loop_total", np.full(len(f), 3, np.int32))
me.update(calc_edges=True)
obj = bpy.data.objects.new("bunny", me)
bpy.context.collection.objects.link(obj)
bpy.context.view_layer.objects.active = obj
# What an artist's model carries (attributes.py moves it onto the cut): smooth faces, a UV map
# (a spherical projection), four vertex groups (weights falling off from four points), a corner
# colour and a point attribute.
me.polygons.foreach_set("use_smooth", np.ones(len(f), bool))
centre = (v.max(0) + v.min(0)) / 2
d = v - centre
uv_at = np.stack([np.arctan2(d[:, 1], d[:, 0]) / (2 * np.pi) + 0.5,
                  np.arccos(np.clip(d[:, 2] / np.linalg.norm(d, axis=1), -1, 1)) / np.pi], axis=1)
uv = me.uv_layers.new(name="UVMap")
uv.data.foreach_set("uv", uv_at[f.ravel()].astype(np.float32).ravel())
extent = float(np.linalg.norm(v.max(0) - v.min(0)))
for g in range(4):
    vg = obj.vertex_groups.new(name=f"bone.{g}")
    w = np.clip(1 - np.linalg.norm(v - v[(g * 9973) % len(v)], axis=1) / (0.5 * extent), 0, 1)
    for value in np.unique(np.round(w[w > 0], 2)):  # 101 weight levels: a few vg.add calls each
        vg.add(np.flatnonzero(np.round(w, 2) == value).tolist(), float(value), "REPLACE")
me.attributes.new("paint", "BYTE_COLOR", "CORNER").data.foreach_set(
    "color", np.tile(np.array([0.8, 0.2, 0.1, 1.0], np.float32), 3 * len(f)))
me.attributes.new("heat", "FLOAT", "POINT").data.foreach_set("value", (d[:, 2] / extent).astype(np.float32))
print(f"JZ_BENCH bunny: {len(v)} vertices, {len(f)} faces; smooth, 1 UV map, 4 vertex groups, "
      "a corner colour, a point attribute")

rng = random.Random(7)
diag = float(np.linalg.norm(v.max(0) - v.min(0)))
patterns = ["eye1", "circular", "flower", "nose", "mouth", "eye2"]
document.enable(obj)
jz = obj.jianzhi
def all_cut():
    return all(p.status.startswith("cut") for p in jz.placements)


while len(jz.placements) < 20:
    pat = rng.choice(patterns)
    operators.add_placement(obj, pat, {"face": rng.randrange(len(f)), "barycentric": [1 / 3] * 3},
                            diag * (0.02 + 0.03 * rng.random()), 360 * rng.random())
    # kept only if it and every other placement stay cut when it is 3% larger (the edits below)
    p = jz.placements[-1]
    ok = all_cut()
    if ok:
        p.scale *= 1.03
        ok = all_cut()
        p.scale /= 1.03
    if not ok:
        with document.suspended():
            jz.placements.remove(len(jz.placements) - 1)
        document.rebuild(obj)
s = document.session(obj)
print(f"JZ_BENCH bunny: 20 placements cut, {len(s.faces)} faces in the cut mesh")

from jianzhi_blender import schema  # noqa: E402


def edits(label, seed):
    """40 edits (the same ones for the same seed), each undone again by the end."""
    total, cut, engine, transfer, carried, cpu = [], [], [], [], [], []
    evaluated, steps = [], {}
    edit_rng = random.Random(seed)
    bumped = {}  # placement -> (property, value before): each edit bumps one or puts it back
    uncut = 0
    for k in range(40):
        i = edit_rng.randrange(20)
        p = jz.placements[i]
        c0 = time.process_time()
        t0 = time.perf_counter()
        if i in bumped:
            prop, old = bumped.pop(i)
            setattr(p, prop, old)
        else:
            floats = [q for q in schema.params_of(p.pattern) if not q["integer"]]
            prop = "scale" if k % 2 == 0 or not floats else schema.param_prop(p.pattern, edit_rng.choice(floats)["name"])
            old = getattr(p, prop)
            bumped[i] = (prop, old)
            setattr(p, prop, old * 1.03)
        dt = (time.perf_counter() - t0) * 1e3
        dc = (time.process_time() - c0) * 1e3
        t = document.live(obj).timings
        # what the viewport does next: the depsgraph evaluates the changed mesh (and its modifiers)
        e0 = time.perf_counter()
        bpy.context.view_layer.update()
        de = (time.perf_counter() - e0) * 1e3
        if os.environ.get("JZ_BENCH_VERBOSE"):
            print("JZ_BENCH edit", k, s.last_update, {key: round(x, 1) for key, x in t.items()},
                  [(j, st["error"]) for j, st in enumerate(s.status) if not st["cut"]])
        if not all(st["cut"] for st in s.status):
            uncut += 1  # a placement this edit could not cut: not the edit measured here
            continue
        total.append(dt)
        cpu.append(dc)
        cut.append(t["cut"])
        engine.append(t["engine"])
        transfer.append(t["transfer"])
        carried.append(t["attributes"])
        evaluated.append(de)
        for name, ms in list(t.get("steps", {}).items()) + [("doc", t["doc"]), ("status", t.get("status", 0.0))]:
            steps.setdefault(name, []).append(ms)
    with document.suspended():
        for i, (prop, old) in bumped.items():
            setattr(jz.placements[i], prop, old)
    document.rebuild(obj)
    print(f"JZ_BENCH bunny edits{label}: {len(total)} of 40 left all 20 placements cut (the others are not counted)")
    line(f"bunny edit{label}, property write to Blender mesh", total)
    line(f"bunny edit{label}, the same in CPU time (all of Blender's threads)", cpu)
    line(f"bunny edit{label}, Session.update (engine + snapshot)", cut)
    line(f"bunny edit{label}, engine alone", engine)
    line(f"bunny edit{label}, transfer into Blender's mesh", transfer)
    if document.carry_attributes:
        line(f"bunny edit{label}, of which the attributes (UVs, groups, ...)", carried)
    line(f"bunny edit{label}, then the depsgraph evaluation (view_layer.update)", evaluated)
    print(f"JZ_BENCH bunny edit{label}, steps (median ms): " +
          ", ".join(f"{name} {statistics.median(ms):.1f}" for name, ms in steps.items()))
    return total


# The same edits without and with the base mesh's attributes carried onto the cut, twice each
# in turn (a shared machine's load moves in between), so the difference is the carrying.
t_carry = time.perf_counter()
document.live(obj).attributes = None
document.rebuild(obj, force=True)
print(f"JZ_BENCH bunny: first transfer, reading the base mesh's attributes once "
      f"(weights: one pass over the vertices) included: {(time.perf_counter() - t_carry) * 1e3:.1f} ms")
runs = {False: [], True: []}
profile = os.environ.get("JZ_BENCH_PROFILE")  # a cProfile of the edits, by own time
for rep in range(2):
    for carry in (False, True):
        document.carry_attributes = carry
        if profile and rep == 0:
            import cProfile
            import pstats
            prof = cProfile.Profile()
            prof.enable()
        runs[carry] += edits(" (attributes carried)" if carry else " (geometry only)", 11 + rep)
        if profile and rep == 0:
            prof.disable()
            print(f"JZ_BENCH profile, carry_attributes={carry}:")
            pstats.Stats(prof).sort_stats("tottime").print_stats(18)
document.carry_attributes = True
off, on = statistics.median(runs[False]), statistics.median(runs[True])
print(f"JZ_BENCH bunny edit, attributes carried against geometry only: median {on:.1f} ms against {off:.1f} ms "
      f"(+{on - off:.1f} ms, x{on / off:.2f}), n {len(runs[True])} and {len(runs[False])}")
only = []
for _ in range(20):
    t0 = time.perf_counter()
    document.write_mesh(obj.data, s)
    only.append((time.perf_counter() - t0) * 1e3)
line("bunny transfer alone (write_mesh)", only)
from jianzhi_blender import attributes  # noqa: E402
lv = document.live(obj)
only = []
for _ in range(20):
    t0 = time.perf_counter()
    document.write_mesh(obj.data, s, lambda m: attributes.transfer(obj, m, lv.attributes, *document.base_arrays(obj), s))
    only.append((time.perf_counter() - t0) * 1e3)
line("bunny transfer alone with the attributes (write_mesh + attributes.transfer)", only)

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
bpy.ops.jianzhi.import_scene(filepath=os.path.join(root, "examples/blooming.scene.json"))
head = bpy.context.active_object
scene = bpy.context.scene
frames, frames_cpu = [], []
for fr in range(scene.frame_start, scene.frame_end + 1):
    c0 = time.process_time()
    t0 = time.perf_counter()
    scene.frame_set(fr)
    frames.append((time.perf_counter() - t0) * 1e3)
    frames_cpu.append((time.process_time() - c0) * 1e3)
cut = sum(1 for st in document.session(head).status if st["cut"])
line(f"blooming head frame ({len(document.session(head).status)} flowers, {cut} cut at the last frame)", frames)
line("blooming head frame, CPU time", frames_cpu)
print(f"JZ_BENCH blooming head: {1000 / statistics.median(frames):.0f} fps at the median frame "
      f"({1000 / pct(frames, 0.9):.0f} fps at the 90th percentile)")
