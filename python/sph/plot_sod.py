# sph.plot_sod: plots SPH snapshots of a shock tube against the exact Riemann solution (Toro 2009, ch. 4) and prints their volume-weighted L1 errors.
"""Usage:
    python3 -m sph.plot_sod SNAPSHOT.h5 [more snapshots...] --out FIG.png [--title T]
                            [--window -0.35 0.35]

One 2x2 figure (density, velocity, pressure, internal energy against x) per snapshot: SPH
particles as blue dots, the exact solution at the snapshot's time as a red line. The panels show
only the L1 window: the exact Riemann solution holds where neither end of the tube has been felt,
and the scenes have free ends (no boundary treatment, as in the seed) whose expansion waves the
exact solution of the initial discontinuity does not describe; the window stays clear of them
(for the Sod scenes at t = 0.2 s the heads of those waves are at x = -0.36 and +0.40 m). The Riemann
problem is read from the /Header attributes RiemannLeft, RiemannRight ([rho, u, p]), RiemannX0
and Gamma where present, else it is the project's Sod problem (rho 1, p 1 | rho 0.25, p 0.1795,
gamma 1.4, x0 0). The L1 errors sum_i V_i |f_i - f_exact(x_i)| / sum_i V_i, V_i = m_i / rho_i,
over the particles with xmin < x < xmax (--window; default: the snapshot's /Header/ErrorWindow,
else -0.35 0.35) are printed and shown in the figure.

Output names: with one snapshot and --out ending in .png, that file; with several snapshots,
one figure per snapshot named after it (snapshot_0010.h5 -> snapshot_0010.png) in the folder
--out (or, for --out ending in .png, beside it with its stem as prefix); without --out, beside
each snapshot.
"""
import argparse
import os
import sys

import numpy as np

from sph.riemann import ExactRiemann, l1_errors, riemann_problem_from_header
from sph.snapshot import read_snapshot


def output_paths(inputs, out):
    stems = [os.path.splitext(os.path.basename(p))[0] for p in inputs]
    if out is None:
        return [os.path.splitext(p)[0] + ".png" for p in inputs]
    if out.lower().endswith(".png"):
        if len(inputs) == 1:
            return [out]
        folder, prefix = os.path.dirname(out), os.path.splitext(os.path.basename(out))[0]
        return [os.path.join(folder, f"{prefix}_{s}.png") for s in stems]
    return [os.path.join(out, s + ".png") for s in stems]


def exact_curve(exact, t, xlo, xhi, n=2000):
    """Dense x grid over [xlo, xhi] with both one-sided limits at every wave, and the solution."""
    xs = list(np.linspace(xlo, xhi, n))
    span = xhi - xlo
    for w in exact.waves(t):
        if xlo < w < xhi:
            xs += [w - 1e-9 * span, w + 1e-9 * span]
    x = np.unique(np.array(xs))
    return (x,) + tuple(exact.sample(x, t))


def label(name, unit):
    return f"{name} [{unit}]" if unit else name


def plot_snapshot(path, out_png, title=None, window=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    snap = read_snapshot(path)
    if window is None:
        w = snap.header.get("ErrorWindow")
        window = (float(w[0]), float(w[1])) if w is not None and len(w) == 2 else (-0.35, 0.35)
    left, right, gamma, x0 = riemann_problem_from_header(snap.header)
    exact = ExactRiemann(left, right, gamma, x0)
    t = snap.time
    x, vx = snap.x, snap.vx
    err = l1_errors(x, snap.mass, snap.rho, vx, snap.pressure, snap.u, exact, t, window[0], window[1])
    print(f"{path}: t = {t:.6g} {snap.units.get('Time', '')}, step {snap.step}, kernel {snap.kernel or '?'}, "
          f"{err['particles']} particles in ({window[0]:g}, {window[1]:g})")
    print(f"  L1 errors: density {err['density']:.6e}  velocity {err['velocity']:.6e}  "
          f"pressure {err['pressure']:.6e}  internal energy {err['internal_energy']:.6e}")

    # Only the window, where the exact solution applies (the free ends' expansions lie outside it).
    lo, hi = window
    pad = 0.02 * (hi - lo)
    xe, *ref = exact_curve(exact, t, lo, hi)
    shown = (x >= lo - pad) & (x <= hi + pad)
    fields = [("density", snap.rho[shown], "Densities", ref[0], "density"),
              ("velocity", vx[shown], "Velocities", ref[1], "velocity"),
              ("pressure", snap.pressure[shown], "Pressures", ref[2], "pressure"),
              ("internal energy", snap.u[shown], "InternalEnergies", ref[3], "internal_energy")]
    xunit = snap.unit("Coordinates", snap.units.get("Length", ""))

    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    for ax, (name, data, dset, exact_vals, key) in zip(axes.ravel(), fields):
        ax.plot(x[shown], data, ".", color="tab:blue", ms=3, label="SPH")
        ax.plot(xe, exact_vals, "-", color="red", lw=1.2, label="exact")
        ax.set_xlim(lo - pad, hi + pad)
        ax.set_ylabel(label(name, snap.unit(dset)))
        ax.set_title(f"{name}: L1 = {err[key]:.3e}", fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(label("x", xunit))
    axes[0, 0].legend(loc="upper right", fontsize=9)
    head = title or snap.scene or "Sod shock tube"
    tunit = snap.units.get("Time", "")
    fig.suptitle(f"{head}: t = {t:.4g} {tunit}, kernel {snap.kernel or 'unknown'}, "
                 f"N = {len(x)}, {snap.dimension}D, step {snap.step}\n"
                 f"exact: ({left[0]:g}, {left[1]:g}, {left[2]:g}) | ({right[0]:g}, {right[1]:g}, "
                 f"{right[2]:g}), gamma {gamma:g}, x0 {x0:g}; shown: the L1 window {lo:g} < x < {hi:g} "
                 f"({int(shown.sum())} particles), clear of the free ends", fontsize=11)
    fig.tight_layout()
    folder = os.path.dirname(out_png)
    if folder:
        os.makedirs(folder, exist_ok=True)
    fig.savefig(out_png, dpi=120)
    plt.close(fig)
    print(f"  wrote {out_png}")
    return err


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.plot_sod",
                                 description="Plot SPH shock-tube snapshots against the exact solution.")
    ap.add_argument("snapshots", nargs="+", help="HDF5 snapshot files")
    ap.add_argument("--out", help="figure (.png, one snapshot) or folder for the figures")
    ap.add_argument("--title", help="figure title (default: the snapshot's Scene)")
    ap.add_argument("--window", nargs=2, type=float, default=None, metavar=("XMIN", "XMAX"),
                    help="x window of the L1 errors and of the panels (default: the snapshot's "
                         "/Header/ErrorWindow, else -0.35 0.35)")
    args = ap.parse_args(argv)
    if args.window is not None and not args.window[0] < args.window[1]:
        ap.error("--window needs XMIN < XMAX")
    for path, out_png in zip(args.snapshots, output_paths(args.snapshots, args.out)):
        plot_snapshot(path, out_png, args.title, tuple(args.window) if args.window else None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
