"""Blender properties of the jianzhi document: one JianzhiPlacement per placement, its pattern's
parameters generated from the schema (units, ranges and tooltips from `jianzhi patterns`), so
that keyframes and drivers animate them like any other property."""
import bpy
import bpy.utils.previews
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, FloatVectorProperty,
                       IntProperty, PointerProperty, StringProperty)

from . import schema

_previews = None


def pattern_items(self, context):
    """The pattern menu: every pattern of the schema, with its thumbnail where one was packed."""
    global _previews
    items = getattr(pattern_items, "cache", None)
    if items is not None:  # Blender asks at every read of a placement's pattern
        return items
    if _previews is None:
        _previews = bpy.utils.previews.new()
        for p in schema.PATTERNS:
            path = f"{schema.THUMBNAILS}/{p['id']}.png"
            try:
                _previews.load(p["id"], path, "IMAGE")
            except (KeyError, RuntimeError):
                pass
    items = []
    for i, p in enumerate(schema.PATTERNS):
        icon = _previews[p["id"]].icon_id if p["id"] in _previews else 0
        items.append((p["id"], p["title"], p["description"], icon, i))
    pattern_items.cache = items  # Blender needs the strings kept alive
    return items


def _changed(self, context):
    from . import document
    document.placement_changed(self)


class JianzhiAnchor(bpy.types.PropertyGroup):
    """A surface point: a triangle of the base mesh and barycentric coordinates in it."""
    face: IntProperty(name="Face", min=0, options=set(), update=_changed)
    barycentric: FloatVectorProperty(name="Barycentric", size=3, default=(1 / 3, 1 / 3, 1 / 3), options=set(),
                                     update=_changed)


def _unit_of(param):
    return {"model units": "LENGTH", "degrees": "NONE"}.get(param["unit"], "NONE")


def _placement_annotations():
    ann = {
        "pattern": EnumProperty(name="Pattern", items=pattern_items, update=_changed,
                                description="The paper-cut pattern (jianzhi patterns)"),
        "scale": FloatProperty(name="Scale", default=1.0, min=1e-4, soft_max=10.0, update=_changed,
                               description="Multiplies every length of the pattern"),
        "rotation_deg": FloatProperty(name="Rotation", default=0.0, soft_min=-180, soft_max=180, update=_changed,
                                      description="Degrees, counter-clockwise as the scene camera sees it"),
        "anchor": PointerProperty(type=JianzhiAnchor),
        "region_mode": EnumProperty(name="Region", update=_changed, items=[
            ("circle", "Circle", "Faces within k times the pattern radius of the anchor (§4.1)"),
            ("strip", "Strip", "Faces along a curve drawn on the model (§4.2)"),
            ("boundary", "Boundary", "Faces inside a closed curve drawn on the model (§4.2)")]),
        "region_k": FloatProperty(name="k", default=1.5, min=1.0, soft_max=5.0, update=_changed,
                                  description="Region radius as a multiple of the pattern radius"),
        "region_width": FloatProperty(name="Width", default=0.0, min=0.0, update=_changed, subtype="DISTANCE",
                                      description="Strip width (model units); 0 = from the pattern"),
        "curve": CollectionProperty(type=JianzhiAnchor, description="Strip: points of the central line"),
        "boundary": CollectionProperty(type=JianzhiAnchor, description="Boundary: points of the closed curve"),
        "mirror": BoolProperty(name="Mirror", default=False, update=_changed,
                               description="Also cut the mirror image across the model's symmetry plane"),
        "mirror_plane": EnumProperty(name="Plane", update=_changed, items=[
            ("auto", "Auto", "The principal plane the model is most symmetric about"),
            ("principal", "Principal", "The plane normal to a principal axis"),
            ("given", "Given", "The plane through a point with a normal (model coordinates)")]),
        "mirror_axis": IntProperty(name="Axis", default=0, min=0, max=2, update=_changed),
        "mirror_point": FloatVectorProperty(name="Point", size=3, subtype="XYZ", update=_changed,
                                            description="Given plane: a point on it (model coordinates)"),
        "mirror_normal": FloatVectorProperty(name="Normal", size=3, default=(1.0, 0.0, 0.0), subtype="XYZ",
                                             update=_changed, description="Given plane: its normal"),
        "extra_json": StringProperty(name="Other keys", default="{}", options=set(),
                                     description="Keys of the scene file kept as they are (points, svg, ...)"),
        "status": StringProperty(name="Status", default="", options=set()),
    }
    for p in schema.PATTERNS:
        for q in p["params"]:
            kw = dict(name=q["name"], description=f"{q['meaning']} ({q['unit']})", update=_changed)
            if q.get("integer"):
                ann[schema.param_prop(p["id"], q["name"])] = IntProperty(
                    default=int(q["default"]), min=int(q["min"]), max=int(q["max"]), **kw)
            else:
                ann[schema.param_prop(p["id"], q["name"])] = FloatProperty(
                    default=q["default"], min=q["min"], max=q["max"], unit=_unit_of(q), precision=3, **kw)
    return ann


JianzhiPlacement = type("JianzhiPlacement", (bpy.types.PropertyGroup,),
                        {"__annotations__": _placement_annotations(),
                         "__doc__": "One placement of the document (a scene file's placements[i])."})


class JianzhiObject(bpy.types.PropertyGroup):
    """The document on an object: its placements, camera and look; the base mesh it cuts."""
    enabled: BoolProperty(default=False, options=set())
    uid: StringProperty(default="", options=set())
    base_mesh: PointerProperty(type=bpy.types.Mesh, options=set())
    placements: CollectionProperty(type=JianzhiPlacement)
    active: IntProperty(name="Placement", default=0, min=0, options=set())
    camera_json: StringProperty(default="", options=set())
    look_json: StringProperty(default="", options=set())
    report: StringProperty(default="", options=set())


class JianzhiSettings(bpy.types.PropertyGroup):
    """What the tool places next (the window's settings, not part of a document)."""
    pattern: EnumProperty(name="Pattern", items=pattern_items, description="The pattern the tool places")
    scale: FloatProperty(name="Scale", default=1.0, min=1e-4, soft_max=10.0)


_classes = (JianzhiAnchor, JianzhiPlacement, JianzhiObject, JianzhiSettings)


def register():
    for c in _classes:
        bpy.utils.register_class(c)
    bpy.types.Object.jianzhi = PointerProperty(type=JianzhiObject)
    bpy.types.WindowManager.jianzhi = PointerProperty(type=JianzhiSettings)


def unregister():
    global _previews
    del bpy.types.WindowManager.jianzhi
    del bpy.types.Object.jianzhi
    for c in reversed(_classes):
        bpy.utils.unregister_class(c)
    if _previews is not None:
        bpy.utils.previews.remove(_previews)
        _previews = None
    pattern_items.cache = None  # its icons went with the previews
