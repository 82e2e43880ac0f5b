"""jianzhi for Blender: parametric paper-cut holes as a live, non-destructive part of a mesh.

The add-on keeps, on each object it decorates, the original mesh and the jianzhi document
(placements as Blender properties, the scene JSON in a custom property); the object's visible
mesh is the cut result, brought up to date through jianzhi.Session.update whenever a property
changes, a frame changes (keyframes, drivers) or an undo step is taken. docs/blender.md.
"""

bl_info = {
    "name": "jianzhi paper cuts",
    "author": "jianzhi",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D Viewport > Sidebar > jianzhi",
    "description": "Parametric Chinese paper-cut patterns cut into meshes as real holes, live and animatable",
    "category": "Mesh",
}

if "bpy" in locals():  # a reload (F3 > Reload Scripts): take the submodules' new code
    import importlib
    for _m in (core, schema, attributes, props, document, material, operators, tool, panel, handlers):  # noqa: F821
        importlib.reload(_m)
else:
    from . import core, schema, attributes, props, document, material, operators, tool, panel, handlers  # noqa: F401

import bpy  # noqa: E402

_modules = (props, operators, tool, panel, handlers)


def register():
    for m in _modules:
        m.register()


def unregister():
    for m in reversed(_modules):
        m.unregister()
    document.forget_all()
