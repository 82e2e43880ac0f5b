"""Operators, for the panel and for scripts: bpy.ops.jianzhi.place, import_scene, export_scene,
export_cut_svgs, apply (bake), remove (restore the original mesh), paper_material. Each is one
undo step."""
import json
import math
import os
import re

import bpy
import numpy as np
from bpy.props import FloatProperty, FloatVectorProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import document, material, schema
from .core import jianzhi


def _active_mesh(context):
    obj = context.active_object
    return obj if obj is not None and obj.type == "MESH" else None


def add_placement(obj, pattern, anchor, scale=1.0, rotation=0.0, params=None, region=None):
    """Appends a placement at a base-mesh anchor {"face", "barycentric"} and cuts it."""
    document.enable(obj)
    jz = obj.jianzhi
    with document.suspended():
        p = jz.placements.add()
        d = {"pattern": pattern, "anchor": anchor, "scale": scale, "rotation_deg": rotation,
             "params": dict(params or {})}
        if region:
            d["region"] = region
        document.set_placement(p, d)
        jz.active = len(jz.placements) - 1
    return document.rebuild(obj)


def _params_problem(pattern, params):
    """What is wrong with params for pattern, as the scene reader would say it (a name the
    pattern does not have, a value outside the schema's range), or None. Blender's properties
    would otherwise drop the unknown names and clamp the values without a word."""
    if not isinstance(params, dict):
        return "must be a JSON object of parameter names and values"
    known = {q["name"]: q for q in schema.params_of(pattern)}
    for name, value in params.items():
        q = known.get(name)
        if q is None:
            return f"pattern '{pattern}' has no parameter '{name}' (one of: {', '.join(known)})"
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f"{name}: must be a number"
        if not q["min"] <= value <= q["max"]:
            return f"pattern '{pattern}': parameter '{name}' = {value:g} is out of range [{q['min']:g}, {q['max']:g}]"
    return None


class JIANZHI_OT_place(bpy.types.Operator):
    """Place a pattern at the surface point of the active object nearest a location"""
    bl_idname = "jianzhi.place"
    bl_label = "Place Pattern"
    bl_options = {"REGISTER", "UNDO"}

    pattern: StringProperty(name="Pattern", default="eye1", description="Pattern id (jianzhi patterns)")
    location: FloatVectorProperty(name="Location", size=3, subtype="XYZ",
                                  description="World point; the nearest surface point gets the pattern")
    scale: FloatProperty(name="Scale", default=1.0, min=1e-4)
    rotation: FloatProperty(name="Rotation", default=0.0, description="Degrees, counter-clockwise on screen")
    params_json: StringProperty(name="Parameters", default="{}", description='JSON object, e.g. {"l_e": 1.2}')

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None:
            self.report({"ERROR"}, "jianzhi: select a mesh object")
            return {"CANCELLED"}
        if self.pattern not in schema.BY_ID:
            self.report({"ERROR"}, f"jianzhi: unknown pattern '{self.pattern}' (one of: {', '.join(schema.BY_ID)})")
            return {"CANCELLED"}
        try:
            params = json.loads(self.params_json or "{}")
        except json.JSONDecodeError as e:
            self.report({"ERROR"}, f"jianzhi: params_json: {e}")
            return {"CANCELLED"}
        problem = _params_problem(self.pattern, params)
        if problem:
            self.report({"ERROR"}, "jianzhi: params_json: " + problem)
            return {"CANCELLED"}
        document.enable(obj)
        local = obj.matrix_world.inverted() @ __import__("mathutils").Vector(self.location)
        anchor = document.session(obj).closest_anchor(tuple(local))
        anchor.pop("distance")
        add_placement(obj, self.pattern, anchor, self.scale, self.rotation, params)
        st = obj.jianzhi.placements[-1].status
        if st.startswith("not cut"):
            self.report({"WARNING"}, "jianzhi: " + st)
        return {"FINISHED"}


def _import_tracks(obj, anim, fps, frame_start):
    """animate's tracks of parameters, scale and rotation as keyframes (smooth -> Bezier with
    clamped automatic handles, linear, step -> constant). Returns the targets left out."""
    skipped = []
    if not anim:
        return skipped
    ad = obj.animation_data or obj.animation_data_create()
    if ad.action is None:
        ad.action = bpy.data.actions.new(obj.name + " jianzhi")
    pat = re.compile(r"^placements\[(\d+)\]\.(params\.(\w+)|scale|rotation_deg)$")
    for tr in anim.get("tracks", []):
        m = pat.match(tr.get("target", ""))
        if not m or int(m.group(1)) >= len(obj.jianzhi.placements):
            skipped.append(tr.get("target", "?"))
            continue
        i = int(m.group(1))
        p = obj.jianzhi.placements[i]
        prop = schema.param_prop(p.pattern, m.group(3)) if m.group(3) else m.group(2)
        path = f"jianzhi.placements[{i}].{prop}"
        fc = ad.action.fcurves.find(path) or ad.action.fcurves.new(path)
        keys = tr.get("keys", [])
        fc.keyframe_points.add(len(keys))
        interp = {"step": "CONSTANT", "linear": "LINEAR"}.get(tr.get("interpolation", "linear"), "BEZIER")
        for kp, k in zip(fc.keyframe_points, keys):
            kp.co = (frame_start + k["t"] * fps, k["value"])
            kp.interpolation = interp
            kp.handle_left_type = kp.handle_right_type = "AUTO_CLAMPED"
        fc.update()
    duration = anim.get("duration") or max((k["t"] for tr in anim.get("tracks", []) for k in tr.get("keys", [])),
                                           default=0)
    if duration > 0:
        bpy.context.scene.frame_end = frame_start + int(math.ceil(duration * fps))
    return skipped


