"""Compare two output trees of the solver, case by case and snapshot by snapshot: the largest relative
difference of every dataset both write (coordinates in the solver's frame: SolverCoordinates, or
Coordinates plus /Header/CoordinateOffset, where a file stores them shifted), and the datasets only
one of them writes. For "same results before and after a change" checks:

    bash tools/snapshot_cases.sh OLD_BINARY /tmp/before   # every case in cases/, 40 steps
    bash tools/snapshot_cases.sh NEW_BINARY /tmp/after
    python3 -m sph.compare_snapshots /tmp/before /tmp/after

A tree is a directory of run directories (each with snapshot_*.h5), or one run directory. Particles
are matched by ParticleIDs within each particle group (a run on another rank count writes them in
another order); a group without ids, or whose ids differ, is compared in storage order.
Exit status 1 when any common dataset differs by more than --tolerance (default 1e-14, relative),
2 when no snapshot was found to compare (a wrong path must not read as "identical").
"""
import argparse
import glob
import os
import sys

import numpy as np


def solver_frame(f, name, values):
    """Coordinates of file f in the solver's frame."""
    if not name.endswith("/Coordinates"):
        return values
    group = name.rsplit("/", 1)[0]
    if group + "/SolverCoordinates" in f:
        return f[group + "/SolverCoordinates"][()]
    if "Header" in f and "CoordinateOffset" in f["Header"].attrs:
        return values + np.asarray(f["Header"].attrs["CoordinateOffset"], dtype=float)
    return values


def datasets(f):
    names = []
    f.visititems(lambda name, obj: names.append(name) if hasattr(obj, "shape") else None)
    return set(names)


def id_order(f, name):
    """The permutation that sorts the particles of dataset `name`'s group by id (None: keep storage order)."""
    group = name.rsplit("/", 1)[0] if "/" in name else ""
    ids_name = group + "/ParticleIDs"
    if not group or ids_name not in f or f[name].shape[:1] != f[ids_name].shape[:1]:
        return None
    return np.argsort(f[ids_name][()], kind="stable")


def compare_files(path_a, path_b):
    import h5py

    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        na, nb = datasets(fa), datasets(fb)
        worst = {}
        for name in sorted(na & nb):
            if name.endswith("SolverCoordinates"):
                continue
            x = solver_frame(fa, name, fa[name][()]).astype(float)
            y = solver_frame(fb, name, fb[name][()]).astype(float)
            order_a, order_b = id_order(fa, name), id_order(fb, name)
            if order_a is not None and order_b is not None and x.shape == y.shape:
                group = name.rsplit("/", 1)[0]
                if np.array_equal(fa[group + "/ParticleIDs"][()][order_a], fb[group + "/ParticleIDs"][()][order_b]):
                    x, y = x[order_a], y[order_b]
            if x.shape != y.shape:
                worst[name] = float("inf")
                continue
            diff = np.abs(x - y)
            rel = np.where(diff == 0, 0.0, diff / np.maximum(np.abs(x), 1e-300))
            worst[name] = float(rel.max()) if rel.size else 0.0
        return worst, sorted(na - nb), sorted(nb - na)


def main():
    ap = argparse.ArgumentParser(prog="python3 -m sph.compare_snapshots", description=__doc__.splitlines()[0])
    ap.add_argument("tree_a")
    ap.add_argument("tree_b")
    ap.add_argument("--tolerance", type=float, default=1e-14)
    args = ap.parse_args()
    for tree in (args.tree_a, args.tree_b):
        if not os.path.isdir(tree):
            print(f"{tree}: not a directory", file=sys.stderr)
            return 2
    overall, bad, compared = 0.0, False, 0
    # one run directory, or a directory of them
    cases = [""] if glob.glob(os.path.join(args.tree_a, "snapshot_*.h5")) else sorted(os.listdir(args.tree_a))
    for case in cases:
        for snap in sorted(glob.glob(os.path.join(args.tree_a, case, "snapshot_*.h5"))):
            other = os.path.join(args.tree_b, case, os.path.basename(snap))
            if not os.path.exists(other):
                print(f"{case}/{os.path.basename(snap)}: missing in {args.tree_b}")
                bad = True
                continue
            worst, only_a, only_b = compare_files(snap, other)
            compared += 1
            for name, value in worst.items():
                overall = max(overall, value)
                if value > args.tolerance:
                    bad = True
                    print(f"{case}/{os.path.basename(snap)} {name}: largest relative difference {value:.3g}")
            if snap.endswith("_0000.h5") and (only_a or only_b):
                print(f"{case}: only in {args.tree_a}: {' '.join(only_a) or '-'}; only in {args.tree_b}: "
                      f"{' '.join(only_b) or '-'}")
    if compared == 0:
        print(f"no snapshot_*.h5 of {args.tree_a} (or of its run directories) has a counterpart to compare",
              file=sys.stderr)
        return 2
    print(f"largest relative difference over every dataset both write ({compared} snapshots): {overall:.3g}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
