# sph.plot_cavity: plots an SPH shear-driven cavity run (Liu & Liu 2003, sec. 4.3) and validates its centre-line velocities and vortex centre against sph.cavity_reference.
"""Usage:
    python3 -m sph.plot_cavity OUTPUT_DIR [--lid-velocity 1e-3] [--length 1e-3] [--re 1]
                               [--out DIR] [--points 41] [--ref-n 129]

Reads the first and last OUTPUT_DIR/snapshot_*.h5 (sorted by name) and writes to --out
(default OUTPUT_DIR):
  cavity_S5.png           (a) initial particles (fluid blue, boundary red), (b) final particles,
                          (c) final velocity field (streamlines of the interpolated velocity,
                          colour |v|/U clipped to the physical range [0, 1]: the lid is the fastest
                          point of the flow), (d) final pressure field (particles coloured by p;
                          the scenes' h is constant, so the seed's panel of smoothing lengths would be
                          one colour: its value is given in the title)
  cavity_centrelines.png  SPH u/U along x = L/2 and v/U along y = L/2 against the
                          finite-difference reference at the same Re (--re)
and OUTPUT_DIR/cavity_validation.yaml with the numbers it prints.

SPH values at a point are Shepard-normalised kernel interpolations from the fluid particles,
f(r) = sum_j f_j V_j W(|r - r_j|, h_j) / sum_j V_j W(|r - r_j|, h_j), V_j = m_j / rho_j, with
the 2D Wendland C2 kernel W = 7/(4 pi h^2) (1 - q/2)^4 (2 q + 1), q = r/h < 2 (sph.kernels, the
solver's own definition). The lines are
sampled at --points points spanning the fluid particles' extent. The SPH vortex centre is the
minimum of the stream function psi(x, y) = int_0^y u dy' (u = 0 on the bottom wall) of the
velocity interpolated to a fine grid, refined by a quadratic fit; the point of least speed
near it is given as a cross-check. Fluid particles outside [0, L]^2 are counted in every
snapshot (the 'no particle crosses a wall' check).
"""
import argparse
import os
import sys

import numpy as np

from sph import cavity_reference, snapshot as sph_snapshot
from sph.kernels import wendland_c2


def shepard(points, pos, h, vol, values, chunk=2000):
    """Shepard-normalised kernel interpolation of values (N, k) at points (M, 2); returns
    (M, k) values (NaN where no particle is in range) and the weight sums (M,)."""
    points, pos = np.asarray(points, float)[:, :2], np.asarray(pos, float)[:, :2]
    out, wsum = np.full((len(points), values.shape[1]), np.nan), np.zeros(len(points))
    for a in range(0, len(points), chunk):
        p = points[a:a + chunk]
        r = np.hypot(p[:, None, 0] - pos[None, :, 0], p[:, None, 1] - pos[None, :, 1])
        w = wendland_c2(r, h[None, :], 2) * vol[None, :]
        s = w.sum(axis=1)
        ok = s > 0.0
        out[a:a + chunk][ok] = (w[ok] @ values) / s[ok, None]
        wsum[a:a + chunk] = s
    return out, wsum


def sph_velocity(snap, points, lid_velocity):
    """(u/U, v/U, weight sum) interpolated from the fluid particles of snap at points (M, 2)."""
    vals, wsum = shepard(points, snap.pos, snap.h, snap.mass / snap.rho, snap.vel[:, :2] / lid_velocity)
    return vals[:, 0], vals[:, 1], wsum


def centreline_points(snap, length, npts):
    """Sample positions (in units of L) along x = L/2 and y = L/2 spanning the fluid extent."""
    lo = np.clip(snap.pos[:, :2].min(axis=0) / length, 0.0, 1.0)
    hi = np.clip(snap.pos[:, :2].max(axis=0) / length, 0.0, 1.0)
    return np.linspace(lo[1], hi[1], npts), np.linspace(lo[0], hi[0], npts)


def sph_profiles(snap, length, lid_velocity, ys, xs):
    half = np.full_like(ys, 0.5)
    u, _, wu = sph_velocity(snap, np.column_stack([half, ys]) * length, lid_velocity)
    _, v, wv = sph_velocity(snap, np.column_stack([xs, half]) * length, lid_velocity)
    return u, v, min(wu.min(), wv.min())