def _surface_anchors(path, doc):
    """The document with every pixel (anchors, strokes) resolved on the base mesh at the
    scene camera, as jianzhi resolves them: a Blender object has no screen of its own."""
    needs = any("pixel" in p.get("anchor", {}) or any("pixel" in q for key in ("curve", "boundary")
                                                      for q in p.get("region", {}).get(key, []))
                for p in doc.get("placements", []))
    if not needs:
        return doc
    s = jianzhi.Session(path, keep_going=True)
    for p, a in zip(doc["placements"], s.anchors):
        if "pixel" in p.get("anchor", {}) and a is not None:
            p["anchor"] = a
        for key in ("curve", "boundary"):
            pts = p.get("region", {}).get(key, [])
            for k, q in enumerate(pts):
                if "pixel" in q:
                    pts[k] = jianzhi.pick(path, q["pixel"])["anchor"]
    return doc


def import_scene(context, path):
    """A scene file as a new object: its mesh, its placements (animatable), its tracks."""
    with open(path) as f:
        doc = json.load(f)
    jianzhi.Session(path, keep_going=True)  # the file's own checks, named errors included
    mesh_path = os.path.join(os.path.dirname(os.path.abspath(path)), doc["mesh"])
    v, f = jianzhi.read_mesh(mesh_path)
    name = os.path.splitext(os.path.basename(doc["mesh"]))[0]
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(v))
    me.loops.add(3 * len(f))
    me.polygons.add(len(f))
    me.vertices.foreach_set("co", v.astype(np.float32).ravel())
    me.loops.foreach_set("vertex_index", f.ravel())
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * len(f), 3, dtype=np.int32))
    if not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly:  # derived from loop_start in 4.0
        me.polygons.foreach_set("loop_total", np.full(len(f), 3, np.int32))
    me.update(calc_edges=True)
    obj = bpy.data.objects.new(name, me)
    context.collection.objects.link(obj)
    if doc.get("camera", {}).get("up", [0, 1, 0])[1] > 0.5:
        obj.rotation_euler = (math.pi / 2, 0, 0)  # a Y-up model stands up in Blender's Z-up world
    context.view_layer.objects.active = obj
    obj.select_set(True)
    doc = _surface_anchors(path, doc)
    document.enable(obj)
    jz = obj.jianzhi
    with document.suspended():
        jz.camera_json = json.dumps(doc["camera"])
        jz.look_json = json.dumps(doc["look"]) if "look" in doc else ""
        for d in doc.get("placements", []):
            document.set_placement(jz.placements.add(), d)
    scene = context.scene
    skipped = _import_tracks(obj, doc.get("animation"), scene.render.fps / scene.render.fps_base,
                             scene.frame_start)
    document.rebuild(obj, force=True)
    return obj, skipped


class JIANZHI_OT_import_scene(bpy.types.Operator, ImportHelper):
    """Import a jianzhi scene file: its mesh as a new object, its placements and animation"""
    bl_idname = "jianzhi.import_scene"
    bl_label = "Import jianzhi Scene"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        try:
            obj, skipped = import_scene(context, self.filepath)
        except jianzhi.Error as e:
            self.report({"ERROR"}, "jianzhi: " + e.message)
            return {"CANCELLED"}
        if skipped:
            self.report({"WARNING"}, "jianzhi: tracks not imported (anchors, camera): " + ", ".join(skipped))
        return {"FINISHED"}


MESH_HEADER = "# jianzhi base mesh of Blender object "


class ExportRefused(ValueError):
    """An export that would write over a file jianzhi did not write."""


def _own_mesh_file(path):
    """Whether path is a base mesh an earlier export_scene wrote (its first line says so)."""
    try:
        with open(path, errors="replace") as f:
            return f.readline().startswith(MESH_HEADER)
    except OSError:
        return False


