# test_kernel_density: the Python kernels (sph.kernels) are the solver's: the summation density recomputed in Python from a snapshot's positions, masses and smoothing lengths equals its Densities to 1e-12.
"""usage: python3 python/tests/test_kernel_density.py [SPH_EXECUTABLE]     (default: build/sph)

With the package installed, or PYTHONPATH=python. For every kernel in sph.kernels.KERNELS and each
dimension 1, 2, 3, runs a small scene with summation_density and constant h (1D: cases/sod_cubic_spline,
2D: tests/scenes/blast_2d, 3D: tests/scenes/blast_3d, each with --set kernel=NAME and a few steps) and,
in its first and last snapshot (the lattice, and the particles after they have moved), recomputes

    rho_i = sum_j m_j W(|r_i - r_j|, (h_i + h_j) / 2)     (j = i included: m_i W(0, h_i))

with the Python kernel, as src/physics/HydroTerms.cpp does, and demands max |rho_py / rho - 1| < 1e-12.
The scenes have no walls and no periodic images, so every neighbour is in the snapshot.
Exit status: 0 passed, 1 failed, 77 skipped (numpy or h5py missing).
"""
import os
import subprocess
import sys
import tempfile

try:
    import h5py  # noqa: F401  (sph.snapshot needs it)
    import numpy as np
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy or h5py is not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

from sph.kernels import KERNELS
from sph.snapshot import read_snapshot, snapshot_paths

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOLERANCE = 1e-12
# dimension -> (scene, overrides): a few steps each, with summation_density and constant h (1D: a
# step below every kernel's predicted stable step, src/time/StabilityLimit.cpp)
SCENES = {1: ("cases/sod_cubic_spline.yaml", ["time.end=0.01", "time.dt=0.001", "output.every_time=0"]),
          2: ("tests/scenes/blast_2d.yaml", ["time.end=0.005"]),
          3: ("tests/scenes/blast_3d.yaml", ["time.end=0.003"])}


def summation_density(pos, mass, h, kernel, dim):
    """rho_i = sum_j m_j W(r_ij, (h_i + h_j)/2) over all particles, j = i included."""
    x = pos[:, :dim]
    rho = np.empty(len(x))
    for a in range(0, len(x), 256):
        r = np.sqrt(np.sum((x[a:a + 256, None, :] - x[None, :, :]) ** 2, axis=2))
        hij = 0.5 * (h[a:a + 256, None] + h[None, :])
        rho[a:a + 256] = np.sum(mass[None, :] * kernel(r, hij, dim), axis=1)
    return rho


def check_run(sph, name, kernel, dim, workdir):
    scene, sets = SCENES[dim]
    out = os.path.join(workdir, f"{name}_{dim}d")
    cmd = [sph, os.path.join(ROOT, scene), "--output", out, "--quiet", "--set", f"kernel={name}"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, env=env)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}"
    paths = snapshot_paths(out)
    assert len(paths) >= 2, f"{out}: expected an initial and a final snapshot, got {paths}"
    first, last = read_snapshot(paths[0]), read_snapshot(paths[-1])
    assert last.step > 0 and np.max(np.abs(last.pos - first.pos)) > 0.0, "the particles did not move"
    for snap in (first, last):
        with h5py.File(snap.path, "r") as f:
            assert "PartType1" not in f, f"{snap.path}: boundary particles (the check needs a scene without walls)"
        assert snap.kernel == name and snap.dimension == dim, (snap.path, snap.kernel, snap.dimension)
        assert np.ptp(snap.rho) > 1e-3 * np.max(snap.rho), f"{snap.path}: uniform density, a weak check"
        rho = summation_density(snap.pos, snap.mass, snap.h, kernel, dim)
        err = float(np.max(np.abs(rho / snap.rho - 1.0)))
        print(f"  {name} {dim}D {os.path.basename(snap.path)} (t = {snap.time:.4g} s, step {snap.step}, "
              f"{len(snap.ids)} particles): max |rho_python / rho_solver - 1| = {err:.2e}")
        assert err < TOLERANCE, f"{name} {dim}D: the Python kernel differs from the solver's ({err:.3e})"


def main(argv):
    sph = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(ROOT, "build", "sph"))
    if not os.access(sph, os.X_OK):
        print(f"no solver executable at {sph} (pass its path as the argument)")
        return 1
    with tempfile.TemporaryDirectory(prefix="sph_kernel_density_") as workdir:
        for name, kernel in KERNELS.items():
            for dim in sorted(SCENES):
                check_run(sph, name, kernel, dim, workdir)
    print(f"test_kernel_density: the Python kernels {', '.join(KERNELS)} match the solver to {TOLERANCE:g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
