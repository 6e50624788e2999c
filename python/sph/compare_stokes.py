# sph.compare_stokes: the Stokes-integrator blob against the finite-element reference (sph.stokes_reference):
# the t = 0 max speed and the L2 difference of the velocity field on the reference grid, and, with
# --track, the blob's centroid, area and confinement through a run's snapshots.
"""Compare an SPH Stokes-blob snapshot with the FE Stokes velocity of the same set-up.

    python3 -m sph.compare_stokes SNAPSHOT.h5 --reference FIELD.npz --viscosity MU [--errors-yaml FILE]
    python3 -m sph.compare_stokes --track OUTPUT_DIR [--radius R] [--floor Y0]

FIELD.npz is `python3 -m sph.stokes_reference --out FIELD.npz --grid N` (velocity in m/s at the
N x N cell centres for mu = 1 Pa s; scaled here by 1/mu). The SPH velocity is brought to the grid
by the Shepard-normalised kernel interpolation over fluid and wall particles,
v(x) = sum_j V_j v_j W(x - x_j, h) / sum_j V_j W(x - x_j, h) (V_j = m_j / rho_j; walls at rest);
where a grid point coincides with a particle (t = 0, grid spacing = particle spacing) the
particle's own velocity is taken instead (interpolation would smooth it). Printed:
  max speed: max_i |v_i| over the fluid particles against the max over the FE field (the FE
             field's maximum, taken at its grid points, is within the grid's resolution of it);
  L2:        sqrt(sum |v_sph - v_fe|^2 / sum |v_fe|^2) over the grid points.
--errors-yaml FILE: the same numbers as YAML (time, max_speed_ratio, l2, points, coinciding), e.g.
for sph.trade's error: {command, file, key}.
--track: per snapshot the blob's centroid (m), its centroid height in units of R above the floor,
its area as the area of the grid cells (spacing / 4) where the kernel colour function of the blob
is >= 1/2 (relative to the first snapshot), a second area measure, the summed areas of the blob
particles' Voronoi cells (generators: every fluid and wall particle, so each fluid cell is bounded;
relative to the first snapshot), the total mass, and whether every fluid particle lies inside the box
[0, L]^2. The colour-function area depends on the kernel and on how the particles lie along the blob's
edge; the Voronoi area is the space the blob's particles themselves take up.
"""
import argparse
import glob
import os
import sys

import numpy as np

from sph.kernels import wendland_c2
from sph.snapshot import read_boundary, read_snapshot, snapshot_paths


def _particles(path):
    fluid = read_snapshot(path)
    try:
        wall = read_boundary(path)
    except KeyError:
        wall = None
    return fluid, wall


def interpolate(points, pos, vol, values, h):
    """Shepard kernel interpolation of `values` (N x k) at `points` (M x 2) with Wendland C2."""
    out = np.zeros((len(points), values.shape[1]))
    for start in range(0, len(points), 512):
        p = points[start:start + 512]
        r = np.sqrt(((p[:, None, :] - pos[None, :, :2]) ** 2).sum(axis=2))
        w = wendland_c2(r, h, 2) * vol[None, :]
        out[start:start + 512] = (w @ values) / w.sum(axis=1)[:, None]
    return out


def compare(snapshot, reference, viscosity):
    fluid, wall = _particles(snapshot)
    ref = np.load(reference)
    grid = np.stack([ref["x"], ref["y"]], axis=1)
    vref = np.stack([ref["u"], ref["v"]], axis=1) / viscosity
    pos = fluid.pos[:, :2]
    vel = fluid.vel[:, :2]
    vol = fluid.mass / fluid.rho
    if wall is not None and len(wall.ids):
        pos = np.vstack([pos, wall.pos[:, :2]])
        vel = np.vstack([vel, wall.vel[:, :2]])
        vol = np.concatenate([vol, wall.mass / wall.rho])
    h = float(fluid.h[0])
    spacing = float(np.sqrt(vol[0]))
    # coinciding points: the particle itself
    key = {tuple(np.round(p / (1e-3 * spacing)).astype(np.int64)): i for i, p in enumerate(fluid.pos[:, :2])}
    idx = np.array([key.get(tuple(np.round(g / (1e-3 * spacing)).astype(np.int64)), -1) for g in grid])
    vsph = np.empty_like(vref)
    hit = idx >= 0
    vsph[hit] = fluid.vel[idx[hit], :2]
    if (~hit).any():
        vsph[~hit] = interpolate(grid[~hit], pos, vol, vel, h)
    speed_sph = np.sqrt((fluid.vel[:, :2] ** 2).sum(axis=1)).max()
    speed_ref = np.sqrt((vref ** 2).sum(axis=1)).max()
    l2 = np.sqrt(((vsph - vref) ** 2).sum() / (vref ** 2).sum())
    return {"max_speed_sph": speed_sph, "max_speed_fe": speed_ref, "max_speed_ratio": speed_sph / speed_ref,
            "l2": l2, "points": len(grid), "coinciding": int(hit.sum()), "time": fluid.time}