def reference_profiles_like_sph(snap, ref, length, ys, xs):
    """The reference velocity taken at every fluid particle's position and then interpolated to the
    centre-line points exactly like the SPH field (same particles, volumes and kernel): the SPH
    profile minus this one is the error of the particle velocities, free of the Shepard smoothing
    (which, one-sided under the lid, alone takes ~0.05 U off u at the top sample point)."""
    u_at, v_at = cavity_reference.velocity_at(ref, snap.pos[:, 0] / length, snap.pos[:, 1] / length)
    values = np.column_stack([u_at, v_at])
    half = np.full_like(ys, 0.5)
    vol = snap.mass / snap.rho
    u, _ = shepard(np.column_stack([half, ys]) * length, snap.pos, snap.h, vol, values)
    v, _ = shepard(np.column_stack([xs, half]) * length, snap.pos, snap.h, vol, values)
    return u[:, 0], v[:, 1]


def particle_deviations(snap, ref, length, lid_velocity, band):
    """Interpolation-free check: fluid particles within `band` (units of L) of x = L/2 (of y = L/2),
    their u/U (v/U) against the reference at their own positions. Returns (max |du|, its y, number of
    particles, max |dv|, its x, number)."""
    x, y = snap.pos[:, 0] / length, snap.pos[:, 1] / length
    u_ref, v_ref = cavity_reference.velocity_at(ref, x, y)
    du = np.abs(snap.vel[:, 0] / lid_velocity - u_ref)
    dv = np.abs(snap.vel[:, 1] / lid_velocity - v_ref)
    col, row = np.abs(x - 0.5) < band, np.abs(y - 0.5) < band
    iu, iv = np.flatnonzero(col)[np.argmax(du[col])], np.flatnonzero(row)[np.argmax(dv[row])]
    return du[iu], y[iu], int(col.sum()), dv[iv], x[iv], int(row.sum())


def grid_velocity(snap, length, lid_velocity, m=201):
    """(u/U, v/U) of snap interpolated to an m x m grid over the box, indexed [j, i] (0 off the fluid)."""
    g = np.linspace(0.0, 1.0, m)
    gx, gy = np.meshgrid(g, g)  # [j, i]
    u, v, _ = sph_velocity(snap, np.column_stack([gx.ravel(), gy.ravel()]) * length, lid_velocity)
    return np.nan_to_num(u.reshape(m, m)), np.nan_to_num(v.reshape(m, m))


