"""The placement tool (modal, in the 3D viewport). A click on the active mesh places the menu's
pattern; pressing on a placement and dragging moves it (its outline follows the surface under
the mouse; the cut is made on release); the wheel scales the placement being dragged or the one
under the mouse (Ctrl: rotate, Shift: the region's k) and zooms the view anywhere else; S or B
starts a strip or a boundary, clicks add surface points to it, Enter places the pattern along or
inside them, Backspace drops the last point and Esc drops the stroke; Esc or right click
otherwise leaves the tool.

Blender's ray cast gives the point of the cut mesh under the mouse; its anchor is found on the
base mesh (Session.closest_anchor: the base face it lies in and its barycentric coordinates
there). The preview is the pattern's own outline (jianzhi.pattern_outline, the motif loops in
pattern units) laid in the tangent plane at the point with the placement's scale and rotation
and pressed onto the surface (closest points): nothing is cut until the mouse is released.

The gestures live in ToolState, which takes plain events (ToolEvent) and a function giving the
hit under the mouse, so a script or a headless test drives it as the operator does."""
import json
import math

import bpy
import mathutils

from . import document, operators
from .core import jianzhi

DRAG_PIXELS = 5  # a press that moves less than this before its release is a click
STEP_SCALE = 1.1
STEP_DEG = 5.0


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


def _radius(obj, pattern, scale, statuses=None):
    """The pattern radius (model units) at scale, from a cut placement of that pattern (statuses:
    the session's, when the caller has them)."""
    if statuses is None:
        statuses = document.session(obj).status if obj.jianzhi.enabled else []
    for p, st in zip(obj.jianzhi.placements, statuses):
        if p.pattern == pattern and st["cut"] and p.scale > 0:
            return st["report"]["pattern_radius"] * scale / p.scale
    return 0.6 * scale


_outlines = {}  # (pattern, params JSON) -> the motif loops, or None where there are none


def pattern_loops(pattern, params=None):
    """The pattern's motif loops in pattern units (jianzhi.pattern_outline), kept per pattern and
    parameters; None for a pattern that needs points or a region (then a circle stands in)."""
    key = (pattern, json.dumps(params or {}, sort_keys=True))
    if key not in _outlines:
        try:
            _outlines[key] = [loop.tolist() for loop in jianzhi.pattern_outline(pattern, params or None)] or None
        except jianzhi.Error:
            _outlines[key] = None
        if len(_outlines) > 64:
            _outlines.pop(next(iter(_outlines)))
    return _outlines[key]


def tangent_frame(obj, normal):
    """(right, up) at a surface normal (local): up is the world's Z (Blender's screen up of the
    document's default camera) pressed into the tangent plane, as a placement's +y."""
    n = normal.normalized()
    up = (obj.matrix_world.inverted().to_3x3() @ mathutils.Vector((0, 0, 1))).normalized()
    up = up - up.dot(n) * n
    if up.length < 1e-6:
        up = n.orthogonal()
    up.normalize()
    return up.cross(n).normalized(), up


def outline_on_surface(obj, pattern, params, scale, rotation_deg, point, normal, radius=None):
    """The preview: world polylines (closed) of the pattern's outline at a local surface point,
    scaled and rotated as a placement, each point pressed onto the mesh and lifted a little off
    it so that the line shows over the surface."""
    loops = pattern_loops(pattern, params)
    if loops is None:
        r = radius if radius is not None else _radius(obj, pattern, scale)
        loops = [[(r / scale * math.cos(a), r / scale * math.sin(a)) for a in
                  (2 * math.pi * k / 48 for k in range(48))]] if scale > 0 else []
    right, up = tangent_frame(obj, normal)
    c, s = math.cos(math.radians(rotation_deg)), math.sin(math.radians(rotation_deg))
    lift = 1e-3 * max(obj.dimensions) / max(max(obj.scale), 1e-12) if obj.dimensions.length else 1e-4
    mw = obj.matrix_world
    out = []
    for loop in loops:
        line = []
        for x, y in loop:
            u, v = scale * (c * x - s * y), scale * (s * x + c * y)
            q = point + u * right + v * up
            ok, loc, n, _ = obj.closest_point_on_mesh(q)
            if ok:
                q = loc + lift * n
            line.append(tuple(mw @ q))
        if line:
            line.append(line[0])
            out.append(line)
    return out


