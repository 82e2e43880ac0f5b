"""The compiled jianzhi module: the one packed in the add-on's folder, else one on sys.path."""
try:
    from . import jianzhi  # noqa: F401  (build/jianzhi_blender.zip carries it)
except ImportError:  # running from a source checkout with build/python on sys.path
    import jianzhi  # noqa: F401
