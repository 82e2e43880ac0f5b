"""The placement tool's gestures, headless (run by run_blender.py: blender -b --factory-startup
--python THIS -- ZIP JIANZHI_BINARY OUTDIR). The modal operator needs a window; its gestures are
tool.ToolState, driven here with the events the operator would pass it (tool.ToolEvent) and the
hits Blender's ray cast gives on the bull: a click places (also on a placement), a drag moves,
the wheel scales or rotates only the placement dragged or under the mouse and passes through
elsewhere (the view zooms), S and B draw a strip and a boundary by clicking surface points
(Enter places, Backspace drops a point, Esc drops the stroke), and the preview is the pattern's
outline on the surface; then the operator's modal itself, with a view made by hand. Any failed
check raises: Blender exits with status 1."""
import math
import os
import sys

import bpy
import mathutils
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_check import binary, check, out, source, zip_path  # noqa: E402


bpy.ops.preferences.addon_install(filepath=os.path.abspath(zip_path), overwrite=True)
bpy.ops.preferences.addon_enable(module="jianzhi_blender")
from jianzhi_blender import document, tool  # noqa: E402
from jianzhi_blender.core import jianzhi  # noqa: E402

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)
bpy.ops.wm.obj_import(filepath=os.path.join(source, "examples/cgal_bull.obj"))
bull = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = bull
wm = bpy.context.window_manager.jianzhi
wm.pattern = "eye1"
wm.scale = 0.05


class Screen:
    """A view from the bull's side: pixel (x, y) is the ray from (x / 1000, -3, y / 1000) along +y,
    as view3d_utils would give for an orthographic view."""

    def ray(self, xy):
        return mathutils.Vector((xy[0] / 1000, -3.0, xy[1] / 1000)), mathutils.Vector((0.0, 1.0, 0.0))

    def hit(self, xy):
        return tool.hit_anchor(bull, *self.ray(xy))


screen = Screen()
pushed = []
state = tool.ToolState(bull, wm, pushed.append)


def send(type, value="PRESS", xy=(0, 0), ctrl=False, shift=False):
    return state.handle(tool.ToolEvent(type, value, xy, ctrl, shift), lambda: screen.hit(xy), lambda: screen.ray(xy))


def click(xy):
    send("MOUSEMOVE", "NOTHING", xy)
    send("LEFTMOUSE", "PRESS", xy)
    return send("LEFTMOUSE", "RELEASE", xy)


def centre(i):
    p = bull.jianzhi.placements[i]
    return tool.anchor_point(bull, document._anchor(p.anchor))


jz = bull.jianzhi
a, b = (0, 0), (300, 0)
check(screen.hit(a) is not None and screen.hit(b) is not None, "the rays meet the bull's flank")

# the preview while the mouse moves: the eye's own outline, on the surface around the point
r = send("MOUSEMOVE", "NOTHING", a)
check(r == "PASS_THROUGH", "moving the mouse over the model leaves the view its own events")
loops = jianzhi.pattern_outline("eye1")
check(len(state.preview) == len(loops) and all(len(l) == len(m) + 1 for l, m in zip(state.preview, loops)),
      f"the preview is the eye's {len(loops)} outline loops (closed), not a circle")
hit_a = screen.hit(a)
mw = bull.matrix_world
pts = np.array([p for line in state.preview for p in line])
centre_world = np.array(mw @ hit_a[1])
size = np.linalg.norm(pts - centre_world, axis=1)
extent = max(np.linalg.norm(np.array(m), axis=1).max() for m in loops) * wm.scale
check(size.max() < 1.5 * extent and size.max() > 0.5 * extent,
      f"the outline is the pattern's size at the placement scale ({size.max():.4f} against {extent:.4f})")
on_surface = max((bull.closest_point_on_mesh(mw.inverted() @ mathutils.Vector(p))[1] -
                  (mw.inverted() @ mathutils.Vector(p))).length for p in pts[::7])
check(on_surface < 2e-3 * max(bull.dimensions), f"it lies on the surface ({on_surface:.2e} off it)")

# a click places the menu's pattern there
r = click(a)
check(r == "RUNNING_MODAL" and len(jz.placements) == 1 and jz.placements[0].status.startswith("cut"),
      "a click places an eye and cuts it")
