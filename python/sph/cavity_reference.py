# sph.cavity_reference: independent steady stream-function/vorticity finite-difference solution of the 2D lid-driven cavity, the reference for the SPH cavity runs.
"""Steady incompressible flow in the unit square, lid y = 1 moving at u = 1 in +x, other walls
at rest, in units of the box size L and the lid speed U (Re = U L / nu).

    laplacian(psi) = -omega,     u = d psi/dy,  v = -d psi/dx,  omega = dv/dx - du/dy,
    u d omega/dx + v d omega/dy = (1/Re) laplacian(omega),

second-order central differences on an n x n node grid (spacing 1/(n-1)), psi = 0 on the
walls and Thom's wall vorticity omega_w = -2 psi_1 / h^2 (- 2 U / h on the lid), psi_1 the
stream function one node inside. Iteration: red-black SOR sweeps of the Poisson equation and of
the vorticity transport equation (advection terms included), the wall vorticity under-relaxed,
until the residual (below) is under tol.

Arrays are indexed [j, i]: row j is y = y[j], column i is x = x[i] (matplotlib's 'xy' layout).

Usage:
    python3 -m sph.cavity_reference [--re 1] [--n 129] [--tol 1e-8]
                                    [--out output/cavity_reference.npz] [--study 65 129 257]
"""
import argparse
import os
import time

import numpy as np


def sor_factor(n):
    """Over-relaxation factor that worked best for the coupled iteration (tried n = 65 .. 257);
    a little below the optimum 2/(1 + sin(pi h)) of the Poisson problem alone."""
    return 2.0 / (1.0 + 2.0 * np.sin(np.pi / (n - 1)))


def _velocities(psi, h):
    """Nodal u = psi_y, v = -psi_x (central differences), wall values from the boundary conditions."""
    u, v = np.zeros_like(psi), np.zeros_like(psi)
    u[1:-1, 1:-1] = (psi[2:, 1:-1] - psi[:-2, 1:-1]) / (2.0 * h)
    v[1:-1, 1:-1] = -(psi[1:-1, 2:] - psi[1:-1, :-2]) / (2.0 * h)
    u[-1, :] = 1.0  # the lid (corners included, by convention)
    return u, v


def _thom(psi, h):
    """Thom's wall vorticity on the four walls (corners excluded): top, bottom, left, right."""
    return (-2.0 * psi[-2, 1:-1] / h ** 2 - 2.0 / h, -2.0 * psi[1, 1:-1] / h ** 2,
            -2.0 * psi[1:-1, 1] / h ** 2, -2.0 * psi[1:-1, -2] / h ** 2)


_WALLS = ((-1, slice(1, -1)), (0, slice(1, -1)), (slice(1, -1), 0), (slice(1, -1), -1))


def residual(psi, omega, re, h):
    """max(|lap_h psi + omega|, |h^2 (lap_h omega - Re (u omega_x + v omega_y))|,
    |omega_wall - Thom(psi)|) over the nodes, divided by max |omega| (dimensionless)."""
    P, O = psi, omega
    rp = (P[1:-1, 2:] + P[1:-1, :-2] + P[2:, 1:-1] + P[:-2, 1:-1] - 4.0 * P[1:-1, 1:-1]) / h ** 2 + O[1:-1, 1:-1]
    u, v = _velocities(psi, h)
    e, w, n, s = O[1:-1, 2:], O[1:-1, :-2], O[2:, 1:-1], O[:-2, 1:-1]
    ro = e + w + n + s - 4.0 * O[1:-1, 1:-1] - 0.5 * re * h * (u[1:-1, 1:-1] * (e - w) + v[1:-1, 1:-1] * (n - s))
    rb = max(np.abs(t - O[idx]).max() for t, idx in zip(_thom(psi, h), _WALLS))
    return max(np.abs(rp).max(), np.abs(ro).max(), rb) / max(np.abs(O).max(), 1e-300)


class _Diverged(RuntimeError):
    pass


