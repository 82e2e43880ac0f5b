"""ctest's entry to a Blender test: runs SCRIPT in `blender -b --factory-startup` with the add-on
zip and the command line, its user scripts in a fresh folder; skips (exit 77) without blender."""
import os
import shutil
import subprocess
import sys
import tempfile

script, zip_path, binary = sys.argv[1:4]
if shutil.which("blender") is None:
    print("SKIP: blender is not installed (apt-get install blender)")
    sys.exit(77)
out = tempfile.mkdtemp(prefix="jz_blender_")
env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(out, "user_scripts"))
cmd = ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", script, "--",
       zip_path, binary, out, *sys.argv[4:]]
print(" ".join(cmd), flush=True)
r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(r.stdout)
print("outputs in", out)
sys.exit(r.returncode)
