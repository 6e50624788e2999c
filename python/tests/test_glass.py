# test_glass: sph.glass makes arrangements whose density, measured by the solver itself, is uniform, with no close pairs and no lattice directions, reproducibly, in 2D and 3D, periodic and between reflective walls.
"""usage: python3 python/tests/test_glass.py [SPH_EXECUTABLE]     (default: build/sph)

For each case (2D periodic 32^2, 2D reflective 32^2, both tiled 2 x 2, 3D periodic 10^3, unit box) it builds the
glass with sph.glass, loads it into the solver (`initial_conditions.builder: file`, Wendland C2,
variable h eta 1.5, summation density: the Sedov scenes' density) and reads the solver's density of
the t = 0 snapshot. That is the independent measure: another code (C++), another smoothing length
rule (variable h, iterated) than the tool's fixed-h relaxation, and, between walls, the solver's own
mirror images. Checks:
  - the solver's density scatter (std/mean) of the glass is below 0.5 % and below 1/20 of a Poisson
    (uniform random) arrangement's of the same N measured the same way. 0.5 % is a tenth of the
    Sedov target (scatter <= 5 % behind the shock), so the arrangement's own noise cannot use up the
    target; a Poisson arrangement has about 10-20 % (a kernel sum over ~20-100 neighbours);
  - the mean density is within 1 % of the nominal one (mass = rho V / N);
  - no two particles closer than 0.5 dx, half the mean spacing (a lattice: 1 dx; a Poisson
    arrangement has pairs at ~0.01-0.1 dx); a particle's own mirror image at a wall counts, as the
    solver's ghosts give it one;
  - no lattice imprint: the structure factor S(k) = |sum_k exp(i k.x)|^2 / N at the start lattice's
    reciprocal vectors (2 pi / dx along an axis and along a diagonal) is below N/20 (a lattice: N; a
    random arrangement: 1 on average; measured 0.7-4 in the open, 9 with the walls, whose mirror
    images order the first rows into layers, and 9 tiled 2 x 2, where the 4 tiles add in phase;
    relaxed from a start displaced only within each lattice cell it is 180-320 of 1024: it fails);
  - the same seed gives the same file bit for bit, another seed another arrangement;
  - a glass tiled 2 x 2 (`--tile 2`: periodic copies, or mirrored copies between reflective walls)
    meets the same bounds (no seams).
Exit status: 0 passed, 1 failed, 77 skipped (numpy, scipy or h5py missing).
"""
import os
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
    import scipy.spatial  # noqa: F401  (sph.glass needs it)
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy, scipy or h5py is not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "python"))
from sph import glass  # noqa: E402

SCENE = """scene: glass_density
dimension: {dim}
units: {{length: m, mass: kg, time: s}}
domain: {{min: {lo}, max: {hi}, {walls}: {flags}}}
materials:
  - name: gas
    eos: {{type: ideal_gas, gamma: 1.6666666666666667}}
initial_conditions: {{builder: file, file: ic.hdf5, material: gas, internal_energy: 1.0, allow_overlap: true}}
kernel: wendland_c2
smoothing_length: {{mode: variable, eta: 1.5}}
physics: {{summation_density: {{}}, equation_of_state: {{}}}}
time: {{mode: fixed, dt: 1.0e-9, end: 1.0e-9}}
output: {{every_time: 0}}
"""


def solver_density(sph, work, x, boundary, name):
    """The solver's t = 0 density of the arrangement x in the unit box (written by sph.glass)."""
    dim = x.shape[1]
    lo, hi = np.zeros(dim), np.ones(dim)
    glass.write_glass(os.path.join(work, "ic.hdf5"), x, lo, hi, 1.0, 1.5 / round(len(x) ** (1 / dim)), {})
    scene = os.path.join(work, "scene.yaml")
    with open(scene, "w") as f:
        f.write(SCENE.format(dim=dim, lo=[0.0] * dim, hi=[1.0] * dim, flags="[" + ", ".join(["true"] * dim) + "]",
                             walls="periodic" if boundary == "periodic" else "reflective"))
    out = os.path.join(work, "out_" + name)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run([sph, scene, "--output", out, "--quiet"], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"the solver failed on {name} ({proc.returncode}):\n{proc.stdout}")
    with h5py.File(os.path.join(out, "snapshot_0000.h5"), "r") as f:
        return np.asarray(f["PartType0/Densities"])


