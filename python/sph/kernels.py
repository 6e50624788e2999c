# sph.kernels: the SPH kernels the figures need (Wendland C2), written to be the same function as the C++ one (include/sph/kernels/Kernels.hpp); python/tests/test_kernel_density.py checks it against the solver.
"""SPH smoothing kernels, as the C++ solver defines them.

Same conventions as include/sph/kernels/Kernels.hpp (q = r/h, support 2h):
    W(r, h) = sigma(dim) / h^dim * f(q, dim),   W = 0 for q >= 2.

Only the kernels a plot uses are here (plot_cavity interpolates with the Wendland C2 kernel). Do not
add a kernel without adding it to python/tests/test_kernel_density.py, which recomputes the solver's
summation density from its snapshots with these functions and demands agreement to 1e-12.
"""
import numpy as np

WENDLAND_C2_SUPPORT = 2.0


def wendland_c2_sigma(dim):
    """Normalisation of the Wendland C2 kernel: 5/8, 7/(4 pi), 21/(16 pi) in 1, 2, 3D."""
    try:
        return {1: 5.0 / 8.0, 2: 7.0 / (4.0 * np.pi), 3: 21.0 / (16.0 * np.pi)}[int(dim)]
    except KeyError:
        raise ValueError(f"kernel dimension must be 1, 2 or 3, got {dim}") from None


def wendland_c2(r, h, dim=2):
    """Wendland C2 kernel W(r, h) (Wendland 1995; SPH form of Dehnen & Aly 2012, support 2h):
    f = (1 - q/2)^4 (2q + 1) in 2D/3D, (1 - q/2)^3 (1.5q + 1) in 1D. r and h broadcast."""
    r, h = np.asarray(r, dtype=float), np.asarray(h, dtype=float)
    sigma = wendland_c2_sigma(dim)
    q = r / h
    t = 1.0 - 0.5 * q
    t2 = t * t
    f = t2 * t * (1.5 * q + 1.0) if dim == 1 else t2 * t2 * (2.0 * q + 1.0)
    hd = h if dim == 1 else h * h if dim == 2 else h * h * h  # as the C++ hPowDim: no pow
    return np.where(q < WENDLAND_C2_SUPPORT, sigma / hd * f, 0.0)


KERNELS = {"wendland_c2": wendland_c2}


def kernel(name):
    """The W(r, h, dim) function of the kernel the solver calls `name` (a snapshot's Header Kernel)."""
    if name not in KERNELS:
        raise ValueError(f"no Python version of kernel {name!r} (have: {', '.join(KERNELS)})")
    return KERNELS[name]
