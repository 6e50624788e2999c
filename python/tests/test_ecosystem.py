# test_ecosystem: swiftsimio and yt open the solver's snapshots unchanged (1D, 2D and 3D): densities come back with the right units and values, yt makes a 2D particle plot and a 3D SlicePlot.
"""usage: python3 python/tests/test_ecosystem.py [SPH_EXECUTABLE]     (default: build/sph)

With PYTHONPATH=python (ctest sets it). Runs the solver on a 1D (cases/sod_cubic_spline), a 2D
(tests/scenes/blast_2d) and a 3D scene (tests/scenes/blast_3d) for a few steps, plus the 2D scene
in cm, g, ms, and for the first and last snapshot of each checks:

* swiftsimio.load: the gas densities in g/cm^d equal the raw dataset (h5py) times the cgs factors
  of /Units (U_M U_L^-d) to 1e-12, with the dimensions mass/length^d; coordinates inside [0, BoxSize);
* yt.load (SWIFT frontend): the time in s, and the densities: in 3D in g/cm^3 as above; in 1D and 2D
  yt reads them as mass/length^3 (SWIFT's fixed unit) of the unit-thick box the file describes, so
  times one code length per unused axis they equal the raw values in g/cm^d;
* sph.snapshot.read_snapshot returns the solver's frame (Coordinates + CoordinateOffset), and still
  reads a file in the layout before the SWIFT one;
* yt draws a ParticlePlot of the 2D run and a SlicePlot (and a ProjectionPlot) of the 3D run into
  PNG files.
Exit status: 0 passed, 1 failed, 77 skipped (swiftsimio, yt, h5py or numpy missing: the reason is printed).
"""
import os
import subprocess
import sys
import tempfile
import warnings

missing = []
for module in ("numpy", "h5py", "swiftsimio", "yt", "matplotlib"):
    try:
        __import__(module)
    except Exception as e:  # noqa: BLE001 (any import failure means skip)
        missing.append(f"{module} ({type(e).__name__}: {e})")
if missing:
    print("skipped: cannot import " + ", ".join(missing) + " (bash tools/install_deps.sh --python installs them)")
    raise SystemExit(77)

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import swiftsimio  # noqa: E402
import yt  # noqa: E402

from sph.snapshot import read_snapshot, snapshot_paths  # noqa: E402

yt.set_log_level(40)
warnings.simplefilter("ignore")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RTOL = 1e-12
# name -> (dimension, scene, overrides)
RUNS = {"sod_1d": (1, "cases/sod_cubic_spline.yaml", ["time.end=0.005", "output.every_time=0"]),
        "blast_2d": (2, "tests/scenes/blast_2d.yaml", ["time.end=0.002"]),
        "blast_2d_cgs": (2, "tests/scenes/blast_2d.yaml", ["time.end=0.002", "units.length=cm", "units.mass=g",
                                                           "units.time=ms"]),
        "blast_3d": (3, "tests/scenes/blast_3d.yaml", ["time.end=0.002"])}


def run(sph, name, workdir):
    dim, scene, sets = RUNS[name]
    out = os.path.join(workdir, name)
    cmd = [sph, os.path.join(ROOT, scene), "--output", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, env=env)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}"
    paths = snapshot_paths(out)
    assert len(paths) >= 2, f"{out}: expected an initial and a final snapshot, got {paths}"
    return dim, [paths[0], paths[-1]]


def raw(path):
    """What any HDF5 reader sees: the raw densities, the cgs factors, the box."""
    with h5py.File(path, "r") as f:
        units = {k: float(np.ravel(v)[0]) for k, v in f["Units"].attrs.items()}
        header = f["Header"].attrs
        return dict(rho=f["PartType0/Densities"][...], ids=f["PartType0/ParticleIDs"][...],
                    coords=f["PartType0/Coordinates"][...], box=np.asarray(header["BoxSize"], dtype=float),
                    time=float(np.ravel(header["Time"])[0]), dim=int(np.ravel(header["SolverDimension"])[0]),
                    domain_min=np.asarray(header["DomainMin"], dtype=float),
                    domain_size=np.asarray(header["DomainSize"], dtype=float),
                    UL=units["Unit length in cgs (U_L)"], UM=units["Unit mass in cgs (U_M)"],
                    Ut=units["Unit time in cgs (U_t)"])


