"""usage: python3 python/tests/test_paraview.py [SPH_EXECUTABLE]     (default: build/sph)

With PYTHONPATH=python (ctest sets it). Runs the 2D blast (tests/scenes/blast_2d.yaml, a snapshot
every 0.005 s to t = 0.02 s: 5 snapshots) and checks:

* the run's snapshots.xmf is one Temporal collection of 5 spatial collections, in order, whose
  times are the snapshots' /Header/Time, each with a Fluid grid of the run's particle count, its
  CoordinateOffset and the Densities' units (kg/m^2);
* sph/render_paraview.py (pvbatch, under xvfb-run -a without a DISPLAY) renders Densities at
  t = 0.01 to a PNG of the asked size (640 x 480) that is not one flat colour, and a second PNG of
  the last step (Velocities) as well.
Exit status: 0 passed, 1 failed, 77 skipped (pvbatch, or without a DISPLAY xvfb-run, missing; or
numpy, h5py or matplotlib missing: the reason is printed). Debian: apt-get install paraview xvfb.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

missing = []
for module in ("numpy", "h5py", "matplotlib"):
    try:
        __import__(module)
    except Exception as e:  # noqa: BLE001 (any import failure means skip)
        missing.append(f"{module} ({type(e).__name__}: {e})")
if missing:
    print("skipped: cannot import " + ", ".join(missing))
    raise SystemExit(77)
if not shutil.which("pvbatch"):
    print("skipped: pvbatch (ParaView) is not installed (Debian: apt-get install paraview xvfb)")
    raise SystemExit(77)
if not os.environ.get("DISPLAY") and not shutil.which("xvfb-run"):
    print("skipped: no DISPLAY and xvfb-run is not installed (Debian: apt-get install xvfb)")
    raise SystemExit(77)

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RENDER = os.path.join(ROOT, "python", "sph", "render_paraview.py")
failures = []


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what)
    if not cond:
        failures.append(what)


def render(out_dir, field, png, extra):
    cmd = [sys.executable, RENDER, out_dir, "--field", field, "--out", png, "--size", "640", "480"] + extra
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    print(r.stdout.strip())
    if r.returncode != 0:
        print(r.stderr[-3000:])
    check(r.returncode == 0, f"render_paraview.py {field} exits 0 (got {r.returncode})")
    check(os.path.isfile(png), f"{os.path.basename(png)} exists")
    if not os.path.isfile(png):
        return
    img = matplotlib.image.imread(png)
    check(img.shape[:2] == (480, 640), f"{os.path.basename(png)} is 640 x 480 (got {img.shape[1]} x {img.shape[0]})")
    rgb = img[..., :3].reshape(-1, 3)
    colours = len(np.unique((rgb * 255).round().astype(np.int32), axis=0))
    check(float(rgb.var()) > 1e-3 and colours > 20,
          f"{os.path.basename(png)} is not one flat colour (variance {rgb.var():.4g}, {colours} colours)")


def main():
    sph = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sph")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "blast_2d")
        cmd = [sph, os.path.join(ROOT, "tests", "scenes", "blast_2d.yaml"), "--output", out, "--quiet",
               "--set", "output.every_time=0.005"]
        subprocess.run(cmd, check=True, timeout=300)
        snaps = sorted(f for f in os.listdir(out) if f.startswith("snapshot_") and f.endswith(".h5"))
        times, counts = [], []
        for f in snaps:
            with h5py.File(os.path.join(out, f), "r") as h:
                times.append(float(np.ravel(h["Header"].attrs["Time"])[0]))
                counts.append(int(np.ravel(h["Header"].attrs["NumPart_Total"])[0]))
        check(len(snaps) == 5, f"the run wrote 5 snapshots (got {len(snaps)})")

        xmf = os.path.join(out, "snapshots.xmf")
        check(os.path.isfile(xmf), "snapshots.xmf exists")
        root = ET.parse(xmf).getroot()
        temporal = [g for g in root.iter("Grid") if g.get("CollectionType") == "Temporal"]
        check(len(temporal) == 1, "one Temporal collection")
        steps = [g for g in temporal[0].findall("Grid") if g.get("CollectionType") == "Spatial"] if temporal else []
        check(len(steps) == len(snaps), f"{len(snaps)} time steps in the collection (got {len(steps)})")
        xmf_times = [float(g.find("Time").get("Value")) for g in steps]
        check(np.allclose(xmf_times, times, rtol=0, atol=1e-15) if len(xmf_times) == len(times) else False,
              f"the collection's times {xmf_times} are the snapshots' {times}")
        check(np.allclose(times, [0.0, 0.005, 0.01, 0.015, 0.02], rtol=0, atol=1e-12), f"times {times}")
        for g, f, n in zip(steps, snaps, counts):
            fluid = [c for c in g.findall("Grid") if c.get("Name") == "Fluid"]
            ok = len(fluid) == 1 and int(fluid[0].find("Topology").get("NumberOfElements")) == n
            geometry = fluid[0].find("Geometry/DataItem").text if fluid else ""
            ok = ok and geometry == f + ":/PartType0/Coordinates"
            infos = {i.get("Name"): i.get("Value") for i in fluid[0].findall("Information")} if fluid else {}
            ok = ok and len(infos.get("CoordinateOffset", "").split()) == 3
            units = {a.get("Name"): a.find("Information").get("Value") for a in fluid[0].findall("Attribute")
                     if a.find("Information") is not None} if fluid else {}
            ok = ok and units.get("Densities") == "kg/m^2" and units.get("Velocities") == "m/s"
            check(ok, f"{f}: a Fluid grid of {n} particles over its Coordinates, with CoordinateOffset and units")

        render(out, "Densities", os.path.join(tmp, "densities.png"), ["--time", "0.01"])
        render(out, "Velocities", os.path.join(tmp, "velocities.png"), [])
        keep = os.environ.get("SPH_KEEP_PNG")
        if keep:
            shutil.copy(os.path.join(tmp, "densities.png"), keep)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
