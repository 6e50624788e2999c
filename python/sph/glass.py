# sph.glass: builds a glass (relaxed, disordered, uniform-density) arrangement of equal-mass particles in a 2D or 3D box and writes it as an initial-condition file for `initial_conditions.builder: file`.
"""Glass initial arrangements: no lattice directions, uniform SPH density.

    python3 -m sph.glass OUT.hdf5 --min -0.5 -0.5 --max 0.5 0.5 --spacing 0.009615384615384616 \\
        [--boundary reflective|periodic] [--density 1] [--eta 1.5] [--seed 1] [--tile K]

Method. The particles start on the lattice of the given spacing, each moved by a Gaussian random
displacement of standard deviation 2 spacings per axis (seeded: the same arguments give the same
file bit for bit). The lattice's Bragg peaks are then damped by exp(-(2 pi 2)^2 / 2) = 1e-34, so
the start has no lattice directions left, and, unlike a Poisson (uniform random) arrangement, no
density fluctuations on long wavelengths (their power falls as k^2 towards k = 0), so only the
particle-scale noise is left to relax. A displacement within the particle's own cell is not
enough: from it the relaxation falls back towards the lattice (structure factor at the lattice
vectors 180-320 of a lattice's N = 1024 after 300 steps, 32^2; 1-2 from 2 spacings).
The relaxation moves every particle down the gradient of the SPH number density,

    dx_i = -kappa h^2 (sum_j grad_i W_ij) / (sum_j W_ij),

the particle-shifting step of Lind et al. (2012, J. Comput. Phys. 231:1499, eqs. 13-14; Xu, Stansby
& Laurence 2009) applied to a fluid at rest: a repulsive, damped (first-order, overdamped)
kernel-based force that is gradient descent on sum_ij W_ij, whose minimum is the uniform density.
It is the same idea as the repulsive ("anti-gravity") relaxation of GADGET/SWIFT glass files
(White 1994), with the kernel as the force, so the arrangement becomes uniform for the very density
estimate the solver uses (Wendland C2, Wendland 1995; h = eta dx). The step kappa h^2 starts at
`--kappa` and is halved whenever the density scatter grows. Neighbours: scipy's cKDTree over the
particles and their images: periodic copies (`--boundary periodic`) or mirror images about the box
faces (`--boundary reflective`, the solver's reflective walls, Libersky et al. 1993), so the density
is uniform up to the walls as the solver's mirror images see it; particles leaving are wrapped or
mirrored back.

Tiling. `--tile K` relaxes one tile of 1/K of the box per axis and replicates it K times per axis,
so the cost falls by K^d, at the price of a period of L/K (periodic) or 2L/K (reflective) in the
arrangement. A periodic tile is copied as it is; a reflective tile is mirrored in every other copy
along each axis, so across each seam a tile meets its own mirror image: the very images it was
relaxed against, and the box's outer faces stay walls. Either way there are no seams in the density.

File (SWIFT layout, read by `initial_conditions.builder: file`; positions in the scene's frame, no
Shift): /PartType0/Coordinates (N x 3, unused components 0), Masses (density x box volume / N),
Densities (the given density), SmoothingLengths (eta dx), ParticleIDs; /Header attributes BoxSize,
Dimension, NumPart_Total, and the glass's own record: GlassSeed, GlassIterations,
GlassDensityScatter (std/mean of the fixed-h density at the end), GlassMinSeparation (over dx).
"""
import argparse
import sys

import numpy as np

from sph.kernels import WENDLAND_C2_SUPPORT, wendland_c2_sigma

START_DISPLACEMENT = 2.0  # spacings: the start's Gaussian displacement per axis (module docstring)


def wendland_c2_f_and_dfdq(q, dim):
    """f(q) and df/dq of the Wendland C2 kernel (sph.kernels.wendland_c2 without sigma/h^d), 2D/3D."""
    t = np.clip(1.0 - 0.5 * q, 0.0, None)
    t3 = t * t * t
    return t3 * t * (2.0 * q + 1.0), -5.0 * q * t3  # d/dq (1-q/2)^4 (2q+1) = -5 q (1-q/2)^3


def images(x, lo, hi, reach, boundary):
    """The particles' images within `reach` of the box faces: periodic copies or mirror images.
    Returns (positions, index of the particle each image is of); faces are taken axis by axis, so
    edges and corners get their images too."""
    pos, src = [x], [np.arange(len(x))]
    for a in range(x.shape[1]):
        allpos, allsrc = np.concatenate(pos), np.concatenate(src)
        length = hi[a] - lo[a]
        for side in (lo[a], hi[a]):
            near = np.abs(allpos[:, a] - side) < reach
            img = allpos[near].copy()
            if boundary == "periodic":
                img[:, a] += length if side == lo[a] else -length
            else:
                img[:, a] = 2.0 * side - img[:, a]
            pos.append(img)
            src.append(allsrc[near])
    return np.concatenate(pos), np.concatenate(src)


