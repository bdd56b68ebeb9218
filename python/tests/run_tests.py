"""Usage: run_tests.py [PYTEST ARGS...]

Runs the module's tests (test_dpmsr.py) with pytest. Without pytest,
NetworkX, NumPy or nauty-geng it exits 77 (ctest: skipped) naming the Debian
package, except in CI (the environment variable CI set), where a missing one
fails.
"""

import importlib.util
import os
import shutil
import sys

NEEDS = [("pytest", "python3-pytest"), ("networkx", "python3-networkx"),
         ("numpy", "python3-numpy")]

missing = [package for module, package in NEEDS if importlib.util.find_spec(module) is None]
if shutil.which("nauty-geng") is None:
    missing.append("nauty")
if missing:
    print(f"missing: {', '.join(missing)} (Debian packages)")
    sys.exit(1 if os.environ.get("CI") else 77)

import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", os.path.dirname(__file__), *sys.argv[1:]]))
