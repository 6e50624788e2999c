# sph.sod_resolution_study: run the four Sod scenes at several resolutions and tabulate/plot L1 error against cost.
"""Resolution study of the Sod shock tube for every kernel.

usage: python3 -m sph.sod_resolution_study [--ranks 2] [--factors 1 2 4 8] [--out output/resolution]

For each scene in cases/sod_{gaussian,cubic_spline,mixed,spiky}.yaml and each factor f, the solver is
run with both lattice spacings, the smoothing length h and the fixed step dt divided by f (400 f
particles; everything else as in the scene), with output.every_time=0 (initial and final snapshots
only), each run in OUT/<scene>_f<f>/. The errors.yaml of every run is collected into
OUT/resolution_table.md and OUT/resolution_table.csv, and OUT/error_vs_cost.png shows L1 density
error against wall time and against particle count (with the fitted convergence order per kernel).
A failed run (non-zero exit) is recorded with the last line of its stderr; the study goes on.
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

from sph.run_summary import read_errors

# the checkout (python/sph/ is two levels down; an installed copy elsewhere: the current directory)
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if not os.path.isdir(os.path.join(ROOT, "cases")):
    ROOT = os.getcwd()
SCENES = ["sod_gaussian", "sod_cubic_spline", "sod_mixed", "sod_spiky"]
UNITS = {"density": "kg/m", "velocity": "m/s", "pressure": "N (kg m/s^2)", "internal_energy": "J/kg (m^2/s^2)"}
FIELDS = ["density", "velocity", "pressure", "internal_energy"]


def scene_parameters(path):
    """Base spacings (lattices 0 and 1), h and dt of a Sod scene file."""
    text = open(path).read()
    try:
        import yaml
        doc = yaml.safe_load(text)
        spacings = [float(lat["spacing"]) for lat in doc["initial_conditions"]["lattices"]]
        return spacings, float(doc["smoothing_length"]["value"]), float(doc["time"]["dt"])
    except ImportError:  # no PyYAML: the scenes write these keys on single lines
        body = re.sub(r"#.*", "", text)
        spacings = [float(s) for s in re.findall(r"spacing:\s*([-+0-9.eE]+)", body)]
        h = float(re.search(r"smoothing_length:.*?value:\s*([-+0-9.eE]+)", body).group(1))
        dt = float(re.search(r"^time:.*?\bdt:\s*([-+0-9.eE]+)", body, re.M).group(1))
        return spacings, h, dt


def last_line(text):
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    return lines[-1] if lines else "(no stderr)"


def run_one(args, scene, factor):
    """Run one scene at one factor; return a row dict for the table."""
    scene_file = os.path.join(ROOT, "cases", scene + ".yaml")
    spacings, h0, dt0 = scene_parameters(scene_file)
    h, dt = h0 / factor, dt0 / factor
    outdir = os.path.join(args.out, "{}_f{}".format(scene, factor))
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)  # no stale errors.yaml or snapshots from an earlier study
    sets = ["initial_conditions.lattices.{}.spacing={!r}".format(i, s / factor) for i, s in enumerate(spacings)]
    sets += ["smoothing_length.value={!r}".format(h), "time.dt={!r}".format(dt), "output.every_time=0"]
    cmd = args.mpirun.split() + ["-np", str(args.ranks), args.sph, scene_file, "--output", outdir, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    row = {"scene": scene, "factor": factor, "ranks": args.ranks, "h": h, "dt": dt, "kernel": scene[4:],
           "status": "ok", "particles": sum(int(round(0.6 / (s / factor))) for s in spacings)}
    start = time.time()
    try:
        proc = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True, timeout=args.timeout)
        rc, err = proc.returncode, proc.stderr
    except subprocess.TimeoutExpired as e:
        rc, err = "timeout", "timed out after {} s; {}".format(args.timeout, last_line(e.stderr or ""))
    except OSError as e:
        rc, err = "error", str(e)
    row["elapsed"] = time.time() - start
    errors_path = os.path.join(outdir, "errors.yaml")
    if rc != 0 or not os.path.isfile(errors_path):
        row["status"] = "failed (exit {}): {}".format(rc, last_line(err))
        return row
    e = read_errors(errors_path)
    row.update(kernel=e["kernel"], particles=int(e["particles"]), steps=int(e["steps"]),
               wall=float(e["wall_time_s"]), particle_steps_per_s=float(e["particle_steps_per_s"]),
               smallest_stability_limit=float(e["smallest_stability_limit"]))
    for f in FIELDS:
        row["l1_" + f] = float(e["l1." + f])
    return row


def fmt(row, key, spec):
    return format(row[key], spec) if key in row else "-"


def markdown_table(rows):
    head = ["kernel", "particles", "h [m]", "dt [s]", "steps", "wall time [s]"]
    head += ["L1 {} [{}]".format(f.replace("_", " "), UNITS[f]) for f in FIELDS] + ["status"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [r["kernel"], str(r["particles"]), fmt(r, "h", ".6g"), fmt(r, "dt", ".6g"), fmt(r, "steps", "d"),
                 fmt(r, "wall", ".3f")] + [fmt(r, "l1_" + f, ".5g") for f in FIELDS]
        cells.append(r["status"].replace("|", "\\|"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_csv(rows, path):
    keys = ["scene", "kernel", "factor", "ranks", "particles", "h", "dt", "steps", "wall", "particle_steps_per_s",
            "smallest_stability_limit"] + ["l1_" + f for f in FIELDS] + ["status"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})


def convergence_order(particles, errors):
    """Least-squares order p of err ~ N^-p; None with fewer than two points."""
    if len(particles) < 2:
        return None
    slope = np.polyfit(np.log(particles), np.log(errors), 1)[0]
    return -slope


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5))
    offsets = [(4, 4), (4, -11), (-26, 4), (-26, -11)]  # stagger the labels of neighbouring kernels
    for k, scene in enumerate(SCENES):
        ok = sorted((r for r in rows if r["scene"] == scene and r["status"] == "ok"), key=lambda r: r["particles"])
        if not ok:
            continue
        label = ok[0]["kernel"]
        n = np.array([r["particles"] for r in ok], dtype=float)
        wall = np.array([r["wall"] for r in ok])
        err = np.array([r["l1_density"] for r in ok])
        line, = ax1.loglog(wall, err, "o-", label=label)
        for x, y, p in zip(wall, err, n):
            ax1.annotate("{:d}".format(int(p)), (x, y), textcoords="offset points", xytext=offsets[k % 4], fontsize=7,
                         color=line.get_color())
        p = convergence_order(n, err)
        text = "{} (order {:.2f})".format(label, p) if p is not None else label
        ax2.loglog(n, err, "o-", color=line.get_color(), label=text)
        if p is not None:
            c = np.polyfit(np.log(n), np.log(err), 1)
            ax2.loglog(n, np.exp(np.polyval(c, np.log(n))), ":", color=line.get_color(), linewidth=1)
    ax1.set_xlabel("wall time [s]")
    ax1.set_ylabel("L1 density error [kg/m]")
    ax1.set_title("Sod, t = 0.2 s: error against cost")
    ax2.set_xlabel("particles")
    ax2.set_ylabel("L1 density error [kg/m]")
    ax2.set_title("error against resolution (dotted: least-squares fit)")
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(prog="python3 -m sph.sod_resolution_study", description=__doc__.split("\n")[0])
    ap.add_argument("--ranks", type=int, default=2, help="MPI ranks per run (default 2)")
    ap.add_argument("--factors", type=int, nargs="+", default=[1, 2, 4, 8],
                    help="resolution factors: spacings, h and dt divided by each (default 1 2 4 8)")
    ap.add_argument("--out", default=os.path.join("output", "resolution"), help="output folder")
    ap.add_argument("--sph", default=os.path.join(ROOT, "build", "sph"), help="solver executable")
    ap.add_argument("--mpirun", default="mpirun --oversubscribe", help="MPI launcher command")
    ap.add_argument("--timeout", type=float, default=600.0, help="seconds allowed per run")
    args = ap.parse_args()
    if any(f <= 0 for f in args.factors) or args.ranks <= 0:
        ap.error("--factors and --ranks must be positive")
    args.out = os.path.abspath(args.out)
    args.sph = os.path.abspath(args.sph)
    os.makedirs(args.out, exist_ok=True)
    if hasattr(os, "geteuid") and os.geteuid() == 0:  # Open MPI refuses root without these
        os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")

    rows, total = [], len(SCENES) * len(args.factors)
    for scene in SCENES:
        for factor in args.factors:
            print("[{}/{}] {} x{} on {} rank(s) ...".format(len(rows) + 1, total, scene, factor, args.ranks),
                  end=" ", flush=True)
            row = run_one(args, scene, factor)
            rows.append(row)
            if row["status"] == "ok":
                print("{} particles, {} steps, wall {:.3f} s, L1 density {:.5g} kg/m".format(
                    row["particles"], row["steps"], row["wall"], row["l1_density"]), flush=True)
            else:
                print(row["status"], flush=True)

    table = markdown_table(rows)
    header = ("# Sod resolution study ({} rank(s); factor f divides spacings, h and dt; t_end = 0.2 s; "
              "L1 over the analysis window)\n\n".format(args.ranks))
    with open(os.path.join(args.out, "resolution_table.md"), "w") as f:
        f.write(header + table)
    write_csv(rows, os.path.join(args.out, "resolution_table.csv"))
    print()
    print(table)
    for scene in SCENES:
        ok = [r for r in rows if r["scene"] == scene and r["status"] == "ok"]
        p = convergence_order([r["particles"] for r in ok], [r["l1_density"] for r in ok])
        if p is not None:
            print("{}: fitted L1 density convergence order {:.2f} over {} runs".format(ok[0]["kernel"], p, len(ok)))
    png = os.path.join(args.out, "error_vs_cost.png")
    plot(rows, png)
    failed = sum(r["status"] != "ok" for r in rows)
    print("wrote {}, {}, {}{}".format(os.path.join(args.out, "resolution_table.md"),
                                      os.path.join(args.out, "resolution_table.csv"), png,
                                      "; {} run(s) failed".format(failed) if failed else ""))
    return 1 if failed == len(rows) else 0


if __name__ == "__main__":
    sys.exit(main())