def _tree(points):
    from scipy.spatial import cKDTree  # scipy only where a glass is built

    return cKDTree(points)


def density_and_gradient(x, lo, hi, h, boundary):
    """Fixed-h SPH number density n_i = sum_j W(|x_i - x_j|, h) (self included, images included)
    and its gradient sum_j grad_i W_ij, for every particle."""
    n, dim = x.shape
    support = WENDLAND_C2_SUPPORT * h
    allpos, _ = images(x, lo, hi, support, boundary)
    pairs = _tree(allpos).query_pairs(support, output_type="ndarray")
    pairs = pairs[(pairs[:, 0] < n) | (pairs[:, 1] < n)]
    i, j = pairs[:, 0], pairs[:, 1]
    dx = allpos[i] - allpos[j]
    r = np.sqrt(np.einsum("ij,ij->i", dx, dx))
    f, dfdq = wendland_c2_f_and_dfdq(r / h, dim)
    scale = wendland_c2_sigma(dim) / h**dim
    w = scale * f
    g = (scale * dfdq / h / np.maximum(r, 1e-300))[:, None] * dx  # grad_i W_ij
    dens = np.full(n, scale * 1.0)  # self term, f(0) = 1
    grad = np.zeros((n, dim))
    for a, b, sign in ((i, j, 1.0), (j, i, -1.0)):  # each pair counts for each real member
        real = a < n
        dens += np.bincount(a[real], weights=w[real], minlength=n)[:n]
        for c in range(dim):
            grad[:, c] += sign * np.bincount(a[real], weights=g[real, c], minlength=n)[:n]
    return dens, grad


def min_separation(x, lo, hi, boundary, reach):
    """Smallest distance between a particle and another particle or an image (under `reflective`
    its own mirror image too, at twice its wall distance: a neighbour the solver's ghosts give it)."""
    allpos, _ = images(x, lo, hi, reach, boundary)
    d, _ = _tree(allpos).query(x, k=2)  # the nearest is the particle itself
    return float(d[:, 1].min())


def displaced_lattice(lo, hi, spacing, rng, boundary, displacement=START_DISPLACEMENT):
    """The lattice of `spacing` (cell centres), each point moved by a Gaussian of standard deviation
    `displacement` spacings per axis, wrapped (periodic) or mirrored (reflective) into the box."""
    counts = [int(round((b - a) / spacing)) for a, b in zip(lo, hi)]
    if any(c < 1 for c in counts):
        raise ValueError(f"the box is shorter than one spacing ({spacing}) along an axis")
    steps = np.asarray([(b - a) / c for a, b, c in zip(lo, hi, counts)])
    grids = np.meshgrid(*[np.arange(c) for c in counts], indexing="ij")
    cells = np.stack([g.ravel() for g in grids], axis=1).astype(float)
    x = lo + (cells + 0.5 + displacement * rng.standard_normal(cells.shape)) * steps
    return fold_into_box(x, lo, hi, boundary), counts


def fold_into_box(x, lo, hi, boundary):
    """Positions outside [lo, hi) wrapped (periodic) or mirrored about the face crossed (reflective,
    repeatedly, so any distance folds back)."""
    if boundary == "periodic":
        return lo + np.mod(x - lo, hi - lo)
    period = 2 * (hi - lo)
    y = np.mod(x - lo, period)
    y = np.where(y >= hi - lo, period - y, y)
    return np.minimum(lo + y, np.nextafter(hi, lo))


def relax(x, lo, hi, h, boundary, iterations, kappa, tolerance, log=None):
    """Particle shifting (module docstring) until the density scatter is below `tolerance` or
    `iterations` steps are taken. Returns (x, steps taken, final scatter)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    dens, grad = density_and_gradient(x, lo, hi, h, boundary)
    scatter = float(np.std(dens) / np.mean(dens))
    step = kappa * h * h
    for it in range(1, iterations + 1):
        if scatter < tolerance:
            return x, it - 1, scatter
        trial = x - step * grad / dens[:, None]
        trial = fold_into_box(trial, lo, hi, boundary)
        tdens, tgrad = density_and_gradient(trial, lo, hi, h, boundary)
        tscatter = float(np.std(tdens) / np.mean(tdens))
        if tscatter > scatter:  # overshoot: take a smaller step from the same state
            step *= 0.5
            continue
        x, dens, grad, scatter = trial, tdens, tgrad, tscatter
        if log and it % 50 == 0:
            log(f"  step {it}: density scatter {scatter:.3e}, kappa {step / (h * h):.3g}")
    return x, iterations, scatter


def make_glass(lo, hi, spacing, boundary="reflective", eta=1.5, seed=1, iterations=500, kappa=0.3,
               tolerance=1e-4, tile=1, log=None):
    """The glass of the module docstring: returns (positions N x d, h used, steps, final scatter)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if boundary not in ("periodic", "reflective"):
        raise ValueError(f"boundary must be periodic or reflective, got {boundary!r}")
    if tile < 1:
        raise ValueError("tile must be >= 1")
    tile_hi = lo + (hi - lo) / tile
    rng = np.random.default_rng(seed)
    x, counts = displaced_lattice(lo, tile_hi, spacing, rng, boundary)
    dx = float(np.prod((tile_hi - lo) / counts)) ** (1.0 / len(lo))
    h = eta * dx
    if np.any(tile_hi - lo < 2 * WENDLAND_C2_SUPPORT * h):
        raise ValueError("the (tile) box must be at least two kernel supports (4 eta dx) long per axis")
    x, steps, scatter = relax(x, lo, tile_hi, h, boundary, iterations, kappa, tolerance, log)
    if tile > 1:
        offsets = np.stack([g.ravel() for g in np.meshgrid(*[np.arange(tile)] * len(lo), indexing="ij")], 1)
        width = tile_hi - lo
        copies = []
        for o in offsets:
            y = x.copy()
            if boundary == "reflective":  # odd copies mirrored: each seam joins mirror images
                odd = o % 2 == 1
                y[:, odd] = (lo + tile_hi - y)[:, odd]
            copies.append(y + o * width)
        x = np.concatenate(copies)
    return x, h, steps, scatter