class ToolEvent:
    """What the tool reads of a Blender event: type, value, modifier keys, the mouse in region
    pixels. Made from a Blender event (of_event) or by hand in a script or a test."""

    def __init__(self, type, value="PRESS", xy=(0, 0), ctrl=False, shift=False):
        self.type, self.value, self.xy, self.ctrl, self.shift = type, value, tuple(xy), ctrl, shift

    @staticmethod
    def of_event(event):
        return ToolEvent(event.type, event.value, (event.mouse_region_x, event.mouse_region_y), event.ctrl, event.shift)


class ToolState:
    """The tool's gestures on obj. handle(event, hit) returns what the modal operator returns:
    "RUNNING_MODAL" (the tool took the event), "PASS_THROUGH" (Blender's own: the view zooms,
    rotates) or "FINISHED" (the tool is left). hit() gives the hit under event.xy as hit_anchor
    does (or None), ray() the mouse's ray (world origin, direction) or None; they are called
    only for the events that need them."""

    def __init__(self, obj, settings, undo_push=None):
        document.enable(obj)  # its base mesh is what the hits are found on
        self.obj = obj
        self.settings = settings     # .pattern and .scale of what a click places (wm.jianzhi)
        self.undo_push = undo_push or (lambda message: None)
        self.press = None            # (placement under the press or None, its hit, its pixel)
        self.dragging = None         # the placement being moved
        self.hover = None            # the placement under the mouse
        self.stroke = None           # "strip" | "boundary" while one is drawn
        self.points = []             # its anchors, and their world points for drawing
        self.world_points = []
        self.preview = []            # world polylines to draw
        self.ray = lambda: None

    # --- which placement -----------------------------------------------------------------

    def placement_at(self, hit, ray=None):
        """The placement under the mouse: the one whose centre lies within its pattern's radius of
        the mouse's ray (so a hole of it, where the ray goes through, counts) and not behind the
        surface the ray meets; the nearest to the ray of those. Without the ray, the one within
        its radius of the hit point. None when there is none."""
        jz = self.obj.jianzhi
        if not jz.enabled or (hit is None and ray is None):
            return None
        if ray is not None:
            inv = self.obj.matrix_world.inverted()
            o, d = inv @ ray[0], (inv.to_3x3() @ ray[1]).normalized()
            t_hit = (hit[1] - o).dot(d) if hit is not None else math.inf
        best, best_d = None, None
        statuses = document.session(self.obj).status
        for i, p in enumerate(jz.placements):
            c = anchor_point(self.obj, document._anchor(p.anchor))
            st = statuses[i] if i < len(statuses) else None
            r = st["report"]["pattern_radius"] if st and st["cut"] else _radius(self.obj, p.pattern, p.scale, statuses)
            if ray is not None:
                t = (c - o).dot(d)
                if t <= 0 or t > t_hit + r:
                    continue
                dist = (o + t * d - c).length
            else:
                dist = (c - hit[1]).length
            if dist < r and (best_d is None or dist < best_d):
                best, best_d = i, dist
        return best

    def target(self):
        """The placement the wheel edits: the one being dragged, else the one under the mouse."""
        n = len(self.obj.jianzhi.placements)
        for i in (self.dragging, self.hover):
            if i is not None and i < n:
                return i
        return None

    # --- preview ---------------------------------------------------------------------------

    def set_preview(self, hit):
        if hit is None:
            self.preview = []
            return
        _, loc, normal = hit
        jz = self.obj.jianzhi
        i = self.dragging
        if i is not None and i < len(jz.placements):
            p = jz.placements[i]
            d = document.placement_dict(p)
            self.preview = outline_on_surface(self.obj, p.pattern, d["params"], p.scale, p.rotation_deg, loc, normal)
        else:
            wm = self.settings
            self.preview = outline_on_surface(self.obj, wm.pattern, None, wm.scale, 0.0, loc, normal)

    # --- events ----------------------------------------------------------------------------

    def handle(self, ev, hit, ray=None):
        press = ev.value == "PRESS"
        self.ray = ray or (lambda: None)
        if ev.type == "ESC" and press and self.stroke:
            self.cancel_stroke()
            return "RUNNING_MODAL"
        if ev.type in {"ESC", "RIGHTMOUSE"} and press:
            return "FINISHED"
        if ev.type in {"S", "B"} and press and self.dragging is None:
            self.stroke = "strip" if ev.type == "S" else "boundary"
            self.points, self.world_points, self.preview = [], [], []
            return "RUNNING_MODAL"
        if self.stroke and ev.type == "BACK_SPACE" and press:
            if self.points:
                self.points.pop()
                self.world_points.pop()
            return "RUNNING_MODAL"
        if self.stroke and ev.type in {"RET", "NUMPAD_ENTER"} and press:
            self.place_stroke()
            return "RUNNING_MODAL"
        if ev.type == "MOUSEMOVE":
            return self.on_move(ev, hit)
        if ev.type == "LEFTMOUSE":
            return self.on_left(ev, hit, press)
        if ev.type in {"WHEELUPMOUSE", "WHEELDOWNMOUSE"}:
            return self.on_wheel(ev, hit)
        return "PASS_THROUGH"

    def on_move(self, ev, hit):
        if self.press is not None and self.dragging is None and self.press[0] is not None:
            x0, y0 = self.press[2]
            if math.hypot(ev.xy[0] - x0, ev.xy[1] - y0) >= DRAG_PIXELS:
                self.dragging = self.press[0]
        h = hit()
        if self.stroke:
            self.preview = []
        else:
            if self.dragging is None:
                self.hover = self.placement_at(h, self.ray())
            self.set_preview(h)
        return "PASS_THROUGH" if self.press is None and self.dragging is None else "RUNNING_MODAL"

    def on_left(self, ev, hit, press):
        if press:
            h = hit()
            if h is None:
                return "PASS_THROUGH"
            if self.stroke:
                self.points.append(h[0])
                self.world_points.append(tuple(self.obj.matrix_world @ h[1]))
                return "RUNNING_MODAL"
            i = self.placement_at(h, self.ray())
            if i is not None:
                self.obj.jianzhi.active = i
            self.press = (i, h, ev.xy)
            return "RUNNING_MODAL"
        if self.press is None:
            return "PASS_THROUGH"
        start, self.press = self.press, None
        h = hit()
        if self.dragging is not None:
            i, self.dragging = self.dragging, None
            if h is not None:
                self.move(i, h[0])
            return "RUNNING_MODAL"
        # a click, on a placement or not, places the menu's pattern where it was pressed
        self.place(start[1][0])
        return "RUNNING_MODAL"

    def on_wheel(self, ev, hit):
        if self.dragging is None:
            self.hover = self.placement_at(hit(), self.ray())
        i = self.target()
        if i is None:
            return "PASS_THROUGH"  # not over a placement: the view zooms
        p = self.obj.jianzhi.placements[i]
        up = ev.type == "WHEELUPMOUSE"
        if ev.ctrl:
            p.rotation_deg += STEP_DEG if up else -STEP_DEG
        elif ev.shift:
            p.region_k = max(1.0, p.region_k * (STEP_SCALE if up else 1 / STEP_SCALE))
        else:
            p.scale *= STEP_SCALE if up else 1 / STEP_SCALE
        self.undo_push("jianzhi: edit placement")
        if self.dragging is not None and self.preview:
            h = hit()
            if h is not None:
                self.set_preview(h)
        return "RUNNING_MODAL"

    # --- what the gestures do --------------------------------------------------------------

    def place(self, anchor):
        wm = self.settings
        operators.add_placement(self.obj, wm.pattern, anchor, wm.scale)
        self.undo_push("jianzhi: place " + wm.pattern)

    def move(self, i, anchor):
        p = self.obj.jianzhi.placements[i]
        with document.suspended():
            p.anchor.face = anchor["face"]
            p.anchor.barycentric = anchor["barycentric"]
        document.rebuild(self.obj)
        self.undo_push("jianzhi: move placement")

    def place_stroke(self):
        need = 2 if self.stroke == "strip" else 3
        if len(self.points) >= need:
            wm = self.settings
            key = "curve" if self.stroke == "strip" else "boundary"
            region = {"mode": self.stroke, key: list(self.points)}
            if self.stroke == "strip":  # a width the panel can change after: a quarter of the stroke's length
                pts = [mathutils.Vector(q) for q in self.world_points]
                length = sum((b - a).length for a, b in zip(pts, pts[1:]))
                region["width"] = 0.25 * length / max(max(self.obj.scale), 1e-12)
            seed = self.points[0]
            if self.stroke == "boundary":  # the seed inside the curve: the surface point nearest its centroid
                local = [anchor_point(self.obj, q) for q in self.points]
                centroid = sum(local, mathutils.Vector()) / len(local)
                ok, loc, _, _ = self.obj.closest_point_on_mesh(centroid)
                if ok:
                    seed = surface_anchor(self.obj, loc)
            operators.add_placement(self.obj, wm.pattern, seed, wm.scale, region=region)
            self.undo_push("jianzhi: place " + wm.pattern + " in a " + self.stroke)
        self.cancel_stroke()

    def cancel_stroke(self):
        self.stroke, self.points, self.world_points = None, [], []


