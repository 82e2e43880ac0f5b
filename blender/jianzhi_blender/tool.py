"""The placement tool (modal, in the 3D viewport): click on the active mesh to place the
menu's pattern, drag a placement to move it (a preview circle follows the mouse; the cut is made
on release), wheel to scale (Ctrl: rotate, Shift: the region's k), S or B to draw a strip or a
boundary by clicking points on the surface (Enter places, Backspace drops the last point), Esc
or right click to leave. Blender's ray cast gives the face of the cut mesh under the mouse; the
point it meets is found on the base mesh (Session.closest_anchor: the base face it lies in and
its barycentric coordinates there)."""
import math

import bpy
import gpu
import mathutils
from bpy_extras import view3d_utils
from gpu_extras.batch import batch_for_shader

from . import document, operators


def hit_anchor(obj, origin_world, direction_world):
    """The base-mesh anchor under a world ray on obj: ({"face", "barycentric"}, local point,
    local normal), or None on a miss."""
    inv = obj.matrix_world.inverted()
    o = inv @ origin_world
    d = (inv.to_3x3() @ direction_world).normalized()
    ok, loc, normal, index = obj.ray_cast(o, d)
    if not ok:
        return None
    return surface_anchor(obj, loc), loc, normal


def surface_anchor(obj, local_point):
    """The anchor on the base mesh of a point on the cut mesh: the cut faces lie in the base
    faces, so the base point nearest it is the point itself, in the base face that holds it."""
    a = document.session(obj).closest_anchor(tuple(local_point))
    a.pop("distance")
    return a


def anchor_point(obj, anchor):
    """The local point an anchor names (its barycentric coordinates are in jianzhi's corner order)."""
    return mathutils.Vector(document.session(obj).anchor_point(anchor))


def _radius(obj, pattern, scale):
    """The pattern radius (model units) at scale, from a cut placement of that pattern."""
    for p, st in zip(obj.jianzhi.placements, document.session(obj).status if obj.jianzhi.enabled else []):
        if p.pattern == pattern and st["cut"] and p.scale > 0:
            return st["report"]["pattern_radius"] * scale / p.scale
    return 0.6 * scale