check((centre(0) - hit_a[1]).length < 1e-4, "at the point clicked")
check(pushed == ["jianzhi: place eye1"], f"one undo step: {pushed}")

# the wheel: over the placement it scales (Ctrl rotates); elsewhere the view zooms
s0, rot0 = jz.placements[0].scale, jz.placements[0].rotation_deg
send("MOUSEMOVE", "NOTHING", a)
check(state.hover == 0, "the mouse over the eye hovers it (its centre is a hole: the ray goes through)")
check(send("WHEELUPMOUSE", "PRESS", a) == "RUNNING_MODAL" and abs(jz.placements[0].scale / (s0 * tool.STEP_SCALE) - 1) < 1e-6,
      "the wheel over it scales it")
check(send("WHEELUPMOUSE", "PRESS", a, ctrl=True) == "RUNNING_MODAL" and
      abs(jz.placements[0].rotation_deg - rot0 - tool.STEP_DEG) < 1e-4, "Ctrl + wheel over it rotates it")
send("MOUSEMOVE", "NOTHING", b)
check(state.hover is None, "away from it nothing is hovered")
s1 = jz.placements[0].scale
check(send("WHEELUPMOUSE", "PRESS", b) == "PASS_THROUGH" and jz.placements[0].scale == s1,
      "the wheel away from every placement passes through (the view zooms) and changes nothing")
check(send("WHEELDOWNMOUSE", "PRESS", (5000, 5000)) == "PASS_THROUGH", "and off the model too")

# a click on a placement places another one; it does not move the first
anchor0 = document._anchor(jz.placements[0].anchor)
near_a = (a[0] + 2, a[1] + 2)
click(near_a)
check(len(jz.placements) == 2 and document._anchor(jz.placements[0].anchor) == anchor0,
      "a click on a placement places a new one and leaves the first where it was")
with document.suspended():
    jz.placements.remove(1)
document.rebuild(bull)

# press on a placement and drag: its outline follows the mouse; on release it is cut there
send("MOUSEMOVE", "NOTHING", a)
send("LEFTMOUSE", "PRESS", a)
mid = (150, 0)
send("MOUSEMOVE", "NOTHING", mid)
check(state.dragging == 0, "pressing on the eye and moving drags it")
hit_mid = screen.hit(mid)
pts = np.array([p for line in state.preview for p in line])
check(np.linalg.norm(pts.mean(axis=0) - np.array(mw @ hit_mid[1])) < 0.5 * extent * tool.STEP_SCALE,
      "the dragged eye's outline follows the mouse")
s2 = jz.placements[0].scale
send("WHEELDOWNMOUSE", "PRESS", mid)
check(abs(jz.placements[0].scale / (s2 / tool.STEP_SCALE) - 1) < 1e-6, "the wheel while dragging scales the dragged one")
send("MOUSEMOVE", "NOTHING", b)
check(document._anchor(jz.placements[0].anchor) == anchor0, "nothing is cut while dragging")
hit_b = screen.hit(b)
send("LEFTMOUSE", "RELEASE", b)
check(state.dragging is None and (centre(0) - hit_b[1]).length < 1e-4 and
      jz.placements[0].status.startswith("cut"), "on release it is cut where the mouse is")
check(len(jz.placements) == 1, "a drag places nothing new")

# S: a strip by clicking surface points; Backspace drops the last one; Enter places
wm.pattern = "crescent-bars"
wm.scale = 0.12  # its bars 0.06 long
check(send("S") == "RUNNING_MODAL" and state.stroke == "strip", "S starts a strip")
for xy in ((-250, -60), (-150, -50), (-50, -40), (50, -30), (150, -20)):
    click(xy)
check(len(state.points) == 5, "each click adds a surface point")
check(click((5000, 5000)) == "PASS_THROUGH" and len(state.points) == 5, "a click off the model adds none")
send("BACK_SPACE")
check(len(state.points) == 4 and len(state.world_points) == 4, "Backspace drops the last point")
send("RET")
check(state.stroke is None and len(jz.placements) == 2, "Enter places the pattern in the strip")
p = jz.placements[1]
curve = [mw @ tool.anchor_point(bull, document._anchor(q)) for q in p.curve]
length = sum((q1 - q0).length for q0, q1 in zip(curve, curve[1:]))
check(p.region_mode == "strip" and len(p.curve) == 4 and abs(p.region_width - 0.25 * length) < 1e-5,
      f"along the 4 points ({p.region_mode}, {len(p.curve)}), a quarter of their length wide ({p.region_width:.4f})")
