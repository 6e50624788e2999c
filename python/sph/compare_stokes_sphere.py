# sph.compare_stokes_sphere: the 3D Stokes-integrator sphere (cases/sphere_stokes_3d.yaml) at t = 0
# against the finite-element Stokes flow of the same set-up (sph.stokes_sphere_reference), at the particles.
"""Compare an SPH snapshot of the sinking sphere with the FE velocity at its fluid particles.

    python3 -m sph.compare_stokes_sphere SNAPSHOT.h5 --reference FIELD.npz --viscosity MU [--sphere-material K]
    python3 -m sph.compare_stokes_sphere SNAPSHOT.h5 --other OTHER.h5   (two SPH runs, e.g. 1 and 2 ranks)

FIELD.npz is `python3 -m sph.stokes_sphere_reference --points SNAPSHOT.h5 --out FIELD.npz` (m/s for
mu = 1 Pa s, scaled here by 1/mu), evaluated at the same particles (matched by id; with --lattice N
instead of --points, by position, for a t = 0 snapshot). Printed, like
with like:
  sphere mean v_z: the mean over the sphere's particles (material K, default 1) of v_z, SPH against FE
             at the same particles (and the FE volume mean over the exact sphere);
  max speed: max_i |v_i| over the fluid particles, SPH against FE at the same points;
  L2:        sqrt(sum |v_sph - v_fe|^2 / sum |v_fe|^2) over the fluid particles.
--figure FILE.png: v_z in the particle layer nearest the plane y = L/2 (through the sphere's centre), SPH,
FE and their difference, in units of the FE largest speed.
--other: the largest velocity difference between two snapshots of the same particles, relative to
the largest speed.
"""
import argparse
import sys

import numpy as np

from sph.snapshot import read_snapshot


def match(fluid, ref):
    """The reference's row of each particle: by id, or by position (to 1e-6 of the spacing) where the
    reference was taken on the lattice (ids -1)."""
    if ref["ids"][0] >= 0:
        index = {int(i): k for k, i in enumerate(ref["ids"])}
        return np.array([index[int(i)] for i in fluid.ids])
    points = np.stack([ref["x"], ref["y"], ref["z"]], axis=1)
    spacing = np.cbrt((fluid.mass / fluid.rho).min())
    key = {tuple(k): n for n, k in enumerate(np.round(points / (1e-6 * spacing)).astype(np.int64))}
    return np.array([key[tuple(k)] for k in np.round(fluid.pos[:, :3] / (1e-6 * spacing)).astype(np.int64)])


def compare(snapshot, reference, viscosity, sphere_material=1):
    fluid = read_snapshot(snapshot)
    ref = np.load(reference)
    order = match(fluid, ref)
    vref = np.stack([ref["u"], ref["v"], ref["w"]], axis=1)[order] / viscosity
    vel = fluid.vel[:, :3]
    sphere = fluid.material == sphere_material
    return {
        "particles": int(len(fluid.ids)),
        "sphere_particles": int(sphere.sum()),
        "sphere_mean_vz_sph": float(vel[sphere, 2].mean()),
        "sphere_mean_vz_fe": float(vref[sphere, 2].mean()),
        "sphere_volume_mean_vz_fe": float(ref["sphere_mean_w"]) / viscosity,
        "max_speed_sph": float(np.sqrt((vel**2).sum(axis=1)).max()),
        "max_speed_fe": float(np.sqrt((vref**2).sum(axis=1)).max()),
        "l2": float(np.sqrt(((vel - vref) ** 2).sum() / (vref**2).sum())),
    }


def figure(snapshot, reference, viscosity, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fluid = read_snapshot(snapshot)
    ref = np.load(reference)
    order = match(fluid, ref)
    wref = ref["w"][order] / viscosity
    y = fluid.pos[:, 1]
    centre = 0.5 * (y.min() + y.max())
    layer = np.abs(y - centre) <= np.abs(y - centre).min() * (1 + 1e-9)
    layer &= y <= centre  # one layer of the lattice (the one just below the mid-plane when it lies between two)
    x, z = fluid.pos[layer, 0] * 1e3, fluid.pos[layer, 2] * 1e3
    scale = np.sqrt(ref["u"] ** 2 + ref["v"] ** 2 + ref["w"] ** 2).max() / viscosity
    panels = [(fluid.vel[layer, 2] / scale, "SPH v_z"), (wref[layer] / scale, "FE v_z"),
              ((fluid.vel[layer, 2] - wref[layer]) / scale, "SPH - FE")]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True)
    for ax, (values, title) in zip(axes, panels):
        limit = np.abs(values).max() if title == "SPH - FE" else 1.0
        sc = ax.scatter(x, z, c=values, s=5000.0 / len(x), marker="s", cmap="RdBu_r", vmin=-limit, vmax=limit)
        ax.set_aspect("equal")
        ax.set_title(f"{title} / FE max speed")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        fig.colorbar(sc, ax=ax, shrink=0.8)
    fig.suptitle(f"t = 0, the particle layer y = {fluid.pos[layer, 1][0] * 1e3:.4f} mm, {len(fluid.ids)} fluid particles")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def difference(snapshot, other):
    a, b = read_snapshot(snapshot), read_snapshot(other)
    if not np.array_equal(a.ids, b.ids):
        sys.exit("the two snapshots hold different particles")
    scale = np.sqrt((a.vel**2).sum(axis=1)).max()
    return float(np.abs(a.vel - b.vel).max() / scale), float(np.abs(a.pos - b.pos).max())


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.compare_stokes_sphere", description=__doc__.splitlines()[0])
    ap.add_argument("snapshot")
    ap.add_argument("--reference", help="FE velocity at the particles (sph.stokes_sphere_reference --out)")
    ap.add_argument("--viscosity", type=float, help="the scene's viscosity, Pa s")
    ap.add_argument("--sphere-material", type=int, default=1, help="material index of the sphere (default 1)")
    ap.add_argument("--figure", help="draw the mid-plane v_z of SPH, FE and their difference to this PNG")
    ap.add_argument("--other", help="a second snapshot of the same particles (e.g. the 2-rank run)")
    args = ap.parse_args(argv)
    if args.other:
        dv, dx = difference(args.snapshot, args.other)
        print(f"largest velocity difference / largest speed: {dv:.3e}; largest position difference: {dx:.3e} m")
        return
    if not args.reference or not args.viscosity:
        sys.exit("give --reference FIELD.npz --viscosity MU, or --other SNAPSHOT.h5")
    c = compare(args.snapshot, args.reference, args.viscosity, args.sphere_material)
    print(f"{c['particles']} fluid particles, {c['sphere_particles']} in the sphere")
    print(f"sphere mean v_z: SPH {c['sphere_mean_vz_sph']:.5e} m/s, FE at the particles {c['sphere_mean_vz_fe']:.5e}"
          f" (FE volume mean {c['sphere_volume_mean_vz_fe']:.5e}): SPH / FE = "
          f"{c['sphere_mean_vz_sph'] / c['sphere_mean_vz_fe']:.4f}")
    print(f"max speed:       SPH {c['max_speed_sph']:.5e} m/s, FE {c['max_speed_fe']:.5e}: SPH / FE = "
          f"{c['max_speed_sph'] / c['max_speed_fe']:.4f}")
    print(f"L2 difference over the fluid particles: {c['l2']:.4f}")
    if args.figure:
        figure(args.snapshot, args.reference, args.viscosity, args.figure)


if __name__ == "__main__":
    main()
