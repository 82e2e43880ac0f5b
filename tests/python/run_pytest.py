"""ctest's entry to the module's pytest tests: skips (exit 77) where pytest is missing."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree

try:
    import pytest
except ImportError:
    print("SKIP: pytest is not installed for", sys.executable, "(apt-get install python3-pytest)")
    sys.exit(77)
sys.exit(pytest.main([os.path.dirname(os.path.abspath(__file__)), "-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