def vortex_centre_of_grid(u, v):
    """Vortex centre (x, y in units of L) of a velocity field on the uniform grid of grid_velocity:
    the minimum of the stream function psi(x, y) = int_0^y u dy' (u = 0 on the bottom wall), refined
    by a quadratic fit, and the point of least speed within 0.1 L of it."""
    m = u.shape[0]
    g = np.linspace(0.0, 1.0, m)
    gx, gy = np.meshgrid(g, g)
    u = u.copy()
    u[0, :] = 0.0  # no-slip bottom wall
    dy = g[1] - g[0]
    psi = np.concatenate([np.zeros((1, m)), np.cumsum(0.5 * (u[1:] + u[:-1]) * dy, axis=0)])
    inner = np.zeros_like(psi, dtype=bool)
    inner[m // 10:-(m // 10), m // 10:-(m // 10)] = True  # keep off the walls
    j, i = np.unravel_index(int(np.argmin(np.where(inner, psi, np.inf))), psi.shape)
    xc, yc, _ = cavity_reference.quadratic_extremum(g, g, psi, i, j)
    speed = np.where(np.hypot(gx - xc, gy - yc) < 0.1, np.hypot(u, v), np.inf)
    j0, i0 = np.unravel_index(int(np.argmin(speed)), speed.shape)
    return (xc, yc), (g[i0], g[j0])


def sph_vortex_centre(snap, length, lid_velocity, m=201):
    """Vortex centre of one snapshot (see vortex_centre_of_grid)."""
    return vortex_centre_of_grid(*grid_velocity(snap, length, lid_velocity, m))


def count_outside(paths, length):
    """Number of fluid particles outside [0, L]^2 in each snapshot."""
    counts = []
    for p in paths:
        xy = sph_snapshot.read_snapshot(p).pos[:, :2]
        counts.append(int(np.count_nonzero(np.any((xy < 0.0) | (xy > length), axis=1))))
    return counts


def fluid_resolution(snap):
    """'40 x 40 fluid particles' for a square lattice's count, else 'N fluid particles'."""
    n = len(snap.ids)
    side = int(round(np.sqrt(n)))
    return f"{side} x {side} fluid particles" if side * side == n else f"{n} fluid particles"


def read_boundary(path):
    try:
        return sph_snapshot.read_boundary(path)
    except KeyError:
        return None


def plot_s5(first, last, bfirst, blast, length, lid_velocity, centres, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 10.5))
    s = 6.0 if len(first.ids) < 5000 else 1.0
    for ax, snap, bnd, tag in ((axes[0, 0], first, bfirst, "(a) initial"), (axes[0, 1], last, blast, "(b) final")):
        ax.scatter(snap.pos[:, 0] / length, snap.pos[:, 1] / length, s=s, c="tab:blue", lw=0, label=f"fluid ({len(snap.ids)})")
        if bnd is not None:
            ax.scatter(bnd.pos[:, 0] / length, bnd.pos[:, 1] / length, s=s, c="tab:red", lw=0, label=f"boundary ({len(bnd.ids)})")
        ax.set_title(f"{tag} particle positions, t = {snap.time:.3g} s")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize=9, markerscale=2)

    ax = axes[1, 0]
    m = 81
    g = np.linspace(0.0, 1.0, m)
    gx, gy = np.meshgrid(g, g)
    u, v, _ = sph_velocity(last, np.column_stack([gx.ravel(), gy.ravel()]) * length, lid_velocity)
    u, v = np.nan_to_num(u.reshape(m, m)), np.nan_to_num(v.reshape(m, m))
    speed = np.hypot(u, v)
    # |v| <= U in the flow (the lid is its fastest point); interpolation noise at the lid corners
    # goes above it, so the colour scale is clipped to [0, 1] U.
    from matplotlib.colors import Normalize
    strm = ax.streamplot(g, g, u, v, color=speed, cmap="viridis", norm=Normalize(0.0, 1.0), density=1.6,
                         linewidth=0.8, arrowsize=0.8)
    fig.colorbar(strm.lines, ax=ax, label="|v| / U (interpolated; clipped at 1)", shrink=0.85, extend="max")
    (xs, ys), (xr, yr) = centres
    ax.plot([xs], [ys], "o", mfc="none", mec="tab:orange", ms=10, mew=2, label=f"SPH centre ({xs:.3f}, {ys:.3f})")
    ax.plot([xr], [yr], "+", c="tab:red", ms=12, mew=2, label=f"reference ({xr:.3f}, {yr:.3f})")
    ax.annotate("", xy=(0.65, 1.03), xytext=(0.35, 1.03), annotation_clip=False,
                arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
    ax.text(0.5, 1.045, "lid U", ha="center", va="bottom", color="tab:red", fontsize=9)
    ax.set_title(f"(c) velocity field, t = {last.time:.3g} s", pad=18)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize=9)

    # (d) The pressure field (the seed's panel shows smoothing lengths, which are one value in these
    # scenes). Symmetric colour limits at the 98th percentile of |p|: the lid corners, where the
    # Stokes pressure ~ mu U / r is singular, would otherwise take the whole scale.
    ax = axes[1, 1]
    hs = np.concatenate([last.h] + ([blast.h] if blast is not None else []))
    hnote = (f"h = {hs[0] / length:.4g} L (constant)" if np.ptp(hs) <= 1e-9 * hs.max()
             else f"h = {hs.min() / length:.4g} .. {hs.max() / length:.4g} L")
    p_mpa = last.pressure * 1e3
    lim = float(np.percentile(np.abs(p_mpa), 98)) or 1.0
    sc = ax.scatter(last.pos[:, 0] / length, last.pos[:, 1] / length, c=p_mpa, s=2 * s,
                    cmap="RdBu_r", vmin=-lim, vmax=lim, lw=0)
    if blast is not None:
        ax.scatter(blast.pos[:, 0] / length, blast.pos[:, 1] / length, s=s, c="0.6", marker="s", lw=0)
    fig.colorbar(sc, ax=ax, label="p [mPa] (98th percentile of |p|; corners beyond)", shrink=0.85, extend="both")
    ax.set_title(f"(d) pressure, t = {last.time:.3g} s (walls grey; {hnote})")
    for ax in axes.ravel():
        ax.set_aspect("equal")
        ax.set_xlim(-0.04, 1.04)
        ax.set_ylim(-0.04, 1.04)
        ax.set_xlabel("x / L")
        ax.set_ylabel("y / L")
    fig.suptitle(f"shear-driven cavity ({last.scene}, {last.kernel}), {fluid_resolution(last)}, "
                 f"L = {length:g} m, U = {lid_velocity:g} m/s")
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)
    plt.close(fig)


