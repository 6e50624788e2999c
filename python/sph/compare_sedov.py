# sph.compare_sedov: a Sedov-Taylor blast run (2D or 3D snapshots) against the exact solution (sph.sedov): shock radius, peak density, L1, scatter, energy drift, figure.
"""Usage:
    python3 -m sph.compare_sedov OUTPUT_DIR [--snapshots all|last] [--figure FIG.png] [--errors-yaml FILE]
                                 [--energy E] [--gamma G] [--rho0 RHO] [--center X Y [Z]]

For each snapshot after the first (t > 0) of the run in OUTPUT_DIR (snapshots read by sph.snapshot),
against the exact solution at the snapshot's time (E, gamma, rho0 and the blast centre from the
run's used_parameters.yaml: the sum of initial_conditions.energy_deposits, the first material's
gamma, the first lattice's density (initial conditions from a file: the first snapshot's mass over
the domain's volume), the first deposit's centre; each can be given instead):

- shock radius: the centre of the radial bin (width 0.5 % of the exact R) of the largest mean
  particle density, and its relative error against R (the issue's measure, as used for PySPH);
- the same measure on the exact solution smoothed by the run's kernel (sph.smoothed_profile) at the
  median smoothing length h_s of the particles within 2.5 bins of the measured peak (those whose
  densities make it): R_kern / R - 1 is where a perfect
  solution at that resolution would put the peak (the measure's own bias: the smoothed shell peaks
  behind R), and R_sph / R_kern - 1 the run's radius against it (nan for a kernel sph.kernels lacks);
  likewise the smoothed solution's peak density against the exact post-shock one (column kern);
- peak density: that largest bin mean against the exact post-shock density (gamma+1)/(gamma-1) rho0;
- L1 density: the mean over the particles within 1.2 R of |rho_i - rho_exact(r_i)|, and the same
  divided by rho0 (the particle-mean norm of the Sod tables' PySPH numbers);
- scatter at equal radius: in 9 radial bins of width 0.05 R between 0.5 R and 0.95 R, the standard
  deviation of the particle densities about a straight-line fit of rho(r) within the bin (so the
  radial gradient inside a bin is not counted), divided by the bin's mean density; max and mean
  over the bins;
- energy drift: (E_tot(t) - E_tot(0)) / E_tot(0), E_tot = sum m (v^2/2 + e) over the fluid particles
  of the snapshot against the run's first snapshot (reflective or distant walls: nothing leaves).

--errors-yaml FILE writes the measures of the last snapshot as YAML (time, shock_radius_error,
peak_fraction, l1_density, l1_density_relative, scatter_max, scatter_mean, energy_drift,
particles); a relative FILE is taken in OUTPUT_DIR (what sph.trade's error: {file, key} reads).

--figure draws density, radial velocity and pressure against r of the last compared snapshot:
particles (dots; at most 20 000, a fixed random subset) and the exact solution (line).
"""
import argparse
import os
import sys

import numpy as np

from sph.sedov import SedovSolution
from sph.smoothed_profile import smoothed_sedov_peak
from sph.kernels import KERNELS
from sph.snapshot import read_snapshot, snapshot_paths


def scene_parameters(output_dir):
    """(energy, gamma, rho0, centre) from used_parameters.yaml, or Nones where absent."""
    path = os.path.join(output_dir, "used_parameters.yaml")
    if not os.path.exists(path):
        return None, None, None, None
    import yaml

    with open(path) as f:
        scene = yaml.safe_load(f)
    ic = scene.get("initial_conditions", {})
    deposits = ic.get("energy_deposits") or []
    energy = sum(float(d["energy"]) for d in deposits) if deposits else None
    centre = [float(c) for c in deposits[0]["center"]] if deposits else None
    gamma = None
    try:
        gamma = float(scene["materials"][0]["eos"]["gamma"])
    except (KeyError, IndexError, TypeError):
        pass
    rho0 = None
    try:
        rho0 = float(ic["lattices"][0]["density"])
    except (KeyError, IndexError, TypeError):
        pass
    return energy, gamma, rho0, centre


def filled_box_density(output_dir, snap):
    """Total mass of the fluid in `snap` over the volume of the scene's domain (used_parameters.yaml): the
    ambient density of a blast whose initial conditions fill the box (a file, e.g. a glass); None
    without a domain."""
    path = os.path.join(output_dir, "used_parameters.yaml")
    if not os.path.exists(path):
        return None
    import yaml

    with open(path) as f:
        domain = (yaml.safe_load(f) or {}).get("domain") or {}
    try:
        lo, hi = [float(x) for x in domain["min"]], [float(x) for x in domain["max"]]
    except (KeyError, TypeError, ValueError):
        return None
    volume = float(np.prod([b - a for a, b in zip(lo[:snap.dimension], hi[:snap.dimension])]))
    return float(np.sum(snap.mass)) / volume if volume > 0 else None


