# test_cavity_reference: plain-assert checks of sph.cavity_reference (boundary conditions, convergence, Stokes-limit symmetry, grid convergence).
"""Run as python3 python/tests/test_cavity_reference.py (with the package installed, or PYTHONPATH=python).
Exits non-zero (AssertionError) on the first failure, 77 (skipped) without numpy. No pytest needed; about 5 s."""
try:
    import numpy as np
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy is not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

from sph import cavity_reference as cr


def discrete_residuals(sol):
    """Residuals of the discrete equations, computed here independently of the module:
    (max |lap psi + omega|, max |lap omega - Re (u omega_x + v omega_y)| h^2, max |omega_w - Thom|),
    each divided by max |omega|."""
    psi, om, re = sol["psi"], sol["omega"], sol["re"]
    h = sol["x"][1] - sol["x"][0]

    def lap(f):
        return (f[1:-1, 2:] + f[1:-1, :-2] + f[2:, 1:-1] + f[:-2, 1:-1] - 4.0 * f[1:-1, 1:-1]) / h ** 2

    u = (psi[2:, 1:-1] - psi[:-2, 1:-1]) / (2.0 * h)
    v = -(psi[1:-1, 2:] - psi[1:-1, :-2]) / (2.0 * h)
    adv = u * (om[1:-1, 2:] - om[1:-1, :-2]) / (2.0 * h) + v * (om[2:, 1:-1] - om[:-2, 1:-1]) / (2.0 * h)
    thom = [np.abs(om[-1, 1:-1] - (-2.0 * psi[-2, 1:-1] / h ** 2 - 2.0 / h)).max(),
            np.abs(om[0, 1:-1] + 2.0 * psi[1, 1:-1] / h ** 2).max(),
            np.abs(om[1:-1, 0] + 2.0 * psi[1:-1, 1] / h ** 2).max(),
            np.abs(om[1:-1, -1] + 2.0 * psi[1:-1, -2] / h ** 2).max()]
    scale = np.abs(om).max()
    return (np.abs(lap(psi) + om[1:-1, 1:-1]).max() / scale,
            np.abs(lap(om) - re * adv).max() * h * h / scale, max(thom) / scale)


def asymmetry(sol):
    """max |psi(x, y) - psi(1 - x, y)|."""
    return float(np.abs(sol["psi"] - sol["psi"][:, ::-1]).max())


def test_walls_and_velocities(sol):
    psi, u, v = sol["psi"], sol["u"], sol["v"]
    for edge in (psi[0, :], psi[-1, :], psi[:, 0], psi[:, -1]):
        assert np.abs(edge).max() == 0.0, "psi must vanish on every wall"
    assert np.all(u[-1, :] == 1.0), "lid velocity"
    assert np.abs(u[0, :]).max() == 0.0 and np.abs(u[1:-1, 0]).max() == 0.0 and np.abs(u[1:-1, -1]).max() == 0.0
    assert np.abs(v[0, :]).max() == 0.0 and np.abs(v[-1, :]).max() == 0.0
    assert np.abs(v[:, 0]).max() == 0.0 and np.abs(v[:, -1]).max() == 0.0
    # the central-difference velocities of a stream function are discretely divergence-free
    h = sol["x"][1] - sol["x"][0]
    div = (u[2:-2, 3:-1] - u[2:-2, 1:-3]) / (2 * h) + (v[3:-1, 2:-2] - v[1:-3, 2:-2]) / (2 * h)
    assert np.abs(div).max() < 1e-9 * np.abs(u).max() / h, np.abs(div).max()
    # a clockwise primary vortex (psi < 0) with weak counter-rotating (psi > 0) Moffatt eddies
    # in the two lower corners
    j, i = np.unravel_index(int(np.argmax(psi)), psi.shape)
    assert psi.min() < 0.0 < psi.max() < 1e-4 * -psi.min(), (psi.min(), psi.max())
    assert sol["y"][j] < 0.1 and min(sol["x"][i], 1.0 - sol["x"][i]) < 0.1, (sol["x"][i], sol["y"][j])
    prof = cr.centreline_profiles(sol)
    assert prof["u"].min() < 0.0 and prof["u"][-1] == 1.0 and prof["v"][0] == 0.0 and prof["v"][-1] == 0.0


