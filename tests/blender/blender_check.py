"""What every headless Blender test script shares: its arguments after "--" (the add-on zip, the
jianzhi binary, an output folder), the source tree, and check(), which raises so that Blender
exits with status 1 (--python-exit-code)."""
import os
import sys

zip_path, binary, out = sys.argv[sys.argv.index("--") + 1:][:3]
source = os.environ.get("JZ_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "../..")))


def check(cond, what):
    if not cond:
        raise AssertionError(what)
    print("ok:", what, flush=True)