def total_energy(snap):
    return float(np.sum(snap.mass * (0.5 * np.sum(snap.vel ** 2, axis=1) + snap.u)))


def radii(snap, centre):
    d = snap.dimension
    rel = snap.pos[:, :d] - np.asarray(centre[:d])[None, :]
    r = np.sqrt(np.sum(rel ** 2, axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        ur = np.where(r > 0, np.sum(snap.vel[:, :d] * rel, axis=1) / np.where(r > 0, r, 1.0), 0.0)
    return r, ur


def measure(snap, sol, energy, rho0, centre, e0):
    t = snap.time
    R = sol.shock_radius(t, energy, rho0)
    rho2 = rho0 * (sol.gamma + 1.0) / (sol.gamma - 1.0)
    r, _ = radii(snap, centre)
    # Shock radius: the bin of the largest mean density, bins of 0.5 % of R.
    width = 0.005 * R
    nbins = int(np.ceil(r.max() / width)) + 1
    idx = np.minimum((r / width).astype(int), nbins - 1)
    counts = np.bincount(idx, minlength=nbins)
    sums = np.bincount(idx, weights=snap.rho, minlength=nbins)
    means = np.where(counts > 0, sums / np.maximum(counts, 1), -np.inf)
    peak_bin = int(np.argmax(means))
    shock_r = (peak_bin + 0.5) * width
    peak_rho = float(means[peak_bin])
    # L1 of density within 1.2 R.
    near = r < 1.2 * R
    rho_exact, _, _, _ = sol.profiles(r[near], t, energy, rho0)
    l1 = float(np.mean(np.abs(snap.rho[near] - rho_exact)))
    # Scatter at equal radius behind the shock.
    scatters = []
    edges = np.linspace(0.5 * R, 0.95 * R, 10)
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (r >= lo) & (r < hi)
        if np.count_nonzero(sel) < 5:
            continue
        # least-squares line rho = a + b (r - mean r); a lattice bin may hold one radius only (b = 0)
        dr = r[sel] - np.mean(r[sel])
        var = float(np.mean(dr * dr))
        slope = float(np.mean(dr * (snap.rho[sel] - np.mean(snap.rho[sel])))) / var if var > 1e-24 * R * R else 0.0
        resid = snap.rho[sel] - np.mean(snap.rho[sel]) - slope * dr
        scatters.append(float(np.std(resid) / np.mean(snap.rho[sel])))
    drift = (total_energy(snap) - e0) / e0
    # The peak measure on the exact solution smoothed at the shock particles' h.
    shell = np.abs(r - shock_r) <= 2.5 * width  # the particles of the measured peak and its neighbour bins
    h_shock = float(np.median(snap.h[shell])) if np.any(shell) else float("nan")
    r_kernel, peak_kernel = float("nan"), float("nan")
    if snap.kernel in KERNELS and np.isfinite(h_shock):
        r_kernel, peak_kernel = smoothed_sedov_peak(sol, t, energy, rho0, h_shock, snap.kernel)
    return {
        "time": t, "R_exact": R, "R_sph": shock_r, "R_error": shock_r / R - 1.0,
        "h_shock": h_shock, "R_kernel": r_kernel, "R_kernel_bias": r_kernel / R - 1.0,
        "R_error_vs_kernel": shock_r / r_kernel - 1.0, "peak_kernel_fraction": peak_kernel / rho2,
        "peak_rho": peak_rho, "peak_exact": rho2, "peak_fraction": peak_rho / rho2,
        "L1_rho": l1, "scatter_max": max(scatters) if scatters else float("nan"),
        "scatter_mean": float(np.mean(scatters)) if scatters else float("nan"), "energy_drift": drift,
        "particles": len(snap.rho),
    }


def write_errors_yaml(m, rho0, path):
    """The measures of one snapshot (measure()'s dict) as flat YAML, one key a line."""
    values = {"time": m["time"], "shock_radius_error": m["R_error"],
              "shock_radius_kernel_bias": m["R_kernel_bias"], "shock_radius_error_vs_kernel": m["R_error_vs_kernel"],
              "peak_fraction": m["peak_fraction"], "peak_fraction_kernel": m["peak_kernel_fraction"],
              "l1_density": m["L1_rho"], "l1_density_relative": m["L1_rho"] / rho0, "scatter_max": m["scatter_max"],
              "scatter_mean": m["scatter_mean"], "energy_drift": m["energy_drift"]}
    with open(path, "w") as f:
        f.write("# sph.compare_sedov: the last snapshot against the exact Sedov-Taylor solution\n")
        for key, value in values.items():
            f.write("%s: %.10g\n" % (key, value))
        f.write("particles: %d\n" % m["particles"])


def figure(snap, sol, energy, rho0, centre, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = snap.time
    R = sol.shock_radius(t, energy, rho0)
    r, ur = radii(snap, centre)
    sel = np.arange(len(r))
    if len(sel) > 20000:
        sel = np.random.default_rng(1).choice(len(r), 20000, replace=False)
    rr = np.linspace(0.0, 1.5 * R, 600)
    rho_e, u_e, p_e, _ = sol.profiles(rr, t, energy, rho0)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, data, exact, label in ((axes[0], snap.rho, rho_e, "density"), (axes[1], ur, u_e, "radial velocity"),
                                   (axes[2], snap.pressure, p_e, "pressure")):
        ax.plot(r[sel], data[sel], ".", ms=1.0, color="tab:blue", alpha=0.5, label="SPH particles")
        ax.plot(rr, exact, "-", color="tab:red", lw=1.2, label="exact (Sedov)")
        ax.set_xlim(0.0, 1.5 * R)
        ax.set_xlabel("r")
        ax.set_title(label)
    axes[0].legend(loc="upper left", fontsize=8, markerscale=6)
    fig.suptitle("Sedov-Taylor blast, %dD, gamma %.4g, %d particles, t = %.4g (exact R = %.4f)"
                 % (snap.dimension, sol.gamma, len(r), t, R))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("wrote", path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("output_dir")
    ap.add_argument("--snapshots", choices=["all", "last"], default="all")
    ap.add_argument("--figure")
    ap.add_argument("--errors-yaml", help="write the last snapshot's measures to this YAML file (relative: in OUTPUT_DIR)")
    ap.add_argument("--energy", type=float)
    ap.add_argument("--gamma", type=float)
    ap.add_argument("--rho0", type=float)
    ap.add_argument("--center", type=float, nargs="+")
    args = ap.parse_args(argv)
    energy, gamma, rho0, centre = scene_parameters(args.output_dir)
    energy = args.energy if args.energy is not None else energy
    gamma = args.gamma if args.gamma is not None else gamma
    rho0 = args.rho0 if args.rho0 is not None else rho0
    centre = args.center if args.center is not None else centre
    paths = snapshot_paths(args.output_dir)
    if len(paths) < 2:
        sys.exit("compare_sedov: %s holds fewer than two snapshots" % args.output_dir)
    first = read_snapshot(paths[0])
    if rho0 is None:  # initial conditions from a file (a glass): the mass of the first snapshot over the box
        rho0 = filled_box_density(args.output_dir, first)
        if rho0 is None:
            sys.exit("compare_sedov: give --rho0 (no lattice density and no domain in used_parameters.yaml)")
        print("rho0 = %.6g: the first snapshot's mass over the domain's volume (no lattice density in the scene; "
              "--rho0 sets it)" % rho0)
    if None in (energy, gamma) or centre is None:
        sys.exit("compare_sedov: give --energy, --gamma and --center (no used_parameters.yaml to read them from)")
    sol = SedovSolution(first.dimension, gamma)
    centre = list(centre) + [0.0] * (3 - len(centre))
    e0 = total_energy(first)
    print("E = %g, gamma = %.6g, rho0 = %g, xi0 = %.6f, E_tot(t=%g) = %.9g" % (energy, gamma, rho0, sol.xi0,
                                                                          first.time, e0))
    print("%-8s %-8s %-8s %-9s %-9s %-9s %-7s %-6s %-6s %-8s %-9s %-9s %-10s" % (
        "t", "R_exact", "R_sph", "R_err", "Rkern_err", "R/R_kern", "peak", "/exact", "kern", "L1_rho", "scat_max", "scat_mean",
        "E_drift"))
    selected = paths[1:] if args.snapshots == "all" else paths[-1:]
    snap = None
    for p in selected:
        snap = read_snapshot(p)
        m = measure(snap, sol, energy, rho0, centre, e0)
        print("%-8.4g %-8.5f %-8.5f %-+9.4f %-+9.4f %-+9.4f %-7.4f %-6.3f %-6.3f %-8.5f %-9.4f %-9.4f %-+10.2e" % (
            m["time"], m["R_exact"], m["R_sph"], m["R_error"], m["R_kernel_bias"], m["R_error_vs_kernel"],
            m["peak_rho"], m["peak_fraction"], m["peak_kernel_fraction"], m["L1_rho"], m["scatter_max"], m["scatter_mean"], m["energy_drift"]))
    if args.errors_yaml:
        write_errors_yaml(m, rho0, os.path.join(args.output_dir, args.errors_yaml))
    if args.figure:
        figure(snap, sol, energy, rho0, centre, args.figure)


if __name__ == "__main__":
    main()
