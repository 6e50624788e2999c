# sph.smoothed_profile: a radial profile (2D or 3D) convolved with an SPH kernel, and where the peak of the smoothed Sedov density lies: the bias of the peak-density shock-radius measure at a given h.
"""What a kernel estimate of a radially symmetric field shows, computed from the field itself.

An SPH density is sum_j m_j W(x - x_j, h): in the continuum limit the convolution of the true density
with the kernel. For a field f(r) with radial symmetry about the origin the convolution is again
radial, and reduces to a one-dimensional integral over r':

- 3D: (W * f)(r) = 2 pi / r  int r' f(r') K(r, r') dr',  K(r, r') = int_{|r-r'|}^{r+r'} W(s) s ds
  (the kernel integrated over the sphere of radius r' about the origin, at distance r from its centre);
- 2D: (W * f)(r) = int r' f(r') int_0^{2 pi} W(sqrt(r^2 + r'^2 - 2 r r' cos phi)) dphi dr'.

Both are evaluated by quadrature on fine grids (the 3D one is exact in the angles). The use here is
the Sedov blast: the exact density jumps to (gamma+1)/(gamma-1) rho0 at the shock and falls to half
of that within a few per cent of R behind it, so its convolution with a kernel of support 2h peaks
behind R by a fraction of h. sph.compare_sedov reports that offset next to the measured radius, so a
run's radius error can be read against what a perfect solution would show at the same h.
"""
import numpy as np

from sph.kernels import kernel as kernel_function


def convolve_radial(f, r_eval, h, dim, kernel="wendland_c2", r_max=None, samples=4000):
    """(W * f)(r) at the radii r_eval for the radial field f (a function of an array of r >= 0),
    kernel `kernel` (sph.kernels name, support 2h) of smoothing length h, in dim = 2 or 3."""
    W = kernel_function(kernel)
    r_eval = np.atleast_1d(np.asarray(r_eval, dtype=float))
    support = 2.0 * h
    r_max = float(np.max(r_eval)) + support if r_max is None else r_max
    out = np.empty_like(r_eval)
    if dim == 3:
        s = np.linspace(0.0, support, 4001)
        ws = W(s, h, 3) * s
        cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (ws[1:] + ws[:-1]) * (s[1] - s[0]))])

        def shell(a, b):  # int_a^b W(s) s ds, a <= b, clipped to the support
            return np.interp(np.minimum(b, support), s, cumulative) - np.interp(np.minimum(a, support), s, cumulative)

        for k, r in enumerate(r_eval):
            lo, hi = max(0.0, r - support), r + support
            rp = np.linspace(lo, hi, samples + 1)[1:]
            dr = rp[1] - rp[0] if len(rp) > 1 else hi - lo
            if r <= 0.0:  # the centre: (W * f)(0) = int 4 pi r'^2 W(r') f(r') dr'
                out[k] = float(np.sum(4.0 * np.pi * rp * rp * W(rp, h, 3) * f(rp)) * dr)
            else:
                out[k] = float(2.0 * np.pi / r * np.sum(rp * f(rp) * shell(np.abs(r - rp), r + rp)) * dr)
        return out
    if dim == 2:
        phi = (np.arange(720) + 0.5) * (2.0 * np.pi / 720)
        cosphi = np.cos(phi)
        dphi = 2.0 * np.pi / 720
        for k, r in enumerate(r_eval):
            lo, hi = max(0.0, r - support), r + support
            rp = np.linspace(lo, hi, samples + 1)[1:]
            dr = rp[1] - rp[0] if len(rp) > 1 else hi - lo
            dist = np.sqrt(np.maximum(r * r + rp[:, None] ** 2 - 2.0 * r * rp[:, None] * cosphi[None, :], 0.0))
            ring = np.sum(W(dist, h, 2), axis=1) * dphi
            out[k] = float(np.sum(rp * f(rp) * ring) * dr)
        return out
    raise ValueError("convolve_radial: dim must be 2 or 3, got %r" % (dim,))


def smoothed_sedov_peak(sol, t, energy, rho0, h, kernel="wendland_c2", bin_fraction=0.005):
    """Where the exact Sedov density smoothed by the kernel at h peaks, on the bin centres that
    sph.compare_sedov's radius measure uses (width bin_fraction R): (radius, peak density)."""
    R = sol.shock_radius(t, energy, rho0)
    width = bin_fraction * R

    # the exact profile tabulated once behind the shock (sph.sedov bisects per radius), rho0 ahead of it
    table_r = R * (1.0 - np.geomspace(1.0, 1e-7, 6000))
    table_rho = np.asarray(sol.profiles(table_r, t, energy, rho0)[0], dtype=float)

    def density(r):
        return np.where(r < R, np.interp(r, table_r, table_rho), rho0)

    first = max(0, int((R - 4.0 * h) / width))
    centres = (np.arange(first, int(np.ceil((R + 2.0 * h) / width)) + 1) + 0.5) * width
    values = convolve_radial(density, centres, h, sol.dim, kernel)
    k = int(np.argmax(values))
    return float(centres[k]), float(values[k])