def blob_area(fluid, blob_material, spacing, h, box):
    """Area (m^2) where the kernel colour function of the blob is >= 1/2, on cells of spacing / 4."""
    step = spacing / 4.0
    blob = fluid.material == blob_material
    lo = fluid.pos[blob, :2].min(axis=0) - 2 * h
    hi = fluid.pos[blob, :2].max(axis=0) + 2 * h
    lo = np.maximum(lo, 0.0)
    hi = np.minimum(hi, box)
    xs = np.arange(lo[0] + step / 2, hi[0], step)
    ys = np.arange(lo[1] + step / 2, hi[1], step)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
    vol = fluid.mass / fluid.rho
    near = np.all((fluid.pos[:, :2] > lo - 2 * h) & (fluid.pos[:, :2] < hi + 2 * h), axis=1)
    colour = interpolate(pts, fluid.pos[near], vol[near], blob[near].astype(float)[:, None], h)[:, 0]
    return float((colour >= 0.5).sum() * step * step)


def voronoi_area(fluid, wall, blob_material):
    """Summed area (m^2) of the blob particles' Voronoi cells among all fluid and wall particles."""
    from scipy.spatial import ConvexHull, Voronoi

    points = fluid.pos[:, :2] if wall is None else np.vstack([fluid.pos[:, :2], wall.pos[:, :2]])
    vor = Voronoi(points)
    area = 0.0
    for i in np.nonzero(fluid.material == blob_material)[0]:
        region = vor.regions[vor.point_region[i]]
        if -1 in region or len(region) < 3:
            raise ValueError("a blob particle's Voronoi cell is unbounded (no wall particles around the fluid?)")
        area += ConvexHull(vor.vertices[region]).volume  # a 2D hull's "volume" is its area
    return area


def track(directory, radius, floor, box, blob_material):
    rows = []
    first_area = first_voronoi = None
    for path in snapshot_paths(directory):
        fluid, wall = _particles(path)
        blob = fluid.material == blob_material
        centroid = (fluid.mass[blob, None] * fluid.pos[blob, :2]).sum(axis=0) / fluid.mass[blob].sum()
        spacing = float(np.sqrt(fluid.mass[~blob][0] / fluid.rho[~blob][0]))
        area = blob_area(fluid, blob_material, spacing, float(fluid.h[0]), box)
        first_area = first_area or area
        voronoi = voronoi_area(fluid, wall, blob_material)
        first_voronoi = first_voronoi or voronoi
        inside = bool(np.all((fluid.pos[:, :2] >= 0.0) & (fluid.pos[:, :2] <= box)))
        rows.append((fluid.time, centroid[0], centroid[1], (centroid[1] - floor) / radius, area / first_area,
                     voronoi / first_voronoi, fluid.mass.sum(), inside, np.sqrt((fluid.vel ** 2).sum(axis=1)).max()))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("snapshot", nargs="?", help="an SPH snapshot (.h5) of the blob")
    ap.add_argument("--reference", help="the FE field (.npz of sph.stokes_reference --out), for mu = 1 Pa s")
    ap.add_argument("--viscosity", type=float, default=1.0, help="mu of the SPH run, Pa s (default 1)")
    ap.add_argument("--errors-yaml", metavar="FILE", help="also write the comparison's numbers to this YAML file")
    ap.add_argument("--track", metavar="DIR", help="a run's output directory: centroid, area, mass, confinement")
    ap.add_argument("--radius", type=float, default=1.5e-4, help="blob radius R, m (default 1.5e-4)")
    ap.add_argument("--floor", type=float, default=0.0, help="floor height, m (default 0)")
    ap.add_argument("--box", type=float, default=1e-3, help="box side L, m (default 1e-3)")
    ap.add_argument("--blob-material", type=int, default=1, help="material id of the blob (default 1)")
    args = ap.parse_args(argv)
    if args.track:
        print("time_s centroid_x_m centroid_y_m height_over_R area_ratio voronoi_area_ratio mass_kg inside_box "
              "max_speed_m_per_s")
        for row in track(args.track, args.radius, args.floor, args.box, args.blob_material):
            print("%.6g %.6e %.6e %.4f %.5f %.5f %.12e %s %.4e" % row)
        return 0
    if not args.snapshot or not args.reference:
        ap.error("give SNAPSHOT and --reference (or --track DIR)")
    r = compare(args.snapshot, args.reference, args.viscosity)
    print("t = %g s: max speed SPH %.5e m/s, FE %.5e m/s, ratio %.4f; L2 difference %.4f over %d grid points "
          "(%d at particles)" % (r["time"], r["max_speed_sph"], r["max_speed_fe"], r["max_speed_ratio"], r["l2"],
                                 r["points"], r["coinciding"]))
    if args.errors_yaml:
        with open(args.errors_yaml, "w") as f:
            f.write("# sph.compare_stokes %s against %s (mu = %g Pa s)\n" % (args.snapshot, args.reference,
                                                                            args.viscosity))
            for key in ("time", "max_speed_sph", "max_speed_fe", "max_speed_ratio", "l2"):
                f.write("%s: %.10g\n" % (key, r[key]))
            f.write("points: %d\ncoinciding: %d\n" % (r["points"], r["coinciding"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