class JIANZHI_OT_place_tool(bpy.types.Operator):
    """Click on the mesh to place the selected pattern; drag to move, wheel to scale (Ctrl: rotate),
    S / B to draw a strip / boundary, Esc to finish"""
    bl_idname = "jianzhi.place_tool"
    bl_label = "jianzhi Placement Tool"
    bl_options = {"REGISTER", "UNDO"}

    def invoke(self, context, event):
        obj = context.active_object
        if context.area.type != "VIEW_3D" or obj is None or obj.type != "MESH":
            self.report({"WARNING"}, "jianzhi: needs a 3D viewport and an active mesh")
            return {"CANCELLED"}
        self.obj = obj
        self.dragging = None      # index of the placement being moved, or "new"
        self.preview = None       # (world centre, world normal, radius)
        self.stroke = None        # "strip" | "boundary" while drawing one
        self.points = []          # its anchors, and their world points for drawing
        self.world_points = []
        self._handle = bpy.types.SpaceView3D.draw_handler_add(self.draw_overlay, (), "WINDOW", "POST_VIEW")
        context.window_manager.modal_handler_add(self)
        context.workspace.status_text_set(
            "jianzhi: click to place, drag to move, wheel scale, Ctrl+wheel rotate, Shift+wheel region k, "
            "S strip, B boundary, Enter finish stroke, Esc done")
        return {"RUNNING_MODAL"}

    def finish(self, context):
        bpy.types.SpaceView3D.draw_handler_remove(self._handle, "WINDOW")
        context.workspace.status_text_set(None)
        context.area.tag_redraw()

    def ray(self, context, event):
        region, rv3d = context.region, context.region_data
        xy = (event.mouse_region_x, event.mouse_region_y)
        origin = view3d_utils.region_2d_to_origin_3d(region, rv3d, xy)
        direction = view3d_utils.region_2d_to_vector_3d(region, rv3d, xy)
        return hit_anchor(self.obj, origin, direction)

    def nearest_placement(self, local):
        jz = self.obj.jianzhi
        if not jz.enabled:
            return None
        best, best_d = None, None
        for i, p in enumerate(jz.placements):
            a = {"face": p.anchor.face, "barycentric": list(p.anchor.barycentric)}
            d = (anchor_point(self.obj, a) - local).length
            if d < _radius(self.obj, p.pattern, p.scale) and (best_d is None or d < best_d):
                best, best_d = i, d
        return best

    def set_preview(self, hit, pattern, scale):
        if hit is None:
            self.preview = None
            return
        _, loc, normal = hit
        mw = self.obj.matrix_world
        self.preview = (mw @ loc, (mw.to_3x3() @ normal).normalized(), _radius(self.obj, pattern, scale))

    def modal(self, context, event):
        context.area.tag_redraw()
        wm = context.window_manager.jianzhi
        jz = self.obj.jianzhi
        if event.type in {"ESC", "RIGHTMOUSE"} and event.value == "PRESS":
            self.finish(context)
            return {"FINISHED"}
        if event.type in {"S", "B"} and event.value == "PRESS":
            self.stroke = "strip" if event.type == "S" else "boundary"
            self.points, self.world_points = [], []
            return {"RUNNING_MODAL"}
        if self.stroke and event.type == "BACK_SPACE" and event.value == "PRESS" and self.points:
            self.points.pop()
            self.world_points.pop()
            return {"RUNNING_MODAL"}
        if self.stroke and event.type in {"RET", "NUMPAD_ENTER"} and event.value == "PRESS":
            self.place_stroke(wm)
            return {"RUNNING_MODAL"}
        if event.type == "MOUSEMOVE":
            hit = self.ray(context, event)
            if isinstance(self.dragging, int) and self.dragging < len(jz.placements):
                p = jz.placements[self.dragging]
                self.set_preview(hit, p.pattern, p.scale)
            elif not self.stroke:
                self.set_preview(hit, wm.pattern, wm.scale)
            return {"RUNNING_MODAL"}
        if event.type == "LEFTMOUSE" and event.value == "PRESS":
            hit = self.ray(context, event)
            if hit is None:
                return {"PASS_THROUGH"}
            if self.stroke:
                self.points.append(hit[0])
                self.world_points.append(self.obj.matrix_world @ hit[1])
                return {"RUNNING_MODAL"}
            i = self.nearest_placement(hit[1])
            if i is not None:
                jz.active = i
            self.dragging = i if i is not None else "new"
            return {"RUNNING_MODAL"}
        if event.type == "LEFTMOUSE" and event.value == "RELEASE" and self.dragging is not None:
            hit = self.ray(context, event)
            if hit is not None:
                if self.dragging == "new":
                    operators.add_placement(self.obj, wm.pattern, hit[0], wm.scale)
                    bpy.ops.ed.undo_push(message="jianzhi: place " + wm.pattern)
                else:
                    p = jz.placements[self.dragging]
                    with document.suspended():
                        p.anchor.face = hit[0]["face"]
                        p.anchor.barycentric = hit[0]["barycentric"]
                    document.rebuild(self.obj)
                    bpy.ops.ed.undo_push(message="jianzhi: move placement")
            self.dragging = None
            return {"RUNNING_MODAL"}
        if event.type in {"WHEELUPMOUSE", "WHEELDOWNMOUSE"} and jz.enabled and jz.placements:
            up = event.type == "WHEELUPMOUSE"
            p = jz.placements[min(jz.active, len(jz.placements) - 1)]
            if event.ctrl:
                p.rotation_deg += 5 if up else -5
            elif event.shift:
                p.region_k = max(1.0, p.region_k * (1.1 if up else 1 / 1.1))
            else:
                p.scale *= 1.1 if up else 1 / 1.1
            bpy.ops.ed.undo_push(message="jianzhi: edit placement")
            return {"RUNNING_MODAL"}
        return {"PASS_THROUGH"}

    def place_stroke(self, wm):
        need = 2 if self.stroke == "strip" else 3
        if len(self.points) >= need:
            region = {"mode": self.stroke, ("curve" if self.stroke == "strip" else "boundary"): self.points}
            operators.add_placement(self.obj, wm.pattern, self.points[0], wm.scale, region=region)
            bpy.ops.ed.undo_push(message="jianzhi: place " + wm.pattern + " in a " + self.stroke)
        self.stroke, self.points, self.world_points = None, [], []

    def draw_overlay(self):
        try:
            shader = gpu.shader.from_builtin("UNIFORM_COLOR")
        except ValueError:  # Blender before 3.4's shader names
            shader = gpu.shader.from_builtin("3D_UNIFORM_COLOR")
        gpu.state.line_width_set(2.0)
        if self.preview is not None:
            c, n, r = self.preview
            t = n.orthogonal().normalized()
            b = n.cross(t)
            pts = [c + r * (math.cos(a) * t + math.sin(a) * b) + 1e-3 * r * n
                   for a in (2 * math.pi * k / 48 for k in range(49))]
            batch = batch_for_shader(shader, "LINE_STRIP", {"pos": [tuple(p) for p in pts]})
            shader.uniform_float("color", (0.91, 0.69, 0.29, 1.0))
            batch.draw(shader)
        if len(self.world_points) >= 1:
            pts = [tuple(p) for p in self.world_points]
            if self.stroke == "boundary" and len(pts) > 2:
                pts.append(pts[0])
            batch = batch_for_shader(shader, "LINE_STRIP" if len(pts) > 1 else "POINTS", {"pos": pts})
            shader.uniform_float("color", (0.78, 0.06, 0.18, 1.0))
            batch.draw(shader)


def register():
    bpy.utils.register_class(JIANZHI_OT_place_tool)


def unregister():
    bpy.utils.unregister_class(JIANZHI_OT_place_tool)
