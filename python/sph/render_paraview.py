"""Render a run's particles with ParaView, headless, to a PNG.

usage (either):
    pvbatch python/sph/render_paraview.py OUTPUT_DIR --field Densities --out frame.png [--time T]
    python3 python/sph/render_paraview.py OUTPUT_DIR --field Densities --out frame.png [--time T]

OUTPUT_DIR is a run's output directory (or its snapshots.xmf, or one snapshot_NNNN.xmf). Under
pvbatch the script renders; under any other Python it is the wrapper: it runs itself under pvbatch,
inside `xvfb-run -a` when there is no DISPLAY (Debian's ParaView 5.11 pvbatch needs an X server:
--force-offscreen-rendering aborts without one). Exit status 77 when pvbatch (or, without a
display, xvfb-run) is not installed.

What it does: opens the run's temporal collection with ParaView's "XDMF Reader" (XDMFReader, the
Xdmf2 reader: one snapshot per time step, with their times; 5.11's Xdmf3ReaderS/T, which
OpenDataFile picks, overlay every snapshot), moves the particles back to the solver's frame by the
CoordinateOffset the .xmf records (the geometry is the file's Coordinates), colours fluid and wall
particles by FIELD (the magnitude of a vector field), titles the colour bar with the field's unit
(from the .xmf's Information elements: ParaView 5.11 shows no units itself), writes the time in the
corner, and saves the view at the time step nearest T (default: the last) as a PNG.

Options: --size W H (default 1024 768), --point-size PX (default: from the particle count),
--colormap NAME (a ParaView preset, default "Viridis (matplotlib)"), --pvbatch PATH.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SKIP = 77


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("output", help="the run's output directory (or its snapshots.xmf)")
    p.add_argument("--field", default="Densities", help="dataset to colour by (default Densities)")
    p.add_argument("--out", default="frame.png", help="PNG to write (default frame.png)")
    p.add_argument("--time", type=float, default=None, help="render the time step nearest T (default: the last)")
    p.add_argument("--size", type=int, nargs=2, default=[1024, 768], metavar=("W", "H"))
    p.add_argument("--point-size", type=float, default=None)
    p.add_argument("--colormap", default="Viridis (matplotlib)")
    p.add_argument("--pvbatch", default=None, help="the pvbatch to run (wrapper mode; default: from PATH)")
    return p.parse_args(argv)


def collection_path(output):
    """The .xmf to open: OUTPUT itself if it is a file, else OUTPUT/snapshots.xmf."""
    return output if os.path.isfile(output) else os.path.join(output, "snapshots.xmf")


def read_collection(xmf):
    """The run's steps from the .xmf text: a list of (time, coordinate offset, {field: units})."""
    root = ET.parse(xmf).getroot()
    steps = []
    for grid in root.iter("Grid"):
        if grid.get("CollectionType") != "Spatial":
            continue
        time_el = grid.find("Time")
        offset, units = [0.0, 0.0, 0.0], {}
        for child in grid.findall("Grid"):
            for info in child.findall("Information"):
                if info.get("Name") == "CoordinateOffset":
                    offset = [float(v) for v in info.get("Value").split()]
            for attr in child.findall("Attribute"):
                for info in attr.findall("Information"):
                    if info.get("Name") == "Units":
                        units[attr.get("Name")] = info.get("Value")
        steps.append((float(time_el.get("Value")) if time_el is not None else 0.0, offset, units))
    return steps


def wrapper(argv):
    """Runs this script under pvbatch (inside xvfb-run -a without a DISPLAY); returns its exit status."""
    args = parse_args(argv)
    pvbatch = args.pvbatch or shutil.which("pvbatch")
    if not pvbatch:
        print("skipped: pvbatch (ParaView) is not installed (Debian: apt-get install paraview xvfb)")
        return SKIP
    cmd = [pvbatch, os.path.abspath(__file__)] + list(argv)
    if not os.environ.get("DISPLAY"):
        xvfb = shutil.which("xvfb-run")
        if not xvfb:
            print("skipped: no DISPLAY and xvfb-run is not installed (Debian: apt-get install xvfb)")
            return SKIP
        cmd = [xvfb, "-a", "-s", "-screen 0 1920x1080x24"] + cmd
    return subprocess.call(cmd)


