# test_compare_snapshots: sph.compare_snapshots matches particles by id, sees a changed value, and
# refuses to report "identical" when it found nothing to compare.
"""Run as python3 python/tests/test_compare_snapshots.py (PYTHONPATH=python). Exits non-zero on
failure, 77 (skipped) without numpy/h5py.

The truths are constructed: the same particles written in two storage orders (as 1 and 2 ranks
write them) differ by 0; one velocity changed by 1e-10 relative is found, at that size; a path with
no snapshots, or that does not exist, exits 2 instead of printing a difference of 0.
"""
import os
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy/h5py are not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)


def write_snapshot(path, ids, vel):
    with h5py.File(path, "w") as f:
        g = f.create_group("PartType0")
        g["ParticleIDs"] = ids
        g["Velocities"] = vel
        g["Masses"] = np.ones(len(ids))


def run(a, b, *extra):
    env = dict(os.environ)
    proc = subprocess.run([sys.executable, "-m", "sph.compare_snapshots", a, b, *extra], capture_output=True,
                          text=True, env=env)
    return proc.returncode, proc.stdout + proc.stderr


def main():
    rng = np.random.default_rng(3)
    ids = np.arange(100, 200, dtype=np.uint64)
    vel = rng.normal(size=(100, 3))
    perm = rng.permutation(100)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        run_a, run_b, run_c = (os.path.join(tmp, n) for n in ("a", "b", "c"))
        for d in (run_a, run_b, run_c):
            os.makedirs(d)
        write_snapshot(os.path.join(run_a, "snapshot_0000.h5"), ids, vel)
        write_snapshot(os.path.join(run_b, "snapshot_0000.h5"), ids[perm], vel[perm])  # another storage order
        changed = vel.copy()
        changed[17, 1] *= 1.0 + 1e-10
        write_snapshot(os.path.join(run_c, "snapshot_0000.h5"), ids, changed)
        rc, out = run(run_a, run_b, "--tolerance", "0")
        if rc != 0 or "(1 snapshots): 0" not in out:
            failures.append(f"same particles in another order: rc {rc}, {out!r}")
        rc, out = run(run_a, run_c, "--tolerance", "1e-12")
        if rc != 1 or "Velocities" not in out:
            failures.append(f"a changed velocity not found: rc {rc}, {out!r}")
        largest = float(out.strip().rsplit(" ", 1)[-1])
        if not 0.5e-10 < largest < 2e-10:
            failures.append(f"the changed velocity's relative difference {largest}, not ~1e-10")
        rc, out = run(tmp, tmp, "--tolerance", "0")  # a tree of run directories: a vs a, b vs b, c vs c
        if rc != 0 or "(3 snapshots)" not in out:
            failures.append(f"a tree of runs: rc {rc}, {out!r}")
        empty = os.path.join(tmp, "empty")
        os.makedirs(empty)
        rc, out = run(empty, run_a)
        if rc != 2:
            failures.append(f"nothing to compare: rc {rc} (want 2), {out!r}")
        rc, out = run(os.path.join(tmp, "missing"), run_a)
        if rc != 2:
            failures.append(f"a missing directory: rc {rc} (want 2), {out!r}")
    for f in failures:
        print("FAIL:", f)
    print("compare_snapshots:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
