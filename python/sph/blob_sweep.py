"""sph.blob_sweep: run the sinking-blob scene over a list of viscosities and tabulate terminal speed, Re, step limit and checks.

usage: python3 -m sph.blob_sweep [--viscosities 1e-3 1e-2 1e-1 1 10 5e3] [--ranks 2] [--out output/blob_sweep]
                                 [--stokes-from MU] [--reuse-inertial SWEEP.md]
       python3 -m sph.blob_sweep --collect-only --out OUT   (tables from runs already in OUT/mu_<value>/)
       python3 -m sph.blob_sweep --plan MU                  (prints: label t_end every_time; for the Slurm script)

The integrator per regime: from --stokes-from (default 0.1 Pa s, Re ~ 3e-4 and below) the run is the
Stokes integrator's t = 0 solve of the same set-up (cases/blob_stokes.yaml at viscosity mu, tolerance
1e-5, one step): inertia-free, so its speed is the terminal speed of the Stokes limit and scales as
1/mu exactly. Below it the inertial (weakly compressible, kick-drift-kick) scene below. Every row's
v mu is compared with the finite-element Stokes solution's v_max mu = FE_V_MU (sph.stokes_reference,
Taylor-Hood, converged to 0.05 %). --reuse-inertial SWEEP.md takes the inertial rows of an earlier
sweep's table (docs/results/blob_sweep.md) instead of rerunning them (marked "reused" in the table).

Each run goes to OUT/mu_<label>/ (label = f"{mu:g}"), all three materials get viscosity mu, and
t_end = min(0.05 s, 20 max(R^2 rho/mu, mu/(rho c^2))), capped at 6e4 steps (see t_end_for); from 10 Pa s on
the runs use implicit viscosity and t_end = 25 mu/(rho c^2), c = 5 m/s or, where that needs over 6e4 steps,
500 m/s (see IMPLICIT_FROM). Per run, from
timeseries.csv and the snapshots: the max fluid speed v_max(t); the sinking phase = from the time after
which v_max stays within 10 % of its plateau (the mean of v_max over the last 10 % of the analysed window;
if that leaves under 20 % of the window: from the first time v_max reaches 90 % of it, "settled: NO") to
the end of the run or to the time the blob centroid is 2 R above the floor (linearly interpolated between
snapshots), whichever is first; the time-weighted mean and standard deviation of v_max over that phase;
Re = rho_fluid v R / mu; the most frequent step limit; the exact total-mass check; particles outside [0, L]^2.
"""
import argparse
import csv
import math
import os
import resource
import subprocess
import time
from collections import Counter

import numpy as np

from sph.run_summary import read_errors
from sph.snapshot import read_snapshot, snapshot_paths

L = 1.0e-3            # m, cavity side
R = 1.5e-4            # m, blob radius
RHO_FLUID = 1000.0    # kg/m^2 (2D)
RHO_BLOB = 1500.0
H = 3.0e-5            # m, smoothing length
COURANT = 0.3
VISC_LIMIT = 0.125    # viscous_diffusion limit: 0.125 h^2 rho / mu
DEFAULT_MUS = [1e-3, 1e-2, 1e-1, 1.0, 10.0, 5e3]
T_MAX = 0.05          # s, cap on the end time (the inertial time R/sqrt(g' R) ~ 6e-3 s governs at low mu)
K_VISCOUS = 20.0      # t_end = K R^2 rho / mu (the viscous time R^2 rho / mu)
K_PRESSURE = 20.0     # ... and >= K_P mu/(rho c^2): the slow (overdamped) pressure mode relaxes at rate rho c^2/mu
C = 5.0               # m/s, sound speed of all three materials (explicit runs: the seed's)
IMPLICIT_FROM = 10.0  # Pa s: from this viscosity on, implicit viscosity (the explicit step 0.125 h^2 rho/mu is
                      # 1.1e-8 s at 10 Pa s and cannot cover the pressure relaxation time mu/(rho c^2))
C_IMPLICIT = 500.0    # m/s: sound speed of an implicit run whose relaxation at the seed's C would need more than
                      # MAX_STEPS acoustic steps (5e3 Pa s: tau = 0.2 s at 5 m/s, 2e-5 s at 500 m/s)