def export_scene(obj, path):
    """The object's document as a scene file, its base mesh (triangulated as the document
    counts faces) beside it as PATH_STEM.obj, so `jianzhi apply` cuts the same triangles.
    A PATH_STEM.obj that an earlier export did not write (the artist's own model, say) is not
    written over: ExportRefused, and nothing is written."""
    v, f = document.base_arrays(obj)
    folder = os.path.dirname(os.path.abspath(path))
    stem = os.path.basename(path).split(".")[0] or "scene"
    mesh_name = stem + ".obj"
    mesh_path = os.path.join(folder, mesh_name)
    if os.path.abspath(path) == mesh_path:
        raise ExportRefused(f"{path}: the scene file would have its base mesh's name: give it the extension .json")
    if os.path.exists(mesh_path) and not _own_mesh_file(mesh_path):
        raise ExportRefused(f"{mesh_path}: exists and is not a base mesh jianzhi exported, so it is not written "
                            "over: export the scene under another name or into another folder")
    lines = [MESH_HEADER + obj.name]
    lines += ["v %r %r %r" % tuple(map(float, p)) for p in v]
    lines += ["f %d %d %d" % tuple(int(i) + 1 for i in t) for t in f]
    _write_atomically(mesh_path, "\n".join(lines) + "\n")
    doc = document.document(obj, mesh=mesh_name)
    _write_atomically(path, json.dumps(doc, indent=2) + "\n")
    return path


def _write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


class JIANZHI_OT_export_scene(bpy.types.Operator, ExportHelper):
    """Export the active object's document as a jianzhi scene file (and its base mesh beside it)"""
    bl_idname = "jianzhi.export_scene"
    bl_label = "Export jianzhi Scene"
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None or not obj.jianzhi.enabled:
            self.report({"ERROR"}, "jianzhi: the active object has no jianzhi placements")
            return {"CANCELLED"}
        try:
            export_scene(obj, self.filepath)
        except ExportRefused as e:
            self.report({"ERROR"}, "jianzhi: " + str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class JIANZHI_OT_export_cut_svgs(bpy.types.Operator):
    """Write one cut file (SVG, cut and score layers) per cut placement into a folder"""
    bl_idname = "jianzhi.export_cut_svgs"
    bl_label = "Export Cut Files"
    directory: StringProperty(subtype="DIR_PATH")
    mm_per_unit: FloatProperty(name="mm per unit", default=1.0, min=1e-6)

    def invoke(self, context, event):
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None or not obj.jianzhi.enabled:
            self.report({"ERROR"}, "jianzhi: the active object has no jianzhi placements")
            return {"CANCELLED"}
        document.rebuild(obj)
        try:
            written = document.session(obj).export_cut_svgs(self.directory, self.mm_per_unit)
        except jianzhi.Error as e:
            self.report({"ERROR"}, "jianzhi: " + e.message)
            return {"CANCELLED"}
        self.report({"INFO"}, f"jianzhi: wrote {len(written)} cut files")
        return {"FINISHED"}


class JIANZHI_OT_apply(bpy.types.Operator):
    """Bake the cut into a plain mesh: the holes stay, jianzhi's placements and base mesh go"""
    bl_idname = "jianzhi.apply"
    bl_label = "Apply (Bake) Cut"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None or not obj.jianzhi.enabled:
            return {"CANCELLED"}
        document.rebuild(obj)
        document.bake(obj)
        return {"FINISHED"}


class JIANZHI_OT_remove(bpy.types.Operator):
    """Remove jianzhi from the active object: its original mesh comes back"""
    bl_idname = "jianzhi.remove"
    bl_label = "Remove jianzhi (Restore Original)"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None or not obj.jianzhi.enabled:
            return {"CANCELLED"}
        document.restore_original(obj)
        return {"FINISHED"}


class JIANZHI_OT_remove_placement(bpy.types.Operator):
    """Delete the selected placement"""
    bl_idname = "jianzhi.remove_placement"
    bl_label = "Delete Placement"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None or not obj.jianzhi.enabled or not obj.jianzhi.placements:
            return {"CANCELLED"}
        jz = obj.jianzhi
        jz.placements.remove(jz.active)
        jz.active = max(0, min(jz.active, len(jz.placements) - 1))
        document.rebuild(obj)
        return {"FINISHED"}


class JIANZHI_OT_paper_material(bpy.types.Operator):
    """Give the active object the paper look: paper red, the darker inside, gold rims"""
    bl_idname = "jianzhi.paper_material"
    bl_label = "Paper Material"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = _active_mesh(context)
        if obj is None:
            return {"CANCELLED"}
        material.assign(obj)
        document.rebuild(obj, force=True)
        return {"FINISHED"}


classes = (JIANZHI_OT_place, JIANZHI_OT_import_scene, JIANZHI_OT_export_scene, JIANZHI_OT_export_cut_svgs,
           JIANZHI_OT_apply, JIANZHI_OT_remove, JIANZHI_OT_remove_placement, JIANZHI_OT_paper_material)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
