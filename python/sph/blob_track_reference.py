"""sph.blob_track_reference: the sinking blob's centroid track in the Stokes regime from a sequence of
finite-element Stokes solves (sph.stokes_reference), an independent reference for a run's track
(python3 -m sph.compare_stokes --track).

At Re << 1 the flow is quasi-steady: at each instant it is the Stokes flow of the blob where it is.
The blob is taken as the circle of the initial radius (an SPH blob keeps its area to a fraction of a
per cent and stays nearly round until it nears the floor), so its centroid sinks at the mean velocity
U(y) of the FE flow over the circle centred at height y. The tool solves the FE problem at a set of
heights, fits 1/U(y) with a cubic spline and integrates t(y) = int_y^y0 dy' / U(y') from the starting
height y0. It prints U(y) and the time the centroid reaches each height above the floor, in units of
R, and optionally writes them to a CSV.

usage: python3 -m sph.blob_track_reference [--heights N] [--to R_OVER] [--radius R] [--centre CX CY]
           [--viscosity MU] [--refine N] [--edge-refine K] [--csv FILE] [--compare DIR]
--compare DIR also reads a run's snapshots (as compare_stokes --track) and prints the run's centroid
height beside the reference's at each snapshot time. Needs scikit-fem and scipy.
"""
import argparse
import sys

import numpy as np

from sph import stokes_reference as ref


def mean_velocity_in_circle(basis_u, u, centre, radius, rings=12, per_ring=48):
    """Area mean of the FE velocity over the circle (midpoint rule on a polar grid), scaled units."""
    r = (np.arange(rings) + 0.5) / rings * radius
    theta = (np.arange(per_ring) + 0.5) / per_ring * 2.0 * np.pi
    rr, tt = np.meshgrid(r, theta, indexing="ij")
    points = np.vstack([(centre[0] + rr * np.cos(tt)).ravel(), (centre[1] + rr * np.sin(tt)).ravel()])
    ux, uy = ref.velocity_at(basis_u, u, points)
    weight = rr.ravel()  # the area element r dr dtheta
    return float(np.sum(ux * weight) / np.sum(weight)), float(np.sum(uy * weight) / np.sum(weight))


def sinking_speed(height, args):
    """The blob's mean sinking speed (m/s, positive downwards) with its centre at `height` (m)."""
    L = args.length
    centre = (args.centre[0] / L, height / L)
    radius = args.radius / L
    mesh = ref.circle_mesh(args.refine, args.edge_refine, centre, radius)
    basis_u, u, _, _ = ref.solve_taylor_hood(mesh, ref.blob_force(centre, radius))
    _, uy = mean_velocity_in_circle(basis_u, u, centre, radius)
    return -uy * args.drho * args.g * L**2 / args.viscosity


def track_times(heights, speeds, query):
    """t(y) = int_y^y0 dy' / U(y') for each y in `query` (y0 = heights[0], heights decreasing), with
    1/U fitted by a cubic spline through the solved heights."""
    from scipy.interpolate import CubicSpline

    order = np.argsort(heights)
    spline = CubicSpline(np.asarray(heights)[order], 1.0 / np.asarray(speeds)[order])
    antiderivative = spline.antiderivative()
    return antiderivative(heights[0]) - antiderivative(np.asarray(query))


def run_track(directory, radius, floor, blob_material=1):
    """(times, centroid heights over the floor in R) of a run's snapshots."""
    from sph import compare_stokes

    times, heights = [], []
    for path in compare_stokes.snapshot_paths(directory):
        fluid, _ = compare_stokes._particles(path)
        blob = fluid.material == blob_material
        y = float((fluid.mass[blob] * fluid.pos[blob, 1]).sum() / fluid.mass[blob].sum())
        times.append(fluid.time)
        heights.append((y - floor) / radius)
    return np.array(times), np.array(heights)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.blob_track_reference", description=__doc__.splitlines()[0])
    ap.add_argument("--heights", type=int, default=12, help="FE solves between the start and --to (default 12)")
    ap.add_argument("--to", type=float, default=1.25, help="lowest centroid height over the floor, in R (default 1.25)")
    ref.add_setup_arguments(ap, viscosity=5.0e3)
    ap.add_argument("--csv", help="write height_m, height_over_R, speed_m_per_s, time_s to this file")
    ap.add_argument("--compare", metavar="DIR", help="a run's output directory: its track beside the reference")
    args = ap.parse_args(argv)
    if ref.fem is None:
        sys.exit(f"sph.blob_track_reference needs scikit-fem and scipy ({ref.IMPORT_ERROR}); pip install scikit-fem")
    R, y0 = args.radius, args.centre[1]
    heights = np.linspace(y0, args.to * R, args.heights)
    speeds = np.array([sinking_speed(y, args) for y in heights])
    times = track_times(heights, speeds, heights)
    print("height_m height_over_R sinking_speed_m_per_s time_s")
    for y, s, t in zip(heights, speeds, times):
        print(f"{y:.6e} {y / R:.4f} {s:.5e} {t:.6g}")
    for target in (1.5,):
        if args.to <= target <= y0 / R:
            print(f"reference: the centroid reaches {target} R above the floor at t = "
                  f"{float(track_times(heights, speeds, [target * R])[0]):.4g} s")
    if args.csv:
        with open(args.csv, "w") as out:
            out.write("height_m,height_over_R,sinking_speed_m_per_s,time_s\n")
            for y, s, t in zip(heights, speeds, times):
                out.write(f"{y:.9e},{y / R:.6f},{s:.9e},{t:.9e}\n")
    if args.compare:
        run_t, run_h = run_track(args.compare, R, 0.0)
        fine = np.linspace(y0, args.to * R, 400)
        fine_t = track_times(heights, speeds, fine)
        print("time_s run_height_over_R reference_height_over_R")
        for t, h in zip(run_t, run_h):
            ref_h = np.interp(t, fine_t, fine / R) if t <= fine_t[-1] else float("nan")
            print(f"{t:.6g} {h:.4f} {ref_h:.4f}")
        below = np.nonzero(run_h <= 1.5)[0]
        if len(below) and below[0] > 0:
            k = below[0]
            t15 = run_t[k - 1] + (run_t[k] - run_t[k - 1]) * (run_h[k - 1] - 1.5) / (run_h[k - 1] - run_h[k])
            ref15 = float(track_times(heights, speeds, [1.5 * R])[0])
            print(f"run: the centroid reaches 1.5 R above the floor at t = {t15:.4g} s, "
                  f"{t15 / ref15:.3f} of the reference's {ref15:.4g} s")
        else:
            print("run: the centroid does not pass 1.5 R above the floor in its snapshots")


if __name__ == "__main__":
    main()