def _undo_push(message):
    bpy.ops.ed.undo_push(message=message)


class JIANZHI_OT_place_tool(bpy.types.Operator):
    """Click on the mesh to place the selected pattern; drag a placement to move it, wheel over
    it to scale (Ctrl: rotate), S / B to draw a strip / boundary, Esc to finish"""
    bl_idname = "jianzhi.place_tool"
    bl_label = "jianzhi Placement Tool"
    bl_options = {"REGISTER", "UNDO"}

    def invoke(self, context, event):
        obj = context.active_object
        if context.area.type != "VIEW_3D" or obj is None or obj.type != "MESH":
            self.report({"WARNING"}, "jianzhi: needs a 3D viewport and an active mesh")
            return {"CANCELLED"}
        self.state = ToolState(obj, context.window_manager.jianzhi, _undo_push)
        self._handle = bpy.types.SpaceView3D.draw_handler_add(self.draw_overlay, (), "WINDOW", "POST_VIEW")
        context.window_manager.modal_handler_add(self)
        context.workspace.status_text_set(
            "jianzhi: click to place, drag a placement to move it, wheel over it: scale (Ctrl rotate, "
            "Shift region k), S strip, B boundary (click points, Enter place, Backspace undo a point, "
            "Esc drop), Esc done")
        return {"RUNNING_MODAL"}

    def finish(self, context):
        bpy.types.SpaceView3D.draw_handler_remove(self._handle, "WINDOW")
        context.workspace.status_text_set(None)
        context.area.tag_redraw()

    def modal(self, context, event):
        from bpy_extras import view3d_utils
        ev = ToolEvent.of_event(event)
        region, rv3d = context.region, context.region_data

        def ray():
            if region is None or rv3d is None:
                return None
            return (view3d_utils.region_2d_to_origin_3d(region, rv3d, ev.xy),
                    view3d_utils.region_2d_to_vector_3d(region, rv3d, ev.xy))

        def hit():
            r = ray()
            return hit_anchor(self.state.obj, *r) if r is not None else None

        result = self.state.handle(ev, hit, ray)
        context.area.tag_redraw()
        if result == "FINISHED":
            self.finish(context)
        return {result}

    def draw_overlay(self):
        import gpu
        from gpu_extras.batch import batch_for_shader
        try:
            shader = gpu.shader.from_builtin("UNIFORM_COLOR")
        except ValueError:  # Blender before 3.4's shader names
            shader = gpu.shader.from_builtin("3D_UNIFORM_COLOR")
        gpu.state.line_width_set(2.0)
        st = self.state
        for line in st.preview:
            batch = batch_for_shader(shader, "LINE_STRIP", {"pos": line})
            shader.uniform_float("color", (0.91, 0.69, 0.29, 1.0))
            batch.draw(shader)
        if st.world_points:
            pts = list(st.world_points)
            if st.stroke == "boundary" and len(pts) > 2:
                pts.append(pts[0])
            batch = batch_for_shader(shader, "LINE_STRIP" if len(pts) > 1 else "POINTS", {"pos": pts})
            shader.uniform_float("color", (0.78, 0.06, 0.18, 1.0))
            batch.draw(shader)


def register():
    bpy.utils.register_class(JIANZHI_OT_place_tool)


def unregister():
    bpy.utils.unregister_class(JIANZHI_OT_place_tool)