def check_swiftsimio(path, r, dim):
    data = swiftsimio.load(path)
    rho = data.gas.densities
    unit = "g/cm" if dim == 1 else f"g/cm**{dim}"
    assert rho.units.dimensions == (yt.units.dimensions.mass / yt.units.dimensions.length ** dim), \
        f"{path}: swiftsimio densities in {rho.units}, expected mass/length^{dim}"
    want = r["rho"] * r["UM"] / r["UL"] ** dim
    got = np.asarray(rho.to(unit).value)
    np.testing.assert_allclose(got, want, rtol=RTOL, err_msg=f"{path}: swiftsimio densities")
    x = np.asarray(data.gas.coordinates.value)
    box = np.asarray(data.metadata.boxsize.value)
    assert np.all(x >= 0) and np.all(x < box), f"{path}: coordinates outside [0, BoxSize) in swiftsimio"
    print(f"  swiftsimio {os.path.basename(os.path.dirname(path))}/{os.path.basename(path)}: "
          f"densities {rho.units} (first {float(rho[0].value):.6g}), {len(x)} particles, box {box}")


def check_yt(path, r, dim):
    ds = yt.load(path)
    assert type(ds).__name__ == "SwiftDataset", f"{path}: yt took it for {type(ds).__name__}"
    np.testing.assert_allclose(float(ds.current_time.to("s")), r["time"] * r["Ut"], rtol=RTOL)
    ad = ds.all_data()
    order = np.argsort(np.asarray(ad["PartType0", "ParticleIDs"]))
    rho = ad["PartType0", "Densities"][order]
    raw_order = np.argsort(r["ids"])
    want = (r["rho"] * r["UM"] / r["UL"] ** dim)[raw_order]
    # yt reads Densities as mass/length^3 whatever the dimension: in 1D and 2D, of the file's box
    # whose unused axes are one length unit thick; times that thickness, mass/length^d.
    per_dim = rho * ds.quan(1.0, "code_length") ** (3 - dim)
    unit = "g/cm" if dim == 1 else f"g/cm**{dim}"
    np.testing.assert_allclose(np.asarray(per_dim.to(unit)), want, rtol=RTOL, err_msg=f"{path}: yt densities")
    np.testing.assert_allclose(np.asarray(rho.to("code_mass/code_length**3")), r["rho"][raw_order], rtol=RTOL)
    assert len(order) == len(r["ids"])
    print(f"  yt {os.path.basename(os.path.dirname(path))}/{os.path.basename(path)}: {type(ds).__name__}, "
          f"t = {float(ds.current_time.to('s')):.6g} s, densities {rho.units}")
    return ds


def check_reader(path, r, dim):
    """sph.snapshot returns the solver's frame: Coordinates + CoordinateOffset (exactly SolverCoordinates)."""
    snap = read_snapshot(path)
    assert snap.dimension == dim
    with h5py.File(path, "r") as f:
        offset = np.asarray(f["Header"].attrs["CoordinateOffset"], dtype=float)
    shifted = r["coords"][np.argsort(r["ids"])] + offset
    np.testing.assert_allclose(snap.pos, shifted, rtol=0, atol=1e-12, err_msg=f"{path}: sph.snapshot positions")
    assert np.all(snap.pos[:, dim:] == 0.0), f"{path}: unused axes not zero in the solver's frame"
    if snap.step == 0:  # the lattice lies in the scene's domain
        lo, size = r["domain_min"][:dim], r["domain_size"][:dim]
        assert np.all(snap.pos[:, :dim] >= lo - 1e-12) and np.all(snap.pos[:, :dim] <= lo + size + 1e-12)