def write_glass(path, x, lo, hi, density, h, record):
    """The SWIFT-layout initial-condition file of the module docstring."""
    import h5py

    n, dim = x.shape
    coords = np.zeros((n, 3))
    coords[:, :dim] = x
    mass = density * float(np.prod(np.asarray(hi) - np.asarray(lo))) / n
    with h5py.File(path, "w") as f:
        hdr = f.create_group("Header")
        box = np.ones(3)
        box[:dim] = np.asarray(hi) - np.asarray(lo)
        hdr.attrs["BoxSize"] = box
        hdr.attrs["Dimension"] = np.array([dim], dtype=np.int32)
        hdr.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        for key, value in record.items():
            hdr.attrs[key] = value
        g = f.create_group("PartType0")
        g.create_dataset("Coordinates", data=coords)
        g.create_dataset("Masses", data=np.full(n, mass))
        g.create_dataset("Densities", data=np.full(n, float(density)))
        g.create_dataset("SmoothingLengths", data=np.full(n, float(h)))
        g.create_dataset("ParticleIDs", data=np.arange(n, dtype=np.int64))


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m sph.glass", description=__doc__.split("\n")[0])
    p.add_argument("output", help="HDF5 file to write")
    p.add_argument("--min", type=float, nargs="+", required=True, help="box lower corner (2 or 3 numbers)")
    p.add_argument("--max", type=float, nargs="+", required=True, help="box upper corner")
    p.add_argument("--spacing", type=float, required=True, help="mean particle spacing (the lattice's)")
    p.add_argument("--density", type=float, default=1.0, help="mass density: mass = density V / N (1)")
    p.add_argument("--boundary", choices=["reflective", "periodic"], default="reflective")
    p.add_argument("--eta", type=float, default=1.5, help="h = eta dx of the relaxation kernel (1.5)")
    p.add_argument("--seed", type=int, default=1, help="random seed of the start (1)")
    p.add_argument("--iterations", type=int, default=500, help="most relaxation steps (500)")
    p.add_argument("--kappa", type=float, default=0.3, help="first step, in units of h^2 (0.3)")
    p.add_argument("--tolerance", type=float, default=1e-4, help="stop at this density scatter (1e-4)")
    p.add_argument("--tile", type=int, default=1, help="relax 1/K of the box per axis and replicate it (reflective: mirrored)")
    a = p.parse_args(argv)
    if len(a.min) != len(a.max) or len(a.min) not in (2, 3):
        p.error("--min and --max need 2 or 3 numbers each, as many of one as of the other")
    if any(l >= u for l, u in zip(a.min, a.max)) or a.spacing <= 0 or a.density <= 0 or a.eta <= 0:
        p.error("need min < max on every axis and positive spacing, density and eta")
    try:
        x, h, steps, scatter = make_glass(a.min, a.max, a.spacing, a.boundary, a.eta, a.seed, a.iterations,
                                          a.kappa, a.tolerance, a.tile, log=lambda s: print(s, flush=True))
    except ValueError as e:
        p.error(str(e))
    lo, hi = np.asarray(a.min), np.asarray(a.max)
    dx = (float(np.prod(hi - lo)) / len(x)) ** (1.0 / len(lo))
    sep = min_separation(x, lo, hi, a.boundary, 2 * dx) / dx
    record = {"GlassSeed": a.seed, "GlassIterations": steps, "GlassDensityScatter": scatter,
              "GlassMinSeparation": sep, "GlassBoundary": a.boundary, "GlassTile": a.tile}
    write_glass(a.output, x, lo, hi, a.density, a.eta * dx, record)
    print(f"{a.output}: {len(x)} particles, {steps} steps, fixed-h density scatter {scatter:.2e}, "
          f"closest pair {sep:.3f} dx")
    return 0


if __name__ == "__main__":
    sys.exit(main())