def test_converged(sol, tol):
    assert sol["residual"] < tol, sol["residual"]
    rp, ro, rb = discrete_residuals(sol)
    assert max(rp, ro, rb) < tol, (rp, ro, rb)
    # tightening the tolerance 100-fold changes the solution only at the level of the tolerance
    tight = cr.solve_cavity(re=sol["re"], n=sol["n"], tol=tol / 100.0)
    change = np.abs(tight["psi"] - sol["psi"]).max() / np.abs(tight["psi"]).max()
    assert change < 100.0 * tol, change


def test_quadratic_refinement():
    g = np.linspace(0.0, 1.0, 41)
    gx, gy = np.meshgrid(g, g)
    f = 2.0 * (gx - 0.4132) ** 2 + 0.5 * (gx - 0.4132) * (gy - 0.7719) + 3.0 * (gy - 0.7719) ** 2 - 0.1
    j, i = np.unravel_index(np.argmin(f), f.shape)
    x, y, val = cr.quadratic_extremum(g, g, f, i, j)
    assert abs(x - 0.4132) < 1e-12 and abs(y - 0.7719) < 1e-12 and abs(val + 0.1) < 1e-12, (x, y, val)
    s, fm = cr.profile_minimum(g, (g - 0.3377) ** 2 - 0.2)
    assert abs(s - 0.3377) < 1e-12 and abs(fm + 0.2) < 1e-12


def test_velocity_at(sol):
    """Bilinear interpolation: exact at the nodes, and between nodes exact for a bilinear field."""
    x, y = sol["x"], sol["y"]
    u, v = cr.velocity_at(sol, x[7] + 0.0 * y[:5], y[:5])
    assert np.allclose(u, sol["u"][:5, 7]) and np.allclose(v, sol["v"][:5, 7])
    gx, gy = np.meshgrid(x, y)
    fake = dict(x=x, y=y, u=1.0 + 2.0 * gx - 3.0 * gy + 4.0 * gx * gy, v=-gx)
    px, py = np.array([0.1234, 0.5, 0.987]), np.array([0.4321, 0.05, 0.999])
    fu, fv = cr.velocity_at(fake, px, py)
    assert np.allclose(fu, 1.0 + 2.0 * px - 3.0 * py + 4.0 * px * py, atol=1e-12) and np.allclose(fv, -px)


def main():
    tol = 1e-8
    test_quadratic_refinement()
    sol65 = cr.solve_cavity(re=1.0, n=65, tol=tol)
    test_walls_and_velocities(sol65)
    test_velocity_at(sol65)
    test_converged(sol65, tol)
    print(f"n = 65, Re = 1: walls, velocities and convergence ok (residual {sol65['residual']:.2e})")

    # Stokes limit: the flow is symmetric about x = 1/2; the asymmetry is first order in Re
    stokes = cr.solve_cavity(re=1e-3, n=65, tol=tol)
    a_stokes, a_one = asymmetry(stokes), asymmetry(sol65)
    assert a_stokes < 1e-6, a_stokes
    assert a_one > 1e-4, "advection terms must break the symmetry at Re = 1"
    assert abs(a_one / a_stokes / 1e3 - 1.0) < 0.05, (a_one, a_stokes)
    xs, ys, _ = cr.vortex_centre(stokes)
    assert abs(xs - 0.5) < 1e-5, xs
    print(f"Stokes symmetry ok: max |psi(x,y) - psi(1-x,y)| = {a_stokes:.2e} at Re = 1e-3, {a_one:.2e} at Re = 1")

    sol129 = cr.solve_cavity(re=1.0, n=129, tol=tol)
    c65, c129 = np.array(cr.vortex_centre(sol65)[:2]), np.array(cr.vortex_centre(sol129)[:2])
    shift = float(np.hypot(*(c129 - c65)))
    assert shift < 0.01, shift
    psi65, psi129 = cr.vortex_centre(sol65)[2], cr.vortex_centre(sol129)[2]
    assert abs(psi129 - psi65) < 1e-3 * abs(psi129), (psi65, psi129)
    print(f"grid convergence ok: vortex centre moves {shift:.2e} L between n = 65 and n = 129")
    print("test_cavity_reference: all tests passed")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