def check_old_layout(workdir):
    """A file in the layout before the SWIFT one (unit names in /Units, scalar header values,
    BoxMin, unshifted coordinates) still reads."""
    path = os.path.join(workdir, "old_layout.h5")
    n = 4
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        h.attrs["Time"] = 0.25
        h.attrs["Step"] = np.int64(3)
        h.attrs["Dimension"] = np.int32(2)
        h.attrs["NumPart_Total"] = np.array([n, 0], dtype=np.uint64)
        h.attrs["BoxSize"] = [1.0, 1.0, 0.0]
        h.attrs["BoxMin"] = [-0.5, -0.5, 0.0]
        h.attrs["Kernel"] = np.bytes_("wendland_c2")
        h.attrs["Scene"] = np.bytes_("old")
        u = f.create_group("Units")
        for k, v in (("Length", "m"), ("Mass", "kg"), ("Time", "s")):
            u.attrs[k] = np.bytes_(v)
        g = f.create_group("PartType0")
        g["ParticleIDs"] = np.arange(n, dtype=np.uint64)[::-1]
        g["Coordinates"] = np.array([[-0.4, -0.3, 0], [0.1, 0.2, 0], [0.3, -0.1, 0], [-0.2, 0.4, 0]])
        for k in ("Velocities",):
            g[k] = np.zeros((n, 3))
        for k in ("Masses", "Densities", "Pressures", "SmoothingLengths"):
            g[k] = np.ones(n)
    snap = read_snapshot(path)
    assert snap.dimension == 2 and snap.units["Length"] == "m"
    np.testing.assert_array_equal(snap.pos[0], [-0.2, 0.4, 0.0])  # id 0 is the last row


def plots(ds2, ds3, workdir):
    pngs = []
    # The mean density of the particles in each pixel; 20 x 20 pixels: a few particles in each
    # (blast_2d: 60 x 20 particles at 1 cm over 60 cm x 20 cm).
    p = yt.ParticlePlot(ds2, ("PartType0", "particle_position_x"), ("PartType0", "particle_position_y"),
                        ("PartType0", "Densities"), weight_field=("PartType0", "particle_ones"))
    p.set_buff_size(20)
    pngs += p.save(os.path.join(workdir, "blast_2d_particles.png"))
    s = yt.SlicePlot(ds3, "z", ("gas", "density"))
    pngs += s.save(os.path.join(workdir, "blast_3d_slice.png"))
    q = yt.ProjectionPlot(ds3, "x", ("gas", "density"))
    pngs += q.save(os.path.join(workdir, "blast_3d_projection.png"))
    for png in pngs:
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", f"{png} is not a PNG"
        assert os.path.getsize(png) > 5000, f"{png} is nearly empty"
        print(f"  yt wrote {os.path.basename(png)} ({os.path.getsize(png)} bytes)")


def main(argv):
    sph = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(ROOT, "build", "sph"))
    if not os.access(sph, os.X_OK):
        print(f"no solver executable at {sph} (pass its path as the argument)")
        return 1
    print(f"swiftsimio {swiftsimio.__version__}, yt {yt.__version__}, numpy {np.__version__}")
    with tempfile.TemporaryDirectory(prefix="sph_ecosystem_") as workdir:
        last = {}
        for name in RUNS:
            dim, paths = run(sph, name, workdir)
            for path in paths:
                r = raw(path)
                assert r["dim"] == dim
                check_swiftsimio(path, r, dim)
                last[name] = check_yt(path, r, dim)
                check_reader(path, r, dim)
        check_old_layout(workdir)
        plots(last["blast_2d"], last["blast_3d"], workdir)
    print("test_ecosystem: swiftsimio and yt read the 1D, 2D and 3D snapshots with their units")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
