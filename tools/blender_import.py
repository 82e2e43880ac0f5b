# Imports a glTF file into Blender (3.4, Debian's package) and prints what it got, one
# "JZ_BLENDER ..." line per fact, for tests/test_blender_import.cpp:
#   blender -b --factory-startup --python tools/blender_import.py -- FILE.glb
# Prints: the mesh objects and their face counts; for an animation, per frame of the action
# range, which mesh objects are visible (world scale > 0.5).
import sys

import numpy
if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Blender 3.4's glTF importer still uses the alias numpy 1.24 removed

import bpy

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = sorted((o for o in bpy.data.objects if o.type == 'MESH'), key=lambda o: o.name)
print("JZ_BLENDER meshes %d" % len(meshes))
for o in meshes:
    print("JZ_BLENDER mesh %s faces %d" % (o.name, len(o.data.polygons)))
actions = list(bpy.data.actions)
if actions:
    first = int(min(a.frame_range[0] for a in actions))
    last = int(max(a.frame_range[1] for a in actions))
    for f in range(first, last + 1):
        bpy.context.scene.frame_set(f)
        shown = [o.name for o in meshes if o.matrix_world.to_scale().length > 0.5]
        print("JZ_BLENDER frame %d visible %s" % (f, " ".join(shown)))
print("JZ_BLENDER done")
