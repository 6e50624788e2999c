# test_smoothed_profile: the kernel convolution of radial profiles (sph.smoothed_profile) against its normalisation and against kernel sums over particles laid out with the exact Sedov density.
"""Run as python3 python/tests/test_smoothed_profile.py (PYTHONPATH=python). Exits non-zero on
failure, 77 (skipped) without numpy/scipy.

Independent truths:
- a constant field convolved with a normalised kernel is the same constant (2D and 3D, at the centre,
  inside, and where the kernel crosses r = 0);
- a particle realisation of the exact Sedov density: a cubic (square) lattice of spacing dx mapped
  radially so that the mass within every radius is the exact solution's (rho0 = 1), its densities
  summed with the Wendland C2 kernel at constant h over a k-d tree (scipy), binned in 0.5 % of R as
  sph.compare_sedov bins a run. Its peak bin must be that of smoothed_sedov_peak to within one bin
  (the measure's resolution; the lattice's discreteness moves the particle peak by up to a bin) and
  its peak density within 2 %. Measured when written: 2D dx 0.005, h 0.0047: both -1.75 %, 0.849
  against 0.843 of the exact post-shock density; 3D dx 0.025, h 0.0276: -4.25 % against -3.75 %
  (one bin), 0.545 against 0.540.
"""
import sys

try:
    import numpy as np
    from scipy.spatial import cKDTree
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy/scipy are not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

from sph.kernels import wendland_c2
from sph.sedov import SedovSolution
from sph.smoothed_profile import convolve_radial, smoothed_sedov_peak

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


for dim in (2, 3):
    values = convolve_radial(lambda r: np.full_like(r, 2.5), [0.0, 0.01, 0.05, 0.3], 0.02, dim)
    check(np.all(np.abs(values / 2.5 - 1.0) < 1e-5), "%dD: a constant 2.5 convolves to itself: %s" % (dim, values))


def particle_peak(dim, dx, h, t=0.05):
    """(peak radius / R - 1, peak density / exact post-shock) of the radially mapped lattice."""
    sol = SedovSolution(dim, 5.0 / 3.0)
    R = sol.shock_radius(t)
    g = np.arange(-1.6 * R, 1.6 * R + 1e-12, dx)
    x = np.stack([a.ravel() for a in np.meshgrid(*([g] * dim), indexing="ij")], 1)
    r0 = np.linalg.norm(x, axis=1)
    keep = r0 < 1.5 * R
    x, r0 = x[keep], r0[keep]
    # the exact mass within r (rho0 = 1), and the lattice's within r0: map r0 -> r with equal mass
    rr = np.linspace(0.0, 1.5 * R, 30001)[1:]
    rho = np.asarray(sol.profiles(rr, t)[0], dtype=float)
    area = 2.0 * np.pi if dim == 2 else 4.0 * np.pi
    integrand = rho * rr ** (dim - 1)
    mass = area * np.concatenate([[0.0], np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(rr))])
    r1 = np.interp(area / dim * r0 ** dim, mass, rr)
    x1 = x * (r1 / np.maximum(r0, 1e-300))[:, None]
    tree = cKDTree(x1)
    near = np.where((r1 > 0.8 * R) & (r1 < 1.1 * R))[0]
    density = np.empty(len(near))
    for k, i in enumerate(near):
        d = np.linalg.norm(x1[tree.query_ball_point(x1[i], 2.0 * h)] - x1[i], axis=1)
        density[k] = dx ** dim * np.sum(wendland_c2(d, h, dim))
    width = 0.005 * R
    bins = (r1[near] / width).astype(int)
    labels = np.unique(bins)
    means = np.array([density[bins == b].mean() for b in labels])
    peak = int(np.argmax(means))
    smooth_r, smooth_rho = smoothed_sedov_peak(sol, t, 1.0, 1.0, h)
    rho2 = 4.0  # (gamma + 1) / (gamma - 1) rho0
    return ((labels[peak] + 0.5) * width / R - 1.0, means[peak] / rho2, smooth_r / R - 1.0, smooth_rho / rho2)


for dim, dx in ((2, 0.005), (3, 0.025)):
    h = 1.5 * dx * 0.4 ** (1.0 / dim)  # eta 1.5 at the density 2.5 rho0 of a smoothed shell
    part_r, part_rho, smooth_r, smooth_rho = particle_peak(dim, dx, h)
    print("%dD dx %.4g h %.4g: particles peak at %+.4f R (%.3f of exact), smoothed exact %+.4f R (%.3f)"
          % (dim, dx, h, part_r, part_rho, smooth_r, smooth_rho))
    check(abs(part_r - smooth_r) <= 0.005 + 1e-12, "%dD: peak radius of the particle sums within one bin of the convolution" % dim)
    check(abs(part_rho / smooth_rho - 1.0) < 0.02, "%dD: peak density of the particle sums within 2 %% of the convolution" % dim)
    check(smooth_r < -0.01, "%dD: at this h the smoothed peak lies behind R by more than 1 %% (the measure's bias)" % dim)

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("all passed")