K_IMPLICIT = 25.0     # implicit runs: t_end = K tau (the slowest pressure mode relaxes with an e-folding ~2.5 tau)
MAX_STEPS = 6.0e4     # cost cap: viscous-limited steps; 6-9 ms/step on the 2 shared cores -> under ~10 min
SCENE = "cases/blob_sinking.yaml"
STOKES_SCENE = "cases/blob_stokes.yaml"
STOKES_FROM = 0.1     # Pa s: from here on the Stokes integrator (Re = rho v R / mu ~ 3e-4 at 0.1 Pa s)
STOKES_TOLERANCE = 1e-5
FE_V_MU = 1.990e-5    # Pa m: v_max mu of the FE Stokes solution (python3 -m sph.stokes_reference; README)
SPH = "build/sph"
COLUMNS = ["mu_Pa_s", "status", "integrator", "v_mu_Pa_m", "v_over_fe", "cpu_s", "viscosity_step", "sound_speed_m_s", "t_end_s", "steps", "wall_s", "v_max_overall_m_s", "v_mean_m_s", "v_std_m_s",
           "v_plateau_m_s", "settled", "rise_last20_pct", "t90_s", "t_phase_end_s", "phase_end", "v_centroid_m_s",
           "centroid_drop_m", "Re", "limit", "limit_frac", "dt_typical_s", "mass_first_kg", "mass_last_kg",
           "mass_exact", "outside_per_snapshot", "snapshots"]


def label(mu):
    return f"{mu:g}"


def yaml_num(x):
    """A number YAML 1.1 reads as a float (always a dot and a signed exponent)."""
    return f"{x:.6e}"


def is_implicit(mu):
    return mu >= IMPLICIT_FROM


def implicit_steps(mu, c):
    """Acoustic steps (courant x 0.95 h / c, Wendland C2) to cover K_IMPLICIT relaxation times at c."""
    return K_IMPLICIT * mu / (RHO_FLUID * c * c) / (COURANT * 0.948 * H / c)


def sound_speed(mu):
    if not is_implicit(mu) or implicit_steps(mu, C) <= MAX_STEPS:
        return C
    return C_IMPLICIT


def t_end_for(mu):
    """End time. Explicit runs: t = min(T_MAX, max(K R^2 rho/mu, K_P mu/(rho c^2))); if t needs more than
    MAX_STEPS viscous-limited steps: t = MAX_STEPS steps where that still covers half a relaxation time
    (the run shows the decay towards the incompressible speed), else the viscous time alone (relaxation is
    out of reach; the run shows the compressible plateau). Implicit runs (mu >= IMPLICIT_FROM): K_IMPLICIT
    relaxation times mu/(rho c^2) at c = C_IMPLICIT (the step is then the acoustic CFL step)."""
    if is_implicit(mu):
        c = sound_speed(mu)
        return K_IMPLICIT * mu / (RHO_FLUID * c * c)
    t_visc = K_VISCOUS * R * R * RHO_FLUID / mu
    tau = mu / (RHO_FLUID * C * C)
    t = min(T_MAX, max(t_visc, K_PRESSURE * tau))
    t_budget = MAX_STEPS * COURANT * VISC_LIMIT * H * H * RHO_FLUID / mu
    if t <= t_budget:
        return t
    return t_budget if t_budget >= 0.5 * tau else min(t_visc, t_budget)


def extra_settings(mu):
    """Scene overrides beyond viscosity, end time and cadence: implicit viscosity and its sound speed."""
    if not is_implicit(mu):
        return []
    extra = ["physics.laminar_viscosity.implicit=true"]
    if sound_speed(mu) != C:
        extra += [f"materials.{i}.eos.sound_speed={yaml_num(sound_speed(mu))}" for i in range(3)]
    return extra


def sph_command(mu, t_end, outdir, launcher, scene=SCENE, sph=SPH, extra=()):
    sets = [f"materials.{i}.viscosity={yaml_num(mu)}" for i in range(3)]
    sets += [f"time.end={yaml_num(t_end)}", f"output.every_time={yaml_num(t_end / 5.0)}"]
    cmd = list(launcher) + [sph, scene, "--output", outdir, "--quiet"]
    for s in list(sets) + list(extra):
        cmd += ["--set", s]
    return cmd


