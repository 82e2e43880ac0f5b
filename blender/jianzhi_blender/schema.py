"""The pattern schema (jianzhi.patterns()) and the Blender property name of each parameter."""
import os

from .core import jianzhi

PATTERNS = jianzhi.patterns(buildable_ranges=False)  # the parameter tables; the range search is not needed here
BY_ID = {p["id"]: p for p in PATTERNS}
THUMBNAILS = os.path.join(os.path.dirname(__file__), "thumbnails")


def param_prop(pattern_id, name):
    """The property of JianzhiPlacement that holds parameter name of pattern_id."""
    return "p_" + pattern_id.replace("-", "_") + "__" + name


def params_of(pattern_id):
    p = BY_ID.get(pattern_id)
    return p["params"] if p else []


def needs_region(pattern_id):
    p = BY_ID.get(pattern_id)
    return bool(p and p.get("needsRegion"))


def region_for(pattern_id):
    """The region mode a pattern is placed with by default: its points say where they go."""
    p = BY_ID.get(pattern_id, {})
    if p.get("points") == "central-line":
        return "strip"
    if p.get("points") == "outline" or p.get("needsRegion"):
        return "boundary"
    return "circle"