def render(argv):
    """The pvbatch side: renders and saves the PNG."""
    import paraview.simple as pv

    args = parse_args(argv)
    xmf = collection_path(args.output)
    steps = read_collection(xmf)
    if not steps:
        raise SystemExit(f"{xmf}: no snapshot in the collection")
    reader = pv.XDMFReader(FileNames=[os.path.abspath(xmf)])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [steps[0][0]]
    if not isinstance(times, list):
        times = [times]
    target = times[-1] if args.time is None else args.time
    t = min(times, key=lambda v: abs(v - target))
    step = min(steps, key=lambda s: abs(s[0] - t))
    fields = list(reader.PointData.keys())
    if args.field not in fields:
        raise SystemExit(f"{xmf}: no field '{args.field}' (the fields: {', '.join(sorted(fields))})")

    moved = pv.Transform(Input=reader)
    moved.Transform = "Transform"
    moved.Transform.Translate = step[1]  # back to the solver's frame

    view = pv.CreateView("RenderView")
    view.ViewSize = list(args.size)
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    moved.UpdatePipeline(t)
    info = moved.GetDataInformation()
    bounds = info.GetBounds()
    n = max(info.GetNumberOfPoints(), 1)
    display = pv.Show(moved, view)
    display.Representation = "Points"
    extent = [bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]]
    flat = extent[2] <= 1e-12 * max(max(extent), 1e-300)
    if args.point_size is not None:
        display.PointSize = args.point_size
    else:  # about the particle spacing in pixels (2D: the area per particle)
        used = [e for e in (extent[:2] if flat else extent) if e > 0] or [1.0]
        spacing = (math.prod(used) / n) ** (1.0 / len(used))
        display.PointSize = max(2.0, min(20.0, 0.5 * spacing / max(used) * min(args.size)))
    vector = any(a.GetName() == args.field and a.GetNumberOfComponents() > 1 for a in reader.PointData)
    if vector:
        pv.ColorBy(display, ("POINTS", args.field, "Magnitude"))
    else:
        pv.ColorBy(display, ("POINTS", args.field))
    display.RescaleTransferFunctionToDataRange(False, True)
    lut = pv.GetColorTransferFunction(args.field)
    lut.ApplyPreset(args.colormap, True)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    unit = step[2].get(args.field, "")
    bar.Title = f"{args.field}{' magnitude' if vector else ''}" + (f" [{unit}]" if unit and unit != "dimensionless" else "")
    bar.ComponentTitle = ""
    for prop in ("TitleColor", "LabelColor"):
        setattr(bar, prop, [0.0, 0.0, 0.0])
    label = pv.Text(Text=f"t = {t:.6g}")
    label_display = pv.Show(label, view)
    label_display.WindowLocation = "Upper Left Corner"
    label_display.Color = [0.0, 0.0, 0.0]
    pv.ResetCamera(view)
    if flat:
        view.InteractionMode = "2D"
        view.CameraPosition = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 1.0]
        view.CameraFocalPoint = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        pv.ResetCamera(view)
    else:
        view.CameraPosition = [1.0, -1.5, 1.0]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        pv.ResetCamera(view)
    pv.Render(view)
    pv.SaveScreenshot(args.out, view, ImageResolution=list(args.size))
    print(f"wrote {args.out}: {args.field} at t = {t:.6g} ({n} particles, {len(times)} time steps in {xmf})")
    sys.stdout.flush()
    sys.stderr.flush()
    # Debian's ParaView 5.11 under Xvfb dies in its GLX teardown (GLXBadContext) after the image is
    # saved, which would make the exit status 1: leave without the teardown.
    os._exit(0)


def in_paraview():
    exe = os.path.basename(sys.executable)
    if not exe.startswith(("vtkpython", "pvbatch", "pvpython")):
        return False
    try:
        import paraview.simple  # noqa: F401
    except ImportError:
        return False
    return True


if __name__ == "__main__":
    sys.exit(render(sys.argv[1:]) if in_paraview() else wrapper(sys.argv[1:]))
