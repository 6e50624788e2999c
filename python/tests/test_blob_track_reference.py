"""Tests of sph.blob_track_reference, the quasi-steady finite-element track of the sinking blob.

(1) The track integral against closed forms: with a constant sinking speed U the time to sink from y0 to
    y is (y0 - y) / U, and with U = a + b y it is ln((a + b y0) / (a + b y)) / b; the spline of 1/U
    through 12 heights must give both within 1e-4.
(2) The circle mean of a field known in closed form: a uniform field gives itself, and u = (0, -x^2) on
    the circle of radius r at the origin gives the area mean -r^2 / 4 (int x^2 dA = pi r^4 / 4) within 1 %.
(3) The FE sinking speed at the start is positive, below the FE field's largest speed, and converged:
    4 and 5 uniform refinements within 1 %.
Exits 77 (skipped) without scikit-fem.
"""
import sys
import types

import numpy as np

try:
    import skfem  # noqa: F401
except ImportError:
    print("skipped: scikit-fem is not installed (pip install scikit-fem)")
    sys.exit(77)

from sph import blob_track_reference as bt
from sph import stokes_reference as sr

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


# (1) the track integral
heights = np.linspace(7e-4, 1.875e-4, 12)
query = np.array([6e-4, 4e-4, 2.25e-4])
constant = bt.track_times(heights, np.full(12, 3e-9), query)
check(np.allclose(constant, (7e-4 - query) / 3e-9, rtol=1e-4), f"constant speed: {constant}")
a, b = 1e-9, 4e-6
linear = bt.track_times(heights, a + b * heights, query)
exact = np.log((a + b * 7e-4) / (a + b * query)) / b
check(np.allclose(linear, exact, rtol=1e-4), f"linear speed: {linear} against {exact}")


# (2) the circle mean, through a stand-in for the FE velocity evaluation
class FakeField:
    def __init__(self, fn):
        self.fn = fn


original = sr.velocity_at
try:
    sr.velocity_at = lambda basis, u, points: u.fn(points)
    uniform = bt.mean_velocity_in_circle(None, FakeField(lambda p: (np.full(p.shape[1], 2.0), np.full(p.shape[1], -3.0))),
                                         (0.3, 0.4), 0.1)
    check(np.allclose(uniform, (2.0, -3.0)), f"uniform field mean {uniform}")
    quadratic = bt.mean_velocity_in_circle(None, FakeField(lambda p: (np.zeros(p.shape[1]), -p[0] ** 2)), (0.0, 0.0), 0.2)
    check(abs(quadratic[1] / (-0.2**2 / 4) - 1) < 0.01, f"u = (0, -x^2): mean {quadratic[1]:.6g} against {-0.2**2 / 4:.6g}")
finally:
    sr.velocity_at = original

# (3) the FE sinking speed at the start
args = types.SimpleNamespace(length=1e-3, radius=1.5e-4, centre=[5e-4, 7e-4], drho=500.0, g=9.81, viscosity=5e3,
                             refine=4, edge_refine=3)
coarse = bt.sinking_speed(7e-4, args)
args.refine = 5
fine = bt.sinking_speed(7e-4, args)
mesh = sr.circle_mesh(5, 3, (0.5, 0.7), 0.15)
basis_u, u, _, _ = sr.solve_taylor_hood(mesh, sr.blob_force((0.5, 0.7), 0.15))
largest = sr.largest_speed_taylor_hood(basis_u, u) * 500.0 * 9.81 * 1e-6 / 5e3
check(0.0 < fine < largest, f"sinking speed {fine:.5e} m/s, positive and below the largest speed {largest:.5e}")
check(abs(coarse / fine - 1) < 0.01, f"refine 4 against 5: {coarse:.5e} / {fine:.5e}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("all checks passed")