def plot_centrelines(prof, ys, xs, u_sph, v_sph, t_last, history, re, out_png, mean=None, resolution=""):
    """mean: (u, v, u_ref_like, v_ref_like, t0): the time-mean SPH profiles over the steady window
    from t0 and the reference interpolated like SPH (same particles and kernel), drawn if given."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5.4))
    for t, u, v in history:
        a.plot(u, ys, "-", c="0.75", lw=0.8)
        b.plot(xs, v, "-", c="0.75", lw=0.8)
    if history:
        for ax in (a, b):
            ax.plot([], [], "-", c="0.75", lw=0.8, label=f"SPH, t = {history[0][0]:.3g} .. {history[-1][0]:.3g} s")
    a.plot(prof["u"], prof["y"], "r-", lw=1.5, label=f"finite-difference reference, Re = {re:g}")
    a.plot(u_sph, ys, "o", mfc="none", mec="tab:blue", ms=5, label=f"SPH, t = {t_last:.3g} s")
    if mean is not None:
        a.plot(mean[2], ys, "r--", lw=1.0, label="reference interpolated like SPH")
        a.plot(mean[0], ys, "k.", ms=5, label=f"SPH, mean over t >= {mean[4]:.3g} s")
    a.set_xlabel("u / U")
    a.set_ylabel("y / L")
    a.set_title("u along the vertical centre line x = L/2")
    b.plot(prof["x"], prof["v"], "r-", lw=1.5, label=f"finite-difference reference, Re = {re:g}")
    b.plot(xs, v_sph, "o", mfc="none", mec="tab:blue", ms=5, label=f"SPH, t = {t_last:.3g} s")
    if mean is not None:
        b.plot(xs, mean[3], "r--", lw=1.0, label="reference interpolated like SPH")
        b.plot(xs, mean[1], "k.", ms=5, label=f"SPH, mean over t >= {mean[4]:.3g} s")
    b.set_xlabel("x / L")
    b.set_ylabel("v / U")
    b.set_title("v along the horizontal centre line y = L/2")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=9)
    if resolution:
        fig.suptitle(resolution)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.plot_cavity", description=__doc__.split("\n")[0])
    ap.add_argument("output_dir")
    ap.add_argument("--lid-velocity", type=float, default=1e-3, help="U [m/s] (default 1e-3)")
    ap.add_argument("--length", type=float, default=1e-3, help="box side L [m] (default 1e-3)")
    ap.add_argument("--re", type=float, default=1.0, help="Reynolds number of the reference (default 1)")
    ap.add_argument("--out", default=None, help="folder for the figures (default OUTPUT_DIR)")
    ap.add_argument("--points", type=int, default=41, help="sample points per centre line (default 41)")
    ap.add_argument("--ref-n", type=int, default=129, help="reference grid nodes per side (default 129)")
    ap.add_argument("--window-from", type=float, default=None,
                    help="snapshots at t >= this [s] form the steady window (default: the last half of the run)")
    args = ap.parse_args(argv)
    paths = sph_snapshot.snapshot_paths(args.output_dir)
    if not paths:
        print(f"no snapshot_*.h5 in {args.output_dir}", file=sys.stderr)
        return 1
    out_dir = args.out or args.output_dir
    os.makedirs(out_dir, exist_ok=True)
    L, U = args.length, args.lid_velocity
    first, last = sph_snapshot.read_snapshot(paths[0]), sph_snapshot.read_snapshot(paths[-1])
    if last.dimension != 2:
        print(f"warning: snapshot dimension is {last.dimension}; using x and y only", file=sys.stderr)

    ref = cavity_reference.solve_cavity(re=args.re, n=args.ref_n)
    prof = cavity_reference.centreline_profiles(ref)
    xr, yr, _ = cavity_reference.vortex_centre(ref)
    ys, xs = centreline_points(last, L, args.points)
    u_sph, v_sph, wmin = sph_profiles(last, L, U, ys, xs)
    u_ref, v_ref = np.interp(ys, prof["y"], prof["u"]), np.interp(xs, prof["x"], prof["v"])
    du, dv = np.abs(u_sph - u_ref), np.abs(v_sph - v_ref)
    (xc, yc), (x0, y0) = sph_vortex_centre(last, L, U)
    dist = float(np.hypot(xc - xr, yc - yr))
    yu_sph, umin_sph = cavity_reference.profile_minimum(ys, u_sph)
    yu_ref, umin_ref = cavity_reference.profile_minimum(prof["y"], prof["u"])
    history = []
    for p in paths[1:-1]:
        snap = sph_snapshot.read_snapshot(p)
        history.append((snap.time,) + sph_profiles(snap, L, U, ys, xs)[:2])
    change = None
    if len(paths) > 2:  # steadiness: profile change between the last two snapshots
        _, up, vp = history[-1]
        change = float(max(np.nanmax(np.abs(u_sph - up)), np.nanmax(np.abs(v_sph - vp))))
    outside = count_outside(paths, L)

    plot_s5(first, last, read_boundary(paths[0]), read_boundary(paths[-1]), L, U,
            ((xc, yc), (xr, yr)), os.path.join(out_dir, "cavity_S5.png"))

    # the steady window: every snapshot from --window-from on, each checked on its own, and the
    # time-mean of their profiles
    t0 = args.window_from if args.window_from is not None else 0.5 * last.time
    window = [p for p in paths if sph_snapshot.read_snapshot(p).time >= t0 - 1e-12]
    band = 0.75 * L / np.sqrt(len(last.ids)) / L  # 0.75 dx: the two particle columns next to the line
    per_snapshot, mean_u, mean_v, mean_ur, mean_vr = [], 0.0, 0.0, 0.0, 0.0
    mean_grid_u, mean_grid_v = 0.0, 0.0
    for p in window:
        snap = sph_snapshot.read_snapshot(p)
        su, sv, _ = sph_profiles(snap, L, U, ys, xs)
        ru, rv = reference_profiles_like_sph(snap, ref, L, ys, xs)
        pu = particle_deviations(snap, ref, L, U, band)
        gu, gv = grid_velocity(snap, L, U)
        (cx, cy), _ = vortex_centre_of_grid(gu, gv)
        mean_grid_u, mean_grid_v = mean_grid_u + gu / len(window), mean_grid_v + gv / len(window)
        per_snapshot.append(dict(t=snap.time, du_line=float(np.nanmax(np.abs(su - u_ref))),
                                 du_like=float(np.nanmax(np.abs(su - ru))), dv_like=float(np.nanmax(np.abs(sv - rv))),
                                 du_particles=float(pu[0]), dv_particles=float(pu[3]),
                                 centre=float(np.hypot(cx - xr, cy - yr))))
        mean_u, mean_v = mean_u + su / len(window), mean_v + sv / len(window)
        mean_ur, mean_vr = mean_ur + ru / len(window), mean_vr + rv / len(window)
    print(f"steady window t >= {t0:.4g} s: {len(window)} snapshots")
    print("     t [s]  |du| line  |du| like  |dv| like  |du| part  |dv| part  centre [L]")
    for r in per_snapshot:
        print(f"  {r['t']:8.4g}  {r['du_line']:9.4f}  {r['du_like']:9.4f}  {r['dv_like']:9.4f}  "
              f"{r['du_particles']:9.4f}  {r['dv_particles']:9.4f}  {r['centre']:9.4f}")
    worst = {k: max(r[k] for r in per_snapshot) for k in per_snapshot[0] if k != "t"}
    mean_du_like = float(np.nanmax(np.abs(mean_u - mean_ur)))
    mean_dv_like = float(np.nanmax(np.abs(mean_v - mean_vr)))
    (mxc, myc), _ = vortex_centre_of_grid(mean_grid_u, mean_grid_v)
    plot_centrelines(prof, ys, xs, u_sph, v_sph, last.time, history, args.re,
                     os.path.join(out_dir, "cavity_centrelines.png"), (mean_u, mean_v, mean_ur, mean_vr, t0),
                     f"shear-driven cavity ({last.scene}): {fluid_resolution(last)}, Re = {args.re:g}")
    mean_centre = float(np.hypot(mxc - xr, myc - yr))

    iu, iv = int(np.nanargmax(du)), int(np.nanargmax(dv))
    rows = [
        ("output_dir", f"'{os.path.abspath(args.output_dir)}'", None),
        ("snapshot_first", f"'{os.path.basename(paths[0])}'", f"t = {first.time:.6g} s"),
        ("snapshot_last", f"'{os.path.basename(paths[-1])}'", f"t = {last.time:.6g} s"),
        ("time", f"{last.time:.6g}", "s"), ("step", f"{last.step}", None),
        ("reynolds_number", f"{args.re:g}", "of the reference"),
        ("lid_velocity", f"{U:g}", "m/s"), ("length", f"{L:g}", "m"),
        ("reference_grid", f"{ref['n']}", "stream-function/vorticity nodes per side"),
        ("points_per_line", f"{args.points}", f"min Shepard weight sum {wmin:.3f}"),
        ("max_abs_du_vertical_centreline", f"{du[iu]:.5f}", f"max |u_sph - u_ref| / U on x = L/2, at y = {ys[iu]:.4f} L"),
        ("max_abs_dv_horizontal_centreline", f"{dv[iv]:.5f}", f"max |v_sph - v_ref| / U on y = L/2, at x = {xs[iv]:.4f} L"),
        ("rms_du_vertical_centreline", f"{np.sqrt(np.nanmean(du ** 2)):.5f}", None),
        ("rms_dv_horizontal_centreline", f"{np.sqrt(np.nanmean(dv ** 2)):.5f}", None),
        ("u_min_sph", f"[{umin_sph:.5f}, {yu_sph:.5f}]", "[min u/U on x = L/2, its y/L]"),
        ("u_min_reference", f"[{umin_ref:.5f}, {yu_ref:.5f}]", None),
        ("vortex_centre_sph", f"[{xc:.5f}, {yc:.5f}]", "units of L; minimum of psi = int u dy"),
        ("vortex_centre_sph_least_speed", f"[{x0:.5f}, {y0:.5f}]", "cross-check, grid point"),
        ("vortex_centre_reference", f"[{xr:.5f}, {yr:.5f}]", "units of L"),
        ("vortex_centre_distance", f"{dist:.5f}", "units of L"),
        ("window_from", f"{t0:.6g}", f"s; {len(window)} snapshots in the steady window"),
        ("window_max_du_vs_reference_line", f"{worst['du_line']:.5f}", "/ U, max over the window: SPH interpolated vs the reference's own line"),
        ("window_max_du_like_for_like", f"{worst['du_like']:.5f}", "/ U, max over the window: SPH vs the reference interpolated like SPH (the target)"),
        ("window_max_dv_like_for_like", f"{worst['dv_like']:.5f}", "/ U, the same for v on y = L/2"),
        ("window_max_du_particles", f"{worst['du_particles']:.5f}", f"/ U, particles within {band:.4f} L of x = L/2 vs the reference at their positions"),
        ("window_max_dv_particles", f"{worst['dv_particles']:.5f}", f"/ U, particles within {band:.4f} L of y = L/2"),
        ("window_max_vortex_centre_distance", f"{worst['centre']:.5f}", "units of L"),
        ("window_mean_profile_du_like_for_like", f"{mean_du_like:.5f}", "/ U, time-mean profile over the window"),
        ("window_mean_profile_dv_like_for_like", f"{mean_dv_like:.5f}", "/ U"),
        ("window_mean_vortex_centre", f"[{mxc:.5f}, {myc:.5f}]", f"units of L, of the time-mean field; {mean_centre:.5f} L from the reference"),
        ("max_profile_change_last_two_snapshots", "null" if change is None else f"{change:.5f}", "/ U (steadiness)"),
        ("fluid_particles_outside_box", f"[{', '.join(str(c) for c in outside)}]", "per snapshot"),
        ("fluid_particles_outside_box_max", f"{max(outside)}", None),
    ]
    text = "# cavity validation written by python3 -m sph.plot_cavity\n" + "".join(
        f"{k}: {v}" + (f"  # {c}" if c else "") + "\n" for k, v, c in rows)
    with open(os.path.join(args.output_dir, "cavity_validation.yaml"), "w") as f:
        f.write(text)
    print(text, end="")
    print(f"wrote {os.path.join(out_dir, 'cavity_S5.png')}, {os.path.join(out_dir, 'cavity_centrelines.png')}, "
          f"{os.path.join(args.output_dir, 'cavity_validation.yaml')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