def structure_factor(x, k):
    phase = x @ k
    return float(np.abs(np.exp(1j * phase).sum()) ** 2 / len(x))


def check_case(sph, work, dim, n, boundary, iterations, failures, tile=1):
    name = f"{dim}D {boundary} {n}^{dim}" + (f" tiled {tile}x" if tile > 1 else "")
    lo, hi, dx = np.zeros(dim), np.ones(dim), 1.0 / n
    x, h, steps, scatter = glass.make_glass(lo, hi, dx, boundary, seed=3, iterations=iterations, tile=tile)
    rho = solver_density(sph, work, x, boundary, f"glass{dim}{boundary}{tile}")
    poisson = np.random.default_rng(5).uniform(size=x.shape)
    rho_p = solver_density(sph, work, poisson, boundary, f"poisson{dim}{boundary}{tile}")
    s_glass, s_poisson = np.std(rho) / np.mean(rho), np.std(rho_p) / np.mean(rho_p)
    sep = glass.min_separation(x, lo, hi, boundary, 2 * dx) / dx
    sep_p = glass.min_separation(poisson, lo, hi, boundary, 2 * dx) / dx
    kvecs = [2 * np.pi / dx * np.eye(dim)[0], 2 * np.pi / dx * np.ones(dim)]
    s_k = max(structure_factor(x, k) for k in kvecs)
    print(f"{name}: {steps} steps, tool's fixed-h scatter {scatter:.2e}; solver's density scatter "
          f"{s_glass:.2e} (Poisson {s_poisson:.2e}), mean {np.mean(rho):.5f}; closest pair {sep:.3f} dx "
          f"(Poisson {sep_p:.4f}); S(k) at the lattice vectors {s_k:.2f} (a lattice: {len(x)})")
    if not s_glass < 0.005:
        failures.append(f"{name}: solver density scatter {s_glass:.3g} >= 0.005")
    if not s_glass < s_poisson / 20:
        failures.append(f"{name}: scatter {s_glass:.3g} not below 1/20 of the Poisson {s_poisson:.3g}")
    if not abs(np.mean(rho) - 1.0) < 0.01:
        failures.append(f"{name}: mean density {np.mean(rho):.5f} not within 1 % of 1")
    if not sep > 0.5:
        failures.append(f"{name}: closest pair {sep:.3f} dx <= 0.5 dx")
    if not s_k < len(x) / 20:
        failures.append(f"{name}: structure factor {s_k:.2f} at a lattice vector >= N/20 = {len(x) / 20}")


def check_reproducible(work, failures):
    paths = []
    for seed in (7, 7, 8):
        path = os.path.join(work, f"seed{len(paths)}.hdf5")
        glass.main([path, "--min", "0", "0", "--max", "1", "1", "--spacing", "0.0625", "--boundary",
                    "periodic", "--iterations", "30", "--seed", str(seed)])
        with h5py.File(path, "r") as f:
            paths.append(np.asarray(f["PartType0/Coordinates"]))
    if not np.array_equal(paths[0], paths[1]):
        failures.append("the same seed gave different arrangements")
    if np.array_equal(paths[0], paths[2]):
        failures.append("another seed gave the same arrangement")


def main():
    sph = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sph")
    failures = []
    with tempfile.TemporaryDirectory() as work:
        check_reproducible(work, failures)
        check_case(sph, work, 2, 32, "periodic", 300, failures)
        check_case(sph, work, 2, 32, "reflective", 300, failures)
        check_case(sph, work, 2, 32, "periodic", 300, failures, tile=2)
        check_case(sph, work, 2, 32, "reflective", 300, failures, tile=2)
        check_case(sph, work, 3, 10, "periodic", 200, failures)
    for msg in failures:
        print("FAILED:", msg)
    print("passed" if not failures else "failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
