# test_riemann: the Python exact Riemann solver (sph.riemann) against Toro's published star states and the project's Sod numbers.
"""Run as python3 python/tests/test_riemann.py (with the package installed, or PYTHONPATH=python).
Exits non-zero on failure, 77 (skipped) without numpy."""
try:
    import numpy  # noqa: F401
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy is not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

from sph import riemann

if __name__ == "__main__":
    riemann._selftest()