def solve_cavity(re=1.0, n=129, tol=1e-8, max_iter=200000, sor=None, wall_relax=0.05, check_every=50):
    """Steady cavity solution at Reynolds number re on an n x n grid. Returns a dict with x, y
    (1D node coordinates), psi, omega, u, v ((n, n), [j, i]), and re, n, residual, iterations,
    sor. If the iteration diverges (at larger Re) it restarts with a smaller SOR factor."""
    if n < 5:
        raise ValueError("n must be >= 5")
    if not re > 0.0:
        raise ValueError("re must be > 0")
    w = sor_factor(n) if sor is None else float(sor)
    while True:
        try:
            return _iterate(re, n, tol, max_iter, w, wall_relax, check_every)
        except _Diverged:
            if sor is not None or w <= 1.05:
                raise
            w = 1.0 + 0.5 * (w - 1.0)


def _iterate(re, n, tol, max_iter, w, wall_relax, check_every):
    h = 1.0 / (n - 1)
    psi, omega = np.zeros((n, n)), np.zeros((n, n))
    jj, ii = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    red = ((ii + jj) % 2 == 0)[1:-1, 1:-1]
    colours = (red, ~red)
    res, it = np.inf, 0
    for it in range(1, max_iter + 1):
        P = psi[1:-1, 1:-1]  # views: in-place updates write through to psi / omega
        for m in colours:
            gs = 0.25 * (psi[1:-1, 2:] + psi[1:-1, :-2] + psi[2:, 1:-1] + psi[:-2, 1:-1] + h * h * omega[1:-1, 1:-1])
            P[m] += w * (gs[m] - P[m])
        for target, idx in zip(_thom(psi, h), _WALLS):
            omega[idx] += wall_relax * (target - omega[idx])
        u, v = _velocities(psi, h)
        a, b = 0.5 * re * h * u[1:-1, 1:-1], 0.5 * re * h * v[1:-1, 1:-1]
        O = omega[1:-1, 1:-1]
        for m in colours:
            e, wst, no, so = omega[1:-1, 2:], omega[1:-1, :-2], omega[2:, 1:-1], omega[:-2, 1:-1]
            gs = 0.25 * (e + wst + no + so - a * (e - wst) - b * (no - so))
            O[m] += w * (gs[m] - O[m])
        if it % check_every == 0:
            res = residual(psi, omega, re, h)
            if not np.isfinite(res) or res > 1e6:
                raise _Diverged(f"iteration diverged at step {it} (residual {res}); lower sor/wall_relax")
            if res < tol:
                break
    else:
        raise RuntimeError(f"not converged in {max_iter} iterations (residual {res:.3g})")
    # corner vorticity is not used by the 5-point stencils: mean of its two wall neighbours
    for j, i, dj, di in ((0, 0, 1, 1), (0, -1, 1, -1), (-1, 0, -1, 1), (-1, -1, -1, -1)):
        omega[j, i] = 0.5 * (omega[j + dj, i] + omega[j, i + di])
    u, v = _velocities(psi, h)
    x = np.linspace(0.0, 1.0, n)
    return dict(x=x, y=x.copy(), psi=psi, omega=omega, u=u, v=v, re=float(re), n=int(n),
                residual=float(res), iterations=int(it), sor=float(w))


def _interp_line(coord, field, at, axis):
    """field (n, n) linearly interpolated to the line coordinate `at` along axis (1: x, 0: y)."""
    k = int(np.clip(np.searchsorted(coord, at) - 1, 0, len(coord) - 2))
    t = (at - coord[k]) / (coord[k + 1] - coord[k])
    a, b = (field[:, k], field[:, k + 1]) if axis == 1 else (field[k, :], field[k + 1, :])
    return (1.0 - t) * a + t * b