def stokes_command(mu, outdir, launcher, sph=SPH):
    """The Stokes integrator's t = 0 solve (and one Euler step) of the blob at viscosity mu. The step ends
    at t = mu x 2e-4 s/(Pa s) (1 s at 5e3 Pa s), so the particles move the same 1e-9 m at every mu."""
    sets = [f"materials.{i}.viscosity={yaml_num(mu)}" for i in range(3)]
    sets += ["time.max_steps=1", f"time.end={yaml_num(mu * 2.0e-4)}", f"time.stokes.tolerance={yaml_num(STOKES_TOLERANCE)}",
             "time.stokes.advection=euler"]
    cmd = list(launcher) + [sph, STOKES_SCENE, "--output", outdir, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    return cmd


def analyse_stokes_run(rundir, mu):
    """The row of a Stokes-integrator run: the t = 0 max fluid speed (the first snapshot) against the FE's."""
    s = read_snapshot(snapshot_paths(rundir)[0])
    speed = np.sqrt((s.vel[:, :2] ** 2).sum(axis=1))
    blob = s.material == 1
    v = float(speed.max())
    vc = float(-np.average(s.vel[blob, 1], weights=s.mass[blob]))  # the blob's mean sinking speed
    x, y = s.pos[:, 0], s.pos[:, 1]
    outside = int(np.count_nonzero((x < 0.0) | (x > L) | (y < 0.0) | (y > L)))
    return {"mu_Pa_s": mu, "integrator": "stokes (t = 0)", "viscosity_step": "stokes", "t_end_s": s.time,
            "v_max_overall_m_s": v, "v_mean_m_s": v, "v_std_m_s": 0.0, "v_plateau_m_s": v, "settled": "yes",
            "rise_last20_pct": float("nan"), "t90_s": 0.0, "t_phase_end_s": 0.0, "phase_end": "t = 0 solve",
            "v_centroid_m_s": vc, "centroid_drop_m": 0.0, "Re": RHO_FLUID * v * R / mu, "limit": "stokes flow speed",
            "limit_frac": 1.0, "dt_typical_s": None, "mass_first_kg": math.fsum(s.mass),
            "mass_last_kg": math.fsum(s.mass), "mass_exact": "yes", "outside_per_snapshot": str(outside),
            "snapshots": 1, "steps": 0, "sound_speed_m_s": None}


def reused_rows(md_path, below):
    """The inertial rows (mu < below) of an earlier sweep.md table, as rows of this sweep (status "reused")."""
    rows = []
    head = None
    for line in open(md_path):
        if not line.startswith("|") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if head is None:
            head = cells
            continue
        r = dict(zip(head, cells))
        mu = float(r["mu [Pa s]"])
        if mu >= below or r["status"] != "ok":
            continue
        phase = r["sinking phase [s]"].split(" ")
        limit = r["step limit (share)"].split(" (")
        rows.append({"mu_Pa_s": mu, "status": "ok", "integrator": "inertial, reused from " + os.path.basename(md_path),
                     "viscosity_step": r["viscosity"], "sound_speed_m_s": float(r["c [m/s]"]),
                     "t_end_s": float(r["t_end [s]"]), "steps": int(r["steps"]), "wall_s": float(r["wall [s]"]),
                     "v_mean_m_s": float(r["v mean [m/s]"]), "v_std_m_s": float(r["v std [m/s]"]),
                     "settled": r["settled"], "rise_last20_pct": float(r["rise last 20% [%]"]),
                     "t90_s": float(phase[0]), "t_phase_end_s": float(phase[2]),
                     "phase_end": r["sinking phase [s]"].split("(", 1)[1].rstrip(")"),
                     "v_centroid_m_s": float(r["v centroid [m/s]"]), "Re": float(r["Re"]),
                     "limit": limit[0], "limit_frac": float(limit[1].split(" ")[0]) / 100.0,
                     "dt_typical_s": float(r["dt [s]"]), "outside_per_snapshot": r["outside [0,L]^2 per snapshot"],
                     "mass_first_kg": float(r["mass first = last [kg]"].split(" = ")[0]),
                     "mass_last_kg": float(r["mass first = last [kg]"].split(" = ")[1].split(":")[0]),
                     "mass_exact": r["mass first = last [kg]"].rsplit(" ", 1)[1]})
    return rows


def read_timeseries(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            p = line.strip().split(",")
            rows.append((float(p[1]), float(p[2]), p[4].strip(), float(p[5])))
    if not rows:
        raise ValueError(f"{path}: no steps")
    t, dt, name, v = zip(*rows)
    return np.array(t), np.array(dt), list(name), np.array(v)


def snapshot_checks(rundir):
    """Blob centroid height per snapshot, first/last total mass, fluid particles outside [0, L]^2."""
    files = snapshot_paths(rundir)
    times, yc, outside, masses = [], [], [], []
    for name in files:
        s = read_snapshot(name)
        x, y = s.pos[:, 0], s.pos[:, 1]
        out = (x < 0.0) | (x > L) | (y < 0.0) | (y > L)
        outside.append(int(np.count_nonzero(out)))
        blob = s.material == 1
        times.append(s.time)
        yc.append(float(np.mean(y[blob])) if np.any(blob) else float("nan"))
        masses.append(s.mass)
    return np.array(times), np.array(yc), outside, masses


def analyse_run(rundir, mu):
    """The row of sweep.csv for one finished run directory."""
    row = {"mu_Pa_s": mu}
    t, dt, names, v = read_timeseries(os.path.join(rundir, "timeseries.csv"))
    err = read_errors(os.path.join(rundir, "errors.yaml")) if os.path.exists(os.path.join(rundir, "errors.yaml")) else {}
    row["steps"] = len(t)
    row["t_end_s"] = t[-1]
    row["wall_s"] = float(err.get("wall_time_s", "nan"))
    row["v_max_overall_m_s"] = float(np.max(v))
    # how the run was made, from the command line at the top of its run.log
    command = open(os.path.join(rundir, "run.log")).readline() if os.path.exists(os.path.join(rundir, "run.log")) else ""
    row["viscosity_step"] = "implicit" if "laminar_viscosity.implicit=true" in command else "explicit"
    speeds = [float(a.split("=", 1)[1]) for a in command.split() if a.startswith("materials.0.eos.sound_speed=")]
    row["sound_speed_m_s"] = speeds[-1] if speeds else C
    st, yc, outside, masses = snapshot_checks(rundir)
    # end of the sinking phase: the blob centroid 2 R above the floor, or the end of the run
    t_stop, row["phase_end"] = t[-1], "end of run"
    below = np.nonzero(yc <= 2.0 * R)[0]
    if below.size and below[0] > 0:
        k = below[0]
        f = (yc[k - 1] - 2.0 * R) / (yc[k - 1] - yc[k])
        t_stop, row["phase_end"] = st[k - 1] + f * (st[k] - st[k - 1]), "blob 2R above floor"
    win = t <= t_stop
    tw, vw, dtw = t[win], v[win], dt[win]
    last = tw >= 0.9 * t_stop
    v_plateau = float(np.average(vw[last], weights=dtw[last]))
    # phase start: the time after which v_max stays within 10 % of the plateau (an overshoot, as at high
    # mu, is thus left out), if that leaves >= 20 % of the window; else the first time v_max >= 90 %
    out_of_band = np.nonzero(np.abs(vw - v_plateau) > 0.1 * v_plateau)[0]
    t_settle = tw[out_of_band[-1] + 1] if out_of_band.size and out_of_band[-1] + 1 < len(tw) else tw[0]
    if not out_of_band.size or t_settle <= 0.8 * t_stop:
        t90, row["settled"] = float(t_settle), "yes"
    else:
        t90, row["settled"] = float(tw[np.argmax(vw >= 0.9 * v_plateau)]), "NO"
    ph = tw >= t90
    mean = float(np.average(vw[ph], weights=dtw[ph]))
    std = float(math.sqrt(np.average((vw[ph] - mean) ** 2, weights=dtw[ph])))
    # rise of v_max over the last 20 % of the window: mean(80-100 %) vs mean(60-80 %)
    a = (tw >= 0.6 * t_stop) & (tw < 0.8 * t_stop)
    b = tw >= 0.8 * t_stop
    rise = 100.0 * (np.average(vw[b], weights=dtw[b]) / np.average(vw[a], weights=dtw[a]) - 1.0) if a.any() and b.any() else float("nan")
    row.update(v_mean_m_s=mean, v_std_m_s=std, v_plateau_m_s=v_plateau, rise_last20_pct=rise, t90_s=t90,
               t_phase_end_s=t_stop, Re=RHO_FLUID * mean * R / mu)
    # blob centroid speed between the first and the last snapshot inside the phase
    inph = np.nonzero((st >= t90) & (st <= t_stop + 1e-15))[0]
    if inph.size >= 2:
        i0, i1 = inph[0], inph[-1]
        row["v_centroid_m_s"] = (yc[i0] - yc[i1]) / (st[i1] - st[i0])
    else:
        row["v_centroid_m_s"] = float("nan")
    row["centroid_drop_m"] = float(yc[0] - yc[-1])
    count = Counter(names)
    name, n = count.most_common(1)[0]
    row.update(limit=name, limit_frac=n / len(names), dt_typical_s=float(np.median(dt)))
    m0, m1 = math.fsum(masses[0]), math.fsum(masses[-1])
    row.update(mass_first_kg=m0, mass_last_kg=m1,
               mass_exact="yes" if (m0 == m1 and np.array_equal(masses[0], masses[-1])) else "NO",
               outside_per_snapshot=" ".join(str(c) for c in outside), snapshots=len(st))
    return row


def collect(out, mus):
    rows = []
    for mu in mus:
        rundir = os.path.join(out, "mu_" + label(mu))
        status_file = os.path.join(rundir, "status.txt")
        status = open(status_file).read().strip() if os.path.exists(status_file) else "rc=?"
        try:
            log = os.path.join(rundir, "run.log")
            command = open(log).readline() if os.path.exists(log) else ""
            if STOKES_SCENE in command:
                row = analyse_stokes_run(rundir, mu)
            else:
                row = analyse_run(rundir, mu)
                row["integrator"] = "inertial"
            cpu = os.path.join(rundir, "cpu_s.txt")
            row["cpu_s"] = float(open(cpu).read()) if os.path.exists(cpu) else float("nan")
            if not os.path.exists(os.path.join(rundir, "errors.yaml")):
                status += " (no errors.yaml: run did not finish)"
            row["status"] = "ok" if status == "rc=0" else status
        except Exception as exc:  # a failed or missing run is recorded, not fatal
            row = {"mu_Pa_s": mu, "status": f"{status}; not analysed: {exc}"}
        rows.append(row)
    return rows


def add_reference(rows):
    """v mu and its ratio to the FE Stokes solution's v_max mu, per row."""
    for r in rows:
        if isinstance(r.get("v_mean_m_s"), float):
            r["v_mu_Pa_m"] = r["v_mean_m_s"] * r["mu_Pa_s"]
            r["v_over_fe"] = r["v_mu_Pa_m"] / FE_V_MU
    return rows


def fmt(value, spec=".3g"):
    if isinstance(value, float):
        return "nan" if math.isnan(value) else format(value, spec)
    return "" if value is None else str(value)


def write_tables(out, rows):
    with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([fmt(r.get(c), ".10g") for c in COLUMNS])
    head = [("mu [Pa s]", "mu_Pa_s", ".3g"), ("status", "status", ""), ("integrator", "integrator", ""),
            ("v mu [Pa m]", "v_mu_Pa_m", ".4g"), ("v / FE Stokes", "v_over_fe", ".4f"), ("CPU [s]", "cpu_s", ".1f"),
            ("viscosity", "viscosity_step", ""),
            ("c [m/s]", "sound_speed_m_s", ".3g"), ("t_end [s]", "t_end_s", ".3g"),
            ("steps", "steps", ""), ("wall [s]", "wall_s", ".1f"), ("v mean [m/s]", "v_mean_m_s", ".4g"),
            ("v std [m/s]", "v_std_m_s", ".2g"), ("settled", "settled", ""),
            ("rise last 20% [%]", "rise_last20_pct", ".2f"),
            ("sinking phase [s]", None, ""), ("v centroid [m/s]", "v_centroid_m_s", ".3g"),
            ("Re", "Re", ".3g"), ("step limit (share)", None, ""), ("dt [s]", "dt_typical_s", ".3g"),
            ("mass first = last [kg]", None, ""), ("outside [0,L]^2 per snapshot", "outside_per_snapshot", "")]
    lines = ["# Sinking blob: viscosity sweep", "",
             "v = max fluid speed from timeseries.csv; mean and std are time-weighted over the sinking phase: "
             "from the time after which v stays within 10 % of its plateau (settled: yes; the plateau = mean "
             "of v over the last 10 % of the window), else from the first time v reaches 90 % of it (settled: NO), "
             "to the end of the run or to the blob centroid 2 R above the floor; rise = mean v over the last "
             "20 % of the window against the 20 % before it; Re = rho_fluid v R / mu with rho_fluid = 1000 kg/m^2, R = 1.5e-4 m; "
             "v centroid = the blob centroid's sinking speed between the phase's first and last snapshots. "
             "Stokes rows: v = the max fluid speed of the t = 0 solve, v centroid = the blob's mean sinking speed "
             f"there. v / FE Stokes = v mu / {FE_V_MU:.4g} Pa m (the finite-element Stokes solution's v_max mu, "
             "sph.stokes_reference). CPU = user + system seconds of the run's processes (all ranks).", "",
             "| " + " | ".join(h for h, _, _ in head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = []
        for h, key, spec in head:
            if "t90_s" not in r and key not in ("mu_Pa_s", "status"):
                cells.append("")
            elif h.startswith("sinking phase"):
                cells.append(f"{r['t90_s']:.3g} - {r['t_phase_end_s']:.3g} ({r['phase_end']})")
            elif h.startswith("step limit"):
                cells.append(f"{r['limit']} ({100 * r['limit_frac']:.0f} %)")
            elif h.startswith("mass"):
                cells.append(f"{r['mass_first_kg']:.10g} = {r['mass_last_kg']:.10g}: {r['mass_exact']}")
            else:
                cells.append(fmt(r.get(key), spec) if spec else fmt(r.get(key)))
        lines.append("| " + " | ".join(cells) + " |")
    with open(os.path.join(out, "sweep.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def run_one(mu, out, ranks, mpirun, stokes=False):
    rundir = os.path.join(out, "mu_" + label(mu))
    os.makedirs(rundir, exist_ok=True)
    launcher = mpirun.split() + ["-np", str(ranks)]
    if stokes:
        cmd = stokes_command(mu, rundir, launcher)
        print(f"[{time.strftime('%H:%M:%S')}] mu = {mu:g} Pa s: Stokes t = 0 solve -> {rundir}", flush=True)
    else:
        t_end = t_end_for(mu)
        cmd = sph_command(mu, t_end, rundir, launcher, extra=extra_settings(mu))
        print(f"[{time.strftime('%H:%M:%S')}] mu = {mu:g} Pa s: t_end = {t_end:.4g} s -> {rundir}", flush=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = time.time()
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(os.path.join(rundir, "run.log"), "w") as log:
        st = os.stat(SPH)
        log.write(" ".join(cmd) + f"\n# {SPH}: {st.st_size} bytes, modified {time.ctime(st.st_mtime)}\n")
        log.flush()
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
    done = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(os.path.join(rundir, "cpu_s.txt"), "w") as f:
        f.write("%.2f\n" % (done.ru_utime + done.ru_stime - used.ru_utime - used.ru_stime))
    with open(os.path.join(rundir, "status.txt"), "w") as f:
        f.write(f"rc={rc}\n")
    tail = open(os.path.join(rundir, "run.log")).read().strip().splitlines()[-2:]
    print(f"    rc = {rc}, {time.time() - start:.1f} s wall; " + " | ".join(tail), flush=True)


def main():
    ap = argparse.ArgumentParser(prog="python3 -m sph.blob_sweep", description=__doc__.splitlines()[0])
    ap.add_argument("--viscosities", type=float, nargs="+", default=DEFAULT_MUS, help="Pa s")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--out", default="output/blob_sweep")
    ap.add_argument("--mpirun", default="mpirun --oversubscribe", help="launcher before -np N")
    ap.add_argument("--collect-only", action="store_true", help="only build sweep.csv/sweep.md from OUT")
    ap.add_argument("--stokes-from", type=float, default=STOKES_FROM,
                    help="Pa s: from this viscosity on, the Stokes integrator's t = 0 solve (default %(default)g)")
    ap.add_argument("--reuse-inertial", metavar="SWEEP_MD",
                    help="take the inertial rows (mu < --stokes-from) from this earlier sweep.md instead of running")
    ap.add_argument("--plan", type=float, metavar="MU",
                    help="print 'label t_end every_time [key=value ...]' (the extra overrides) for MU and exit")
    args = ap.parse_args()
    if args.plan is not None:
        t = t_end_for(args.plan)
        print(label(args.plan), yaml_num(t), yaml_num(t / 5.0), *extra_settings(args.plan))
        return
    os.makedirs(args.out, exist_ok=True)
    reused = reused_rows(args.reuse_inertial, args.stokes_from) if args.reuse_inertial else []
    reused_mus = {label(r["mu_Pa_s"]) for r in reused}
    if not args.collect_only:
        for mu in args.viscosities:
            if label(mu) not in reused_mus:
                run_one(mu, args.out, args.ranks, args.mpirun, stokes=mu >= args.stokes_from)
    # tabulate the requested viscosities and any other run already in OUT (a partial rerun keeps the rest)
    found = []
    for name in os.listdir(args.out):
        try:
            found.append(float(name[3:])) if name.startswith("mu_") and os.path.isdir(os.path.join(args.out, name)) else None
        except ValueError:
            pass
    mus = sorted({label(m): m for m in list(args.viscosities) + found if label(m) not in reused_mus}.values())
    rows = sorted(collect(args.out, mus) + reused, key=lambda r: r["mu_Pa_s"])
    write_tables(args.out, add_reference(rows))


if __name__ == "__main__":
    main()
