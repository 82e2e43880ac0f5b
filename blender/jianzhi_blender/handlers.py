"""What keeps the cut live without a property callback: a frame change (keyframes), a depsgraph
update (drivers, edits from elsewhere), an undo or redo step (the properties step back; the
session is brought to them) and opening a file (sessions are made again)."""
import bpy
from bpy.app.handlers import persistent

from . import document

_busy = False


def _rebuild_all(force=False):
    global _busy
    if _busy:
        return
    _busy = True
    try:
        for obj in document.all_objects():
            document.rebuild(obj, force=force)
    finally:
        _busy = False


@persistent
def on_frame_change(scene, depsgraph=None):
    _rebuild_all()


@persistent
def on_depsgraph_update(scene, depsgraph=None):
    _rebuild_all()


@persistent
def on_undo_redo(*args):
    # Undo gives back the properties and the mesh as they were; the session follows them.
    _rebuild_all(force=True)


@persistent
def on_load(*args):
    document.forget_all()
    _rebuild_all(force=True)


_hooks = ((bpy.app.handlers.frame_change_post, on_frame_change),
          (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
          (bpy.app.handlers.undo_post, on_undo_redo),
          (bpy.app.handlers.redo_post, on_undo_redo),
          (bpy.app.handlers.load_post, on_load))


def register():
    for lst, fn in _hooks:
        if fn not in lst:
            lst.append(fn)


def unregister():
    for lst, fn in _hooks:
        if fn in lst:
            lst.remove(fn)