def velocity_at(sol, x, y):
    """(u, v) of the solution bilinearly interpolated at points (x, y) in units of L (arrays of the
    same shape; points outside the unit square are clipped onto it)."""
    xs, ys = sol["x"], sol["y"]
    x, y = np.clip(np.asarray(x, float), 0.0, 1.0), np.clip(np.asarray(y, float), 0.0, 1.0)
    i = np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2)
    j = np.clip(np.searchsorted(ys, y) - 1, 0, len(ys) - 2)
    tx, ty = (x - xs[i]) / (xs[i + 1] - xs[i]), (y - ys[j]) / (ys[j + 1] - ys[j])

    def bilinear(f):
        return ((1 - tx) * (1 - ty) * f[j, i] + tx * (1 - ty) * f[j, i + 1]
                + (1 - tx) * ty * f[j + 1, i] + tx * ty * f[j + 1, i + 1])

    return bilinear(sol["u"]), bilinear(sol["v"])


def centreline_profiles(sol):
    """dict(y, u): u/U along the vertical centre line x = 0.5; dict(x, v): v/U along y = 0.5."""
    return dict(y=sol["y"].copy(), u=_interp_line(sol["x"], sol["u"], 0.5, 1),
                x=sol["x"].copy(), v=_interp_line(sol["y"], sol["v"], 0.5, 0))


def _parabola_extremum(s, f, k):
    """Vertex (s, f) of the parabola through nodes k-1, k, k+1 (uniform spacing)."""
    k = int(np.clip(k, 1, len(s) - 2))
    fm, f0, fp = f[k - 1], f[k], f[k + 1]
    den = fm - 2.0 * f0 + fp
    d = 0.0 if den == 0.0 else 0.5 * (fm - fp) / den
    return s[k] + d * (s[1] - s[0]), f0 - 0.25 * (fm - fp) * d


def profile_minimum(s, f):
    """(position, value) of the minimum of a sampled profile, refined by a parabola."""
    return _parabola_extremum(np.asarray(s), np.asarray(f), int(np.argmin(f)))


def quadratic_extremum(x, y, f, i, j):
    """Stationary point (x, y, f) of the least-squares quadratic through the 3 x 3 nodes around
    f[j, i] on the uniform grid x, y."""
    i, j = int(np.clip(i, 1, len(x) - 2)), int(np.clip(j, 1, len(y) - 2))
    dx, dy = x[1] - x[0], y[1] - y[0]
    sj, si = np.meshgrid([-1.0, 0.0, 1.0], [-1.0, 0.0, 1.0], indexing="ij")
    sj, si = sj.ravel(), si.ravel()
    a = np.column_stack([np.ones(9), si, sj, si * si, si * sj, sj * sj])
    c = np.linalg.lstsq(a, f[j - 1:j + 2, i - 1:i + 2].ravel(), rcond=None)[0]
    hess = np.array([[2.0 * c[3], c[4]], [c[4], 2.0 * c[5]]])
    d = np.linalg.solve(hess, -c[1:3])
    if np.any(np.abs(d) > 1.5):  # fit unreliable: keep the node
        d = np.zeros(2)
    val = c[0] + c[1] * d[0] + c[2] * d[1] + c[3] * d[0] ** 2 + c[4] * d[0] * d[1] + c[5] * d[1] ** 2
    return x[i] + d[0] * dx, y[j] + d[1] * dy, float(val)


def vortex_centre(sol):
    """(x, y, psi) of the primary vortex centre: the extremum of psi of largest magnitude
    (a minimum for a lid moving in +x), refined by a quadratic fit."""
    psi = sol["psi"]
    j, i = np.unravel_index(int(np.argmax(np.abs(psi))), psi.shape)
    return quadratic_extremum(sol["x"], sol["y"], psi, i, j)


def summary(sol):
    """Vortex centre, min u/U on x = 0.5 and its y, as a dict of floats."""
    xc, yc, pc = vortex_centre(sol)
    prof = centreline_profiles(sol)
    yu, umin = profile_minimum(prof["y"], prof["u"])
    xv, vmax = _parabola_extremum(prof["x"], prof["v"], int(np.argmax(prof["v"])))
    xw, vmin = profile_minimum(prof["x"], prof["v"])
    return dict(x_centre=xc, y_centre=yc, psi_centre=pc, u_min=umin, y_u_min=yu,
                v_max=vmax, x_v_max=xv, v_min=vmin, x_v_min=xw)


