# test_ic_file: a scene whose initial conditions are an HDF5 file written by h5py (SWIFT's layout, as WoMa, SEAGen or a glass maker write it) runs, and its t = 0 snapshot holds the file's particles.
"""usage: python3 python/tests/test_ic_file.py [SPH_EXECUTABLE]     (default: build/sph)

Writes a 2D initial-condition file with h5py: /PartType0 with Coordinates (N x 3, z = 0, shifted by
/Header/Shift as SWIFT writes them), Velocities (float32), Masses, SmoothingLengths (no Densities:
the solver derives rho = m (eta / h)^d), InternalEnergies and shuffled ParticleIDs; a scene beside it
names it relatively (`initial_conditions: {builder: file, file: ic.hdf5, material: gas}`). Runs the
solver for two steps and checks that its first snapshot holds the particles (ordered by the file's
ParticleIDs) with the file's positions (shift undone), velocities, masses, energies and material.
Exit status: 0 passed, 1 failed, 77 skipped (numpy or h5py missing).
"""
import os
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError:  # ctest counts exit code 77 as skipped
    print("numpy or h5py is not installed: skipped (bash tools/install_deps.sh --python)")
    raise SystemExit(77)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

SCENE = """scene: ic_file_h5py
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.4}
initial_conditions:
  builder: file
  file: ic.hdf5
  material: gas
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.12}
physics: {summation_density: {}, equation_of_state: {}, pressure_gradient: {}}
time: {mode: fixed, dt: 0.001, end: 0.002}
output: {every_time: 0}
"""


def write_ic(path, n=12, seed=7):
    """A jittered n x n lattice in [0, 1]^2; returns the arrays written (before the shift)."""
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    x = np.zeros((n * n, 3))
    x[:, 0] = (i.ravel() + 0.5 + rng.uniform(-0.2, 0.2, n * n)) / n
    x[:, 1] = (j.ravel() + 0.5 + rng.uniform(-0.2, 0.2, n * n)) / n
    v = np.zeros((n * n, 3), dtype=np.float32)
    v[:, 0] = rng.uniform(-0.1, 0.1, n * n)
    v[:, 1] = rng.uniform(-0.1, 0.1, n * n)
    m = np.full(n * n, 1.0 / (n * n)) * (1 + 0.05 * rng.uniform(size=n * n))
    h = np.full(n * n, 1.2 / n)
    u = 2.5 + rng.uniform(size=n * n)
    ids = rng.permutation(n * n).astype(np.int64) + 1000  # any distinct ids: the solver numbers by their order
    shift = np.array([5.0, -3.0, 0.0])
    with h5py.File(path, "w") as f:
        hdr = f.create_group("Header")
        hdr.attrs["BoxSize"] = np.array([1.0, 1.0, 1.0])
        hdr.attrs["Dimension"] = np.array([2], dtype=np.int32)
        hdr.attrs["NumPart_Total"] = np.array([n * n, 0, 0, 0, 0, 0], dtype=np.uint32)
        hdr.attrs["Shift"] = shift
        g = f.create_group("PartType0")
        g.create_dataset("Coordinates", data=x + shift)
        g.create_dataset("Velocities", data=v)
        g.create_dataset("Masses", data=m)
        g.create_dataset("SmoothingLengths", data=h)
        g.create_dataset("InternalEnergies", data=u)
        g.create_dataset("ParticleIDs", data=ids)
    return dict(x=(x + shift) - shift, v=v.astype(float), m=m, u=u, ids=ids)


def main():
    sph = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sph")
    with tempfile.TemporaryDirectory() as work:
        ic = write_ic(os.path.join(work, "ic.hdf5"))
        scene = os.path.join(work, "scene.yaml")
        with open(scene, "w") as f:
            f.write(SCENE)
        out = os.path.join(work, "out")
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        proc = subprocess.run([sph, scene, "--output", out, "--quiet"], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True, env=env, cwd=ROOT)
        if proc.returncode != 0:
            print(f"the solver failed ({proc.returncode}):\n{proc.stdout}")
            return 1
        with h5py.File(os.path.join(out, "snapshot_0000.h5"), "r") as f:
            g = f["PartType0"]
            order = np.argsort(np.asarray(g["ParticleIDs"][...]))
            pos = np.asarray(g["SolverCoordinates"] if "SolverCoordinates" in g else g["Coordinates"])[order]
            if "SolverCoordinates" not in g and "CoordinateOffset" in f["Header"].attrs:
                pos = pos + np.asarray(f["Header"].attrs["CoordinateOffset"])  # the writer's frame
            got = dict(x=pos, v=np.asarray(g["Velocities"])[order], m=np.asarray(g["Masses"])[order],
                       u=np.asarray(g["InternalEnergies"])[order], mat=np.asarray(g["MaterialIDs"])[order])
        want = np.argsort(ic["ids"], kind="stable")  # solver id k is the row with the k-th smallest file id
        failures = []
        if len(order) != len(ic["ids"]):
            failures.append(f"{len(order)} particles in the snapshot, {len(ic['ids'])} in the file")
        else:
            for name in ("x", "v", "m", "u"):
                err = np.max(np.abs(got[name] - ic[name][want]))
                print(f"{name}: largest difference {err:.3g}")
                if not err <= 1e-14:
                    failures.append(f"{name} differs by {err:.3g}")
            if np.any(got["mat"] != 0):
                failures.append("material ids are not all 0 (gas)")
        for msg in failures:
            print("FAILED:", msg)
        print("passed" if not failures else "failed")
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
