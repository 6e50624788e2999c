"""Tests of sph.stokes_sphere_reference, the 3D finite-element Stokes reference of the sinking sphere.

(1) Taylor-Hood on the eighth with its symmetry conditions against an exact solution of the same
    symmetry: phi = C(x) C(y) C(z), C(s) = cos^4(pi s) (coordinates from the cube's centre, walls at
    1/2), u = curl curl (phi e_z) = (phi_xz, phi_yz, -phi_xx - phi_yy) (divergence-free, zero on the
    walls, u_x odd in x and z, u_y odd in y and z, u_z even), p = sin(pi z) cos(pi x) cos(pi y) (odd in
    z), f = -lap(u) + grad(p) by sympy. The exact solution has a non-zero u_z on the mid-plane and
    non-zero tangential velocities on the mirror planes, so only the right natural conditions there
    let the error converge: the L2 velocity error must fall at order >= 2.5 (P2: 3).
(2) The sphere (force scaled to the exact total): the mean sinking speed is converged (6^3 and 8^3
    cells within 1 %), the sphere sinks (mean v_z < 0) and more slowly than the unbounded
    Hadamard-Rybczynski speed 4/15 drho g R^2 / mu.
(3) velocity_in_box mirrors the eighth's field with the parities of the set-up.
Exits 77 (skipped) without scikit-fem or sympy.
"""
import sys

import numpy as np

try:
    import skfem  # noqa: F401
    import sympy
except ImportError:
    print("skipped: scikit-fem or sympy is not installed (pip install scikit-fem sympy)")
    sys.exit(77)

from sph import stokes_sphere_reference as ssr


def manufactured():
    X, Y, Z = sympy.symbols("x y z")
    phi = sympy.cos(sympy.pi * X) ** 4 * sympy.cos(sympy.pi * Y) ** 4 * sympy.cos(sympy.pi * Z) ** 4
    vel = [sympy.diff(phi, X, Z), sympy.diff(phi, Y, Z), -sympy.diff(phi, X, 2) - sympy.diff(phi, Y, 2)]
    p = sympy.sin(sympy.pi * Z) * sympy.cos(sympy.pi * X) * sympy.cos(sympy.pi * Y)
    coords = (X, Y, Z)
    assert sympy.simplify(sum(sympy.diff(vel[a], coords[a]) for a in range(3))) == 0
    force = [-sum(sympy.diff(vel[a], c, 2) for c in coords) + sympy.diff(p, coords[a]) for a in range(3)]
    f = [sympy.lambdify(coords, e, "numpy") for e in force]
    v = [sympy.lambdify(coords, e, "numpy") for e in vel]
    return (lambda x: np.array([fa(x[0], x[1], x[2]) for fa in f]),
            lambda x: np.array([va(x[0], x[1], x[2]) * np.ones_like(x[0]) for va in v]))


def test_manufactured_solution():
    force, exact = manufactured()
    errors = []
    for cells in (2, 4, 8):
        mesh = ssr.eighth_mesh(cells, 0, 0.0)
        basis_u, u, _, _ = ssr.solve_taylor_hood(mesh, force)
        field = basis_u.interpolate(u).value
        e = exact(basis_u.global_coordinates().value)
        errors.append(float(np.sqrt((((field - e) ** 2).sum(axis=0) * basis_u.dx).sum())))
    orders = [np.log2(errors[k] / errors[k + 1]) for k in range(2)]
    print("manufactured solution: L2 velocity errors", ", ".join(f"{e:.3e}" for e in errors),
          "orders", ", ".join(f"{o:.2f}" for o in orders))
    assert orders[-1] >= 2.5, orders
    assert orders[0] >= 2.0, orders


def test_sphere_converged_and_slower_than_unbounded():
    radius = 0.15
    means = []
    for cells in (6, 8):
        mesh = ssr.eighth_mesh(cells, 1, radius)
        basis_u, u, _, _ = ssr.solve_taylor_hood(mesh, ssr.exact_total_sphere_force(radius))
        mean_uz, volume, _, _ = ssr.sphere_measures(basis_u, u, radius)
        means.append(mean_uz / radius**2)
        assert abs(volume / (np.pi / 6 * radius**3) - 1) < 0.02, volume
    print("sphere mean v_z / (drho g R^2 / mu):", ", ".join(f"{m:.5f}" for m in means))
    assert abs(means[1] - means[0]) <= 0.01 * abs(means[1]), means
    assert -ssr.HADAMARD_RYBCZYNSKI_EQUAL < means[1] < 0.0, means
    # the mirrored field: the symmetric points see the parities
    offsets = np.array([[0.1, -0.1, 0.1, 0.1], [0.05, 0.05, -0.05, 0.05], [0.2, 0.2, 0.2, -0.2]])
    vel = ssr.velocity_in_box(basis_u, u, offsets)
    assert np.allclose(vel[:, 1], [-vel[0, 0], vel[1, 0], vel[2, 0]])
    assert np.allclose(vel[:, 2], [vel[0, 0], -vel[1, 0], vel[2, 0]])
    assert np.allclose(vel[:, 3], [-vel[0, 0], -vel[1, 0], vel[2, 0]])


if __name__ == "__main__":
    test_manufactured_solution()
    test_sphere_converged_and_slower_than_unbounded()
    print("ok")