def _print_summary(sol, seconds):
    s = summary(sol)
    print(f"Re = {sol['re']:g}, n = {sol['n']}: {sol['iterations']} iterations (SOR {sol['sor']:.3f}), residual "
          f"{sol['residual']:.2e}, {seconds:.1f} s")
    print(f"  vortex centre (x, y) = ({s['x_centre']:.4f}, {s['y_centre']:.4f}) L, psi = {s['psi_centre']:.6f} U L")
    print(f"  min u/U on x = L/2: {s['u_min']:.4f} at y = {s['y_u_min']:.4f} L")
    print(f"  v/U on y = L/2: max {s['v_max']:.4f} at x = {s['x_v_max']:.4f} L, "
          f"min {s['v_min']:.4f} at x = {s['x_v_min']:.4f} L")
    return s


def grid_study(re, sizes, tol):
    """Solve at each n in sizes and print the summary quantities and their changes."""
    rows = []
    for n in sizes:
        t0 = time.time()
        sol = solve_cavity(re=re, n=n, tol=tol)
        rows.append((n, _print_summary(sol, time.time() - t0)))
    keys = ("x_centre", "y_centre", "psi_centre", "u_min", "y_u_min", "v_max", "v_min")
    print("\ngrid convergence (Re = %g)" % re)
    print("%6s" % "n" + "".join("%12s" % k for k in keys))
    for n, s in rows:
        print("%6d" % n + "".join("%12.6f" % s[k] for k in keys))
    for (n0, s0), (n1, s1) in zip(rows, rows[1:]):
        print("%6s" % f"{n1}-{n0}" + "".join("%12.2e" % (s1[k] - s0[k]) for k in keys))
    if len(rows) >= 3:  # observed order from the last three
        (_, a), (_, b), (_, c) = rows[-3:]
        orders = []
        for k in keys:
            d0, d1 = b[k] - a[k], c[k] - b[k]
            orders.append(np.log2(abs(d0 / d1)) if d1 != 0.0 and d0 != 0.0 else np.nan)
        print("%6s" % "order" + "".join("%12.2f" % p for p in orders))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.cavity_reference", description=__doc__.split("\n")[0])
    ap.add_argument("--re", type=float, default=1.0, help="Reynolds number U L / nu (default 1)")
    ap.add_argument("--n", type=int, default=129, help="grid nodes per side (default 129)")
    ap.add_argument("--tol", type=float, default=1e-8, help="residual tolerance (default 1e-8)")
    ap.add_argument("--out", default="output/cavity_reference.npz", help="profiles and fields (.npz)")
    ap.add_argument("--study", type=int, nargs="+", metavar="N",
                    help="instead: grid-convergence study over these n (e.g. 65 129 257)")
    args = ap.parse_args(argv)
    if args.study:
        grid_study(args.re, args.study, args.tol)
        return 0
    t0 = time.time()
    sol = solve_cavity(re=args.re, n=args.n, tol=args.tol)
    s = _print_summary(sol, time.time() - t0)
    prof = centreline_profiles(sol)
    if os.path.dirname(args.out):
        os.makedirs(os.path.dirname(args.out), exist_ok=True)
    np.savez(args.out, re=sol["re"], n=sol["n"], residual=sol["residual"],
             y_profile=prof["y"], u_centreline=prof["u"], x_profile=prof["x"], v_centreline=prof["v"],
             vortex_centre=np.array([s["x_centre"], s["y_centre"]]), psi_centre=s["psi_centre"],
             u_min=s["u_min"], y_u_min=s["y_u_min"],
             x=sol["x"], y=sol["y"], psi=sol["psi"], omega=sol["omega"], u=sol["u"], v=sol["v"])
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