d = document.placement_dict(p)
check(d["region"]["curve"][0]["face"] == screen.hit((-250, -60))[0]["face"], "through the points clicked")
check(p.status.startswith("cut"), "crescent-bars is cut in the strip: " + (p.status or jz.report))

# B: a boundary; Esc drops the stroke and leaves the tool running; right click leaves it
n = len(jz.placements)
send("B")
for xy in ((-220, 40), (-100, 40), (-160, 130)):
    click(xy)
check(send("ESC") == "RUNNING_MODAL" and state.stroke is None and len(jz.placements) == n,
      "Esc drops a stroke without placing and the tool stays")
wm.pattern = "crescent-region"
wm.scale = 0.2  # its crescents 0.03 long
send("B")
for xy in ((0, 40), (120, 40), (120, 120), (0, 120)):
    click(xy)
send("NUMPAD_ENTER")
check(len(jz.placements) == n + 1 and jz.placements[n].region_mode == "boundary" and len(jz.placements[n].boundary) == 4,
      "B, four points and Enter place the pattern inside the boundary")
check(jz.placements[n].status.startswith("cut"), "crescent-region is cut inside it: " +
      (jz.placements[n].status or jz.report))
check(send("B") == "RUNNING_MODAL" and send("RET") == "RUNNING_MODAL" and len(jz.placements) == n + 1,
      "Enter with too few points places nothing")
check(state.stroke is None and send("ESC") == "FINISHED", "Esc without a stroke leaves the tool")
check(send("RIGHTMOUSE") == "FINISHED", "so does a right click")
check(send("A") == "PASS_THROUGH", "other keys are Blender's")

# the modal operator's own glue (events in, ray from the view, the overlay drawn) with a view
# built by hand: an orthographic front view of the bull, as view3d_utils reads a region and its
# 3D view (width, height; view and perspective matrices)
import types  # noqa: E402

from mathutils import Matrix  # noqa: E402

view = Matrix.Rotation(math.radians(90), 4, "X").inverted() @ Matrix.Translation((0, 3, 0))  # looking along +y
half = 0.6
proj = Matrix.Diagonal((1 / half, 1 / half, -0.1, 1.0))
rv3d = types.SimpleNamespace(is_perspective=False, view_matrix=view, perspective_matrix=proj @ view,
                             view_perspective="ORTHO")
region = types.SimpleNamespace(width=1000, height=1000, x=0, y=0)
redraws = []
context = types.SimpleNamespace(region=region, region_data=rv3d, area=types.SimpleNamespace(tag_redraw=lambda: redraws.append(1)))
op = types.SimpleNamespace(state=tool.ToolState(bull, wm, pushed.append), finish=lambda c: redraws.append("finish"))
wm.pattern, wm.scale = "eye1", 0.05
n = len(jz.placements)
# the pixel of the front view's centre column, a little below the middle: on the flank
px = (500, 480)
ev = types.SimpleNamespace(type="MOUSEMOVE", value="NOTHING", mouse_region_x=px[0], mouse_region_y=px[1],
                           ctrl=False, shift=False)
check(tool.JIANZHI_OT_place_tool.modal(op, context, ev) == {"PASS_THROUGH"} and op.state.preview,
      "the operator's modal: a mouse move over the flank through its view gives the outline preview")
for value in ("PRESS", "RELEASE"):
    ev.type, ev.value = "LEFTMOUSE", value
    tool.JIANZHI_OT_place_tool.modal(op, context, ev)
check(len(jz.placements) == n + 1 and jz.placements[n].status.startswith("cut"),
      "and a click there places an eye through the view's ray: " + jz.placements[n].status)
placed = mw @ centre(n)
check(placed.y < 0 and abs(placed.x) < 0.01, f"on the side the view looks at, under the pixel ({tuple(round(c, 3) for c in placed)})")
ev.type, ev.value = "ESC", "PRESS"
check(tool.JIANZHI_OT_place_tool.modal(op, context, ev) == {"FINISHED"} and "finish" in redraws, "Esc finishes it")
print("all tool checks passed")
