#!/usr/bin/env bash
# implicit_viscosity_benchmark.sh: the speed-accuracy trade of the implicit viscosity: the sinking blob at
# mu = 1 Pa s, c = 5 m/s (cases/blob_sinking.yaml) to t = 8e-4 s with explicit viscosity (the viscous
# limit sets the step) and with laminar_viscosity.implicit (the acoustic CFL sets it), same ranks.
#
# usage: bash benchmarks/implicit_viscosity_benchmark.sh [RANKS]     (default 2)
#
# Prints and writes to benchmarks/results/implicit_viscosity.md, per run: particles, steps, wall time,
# particle-steps/s, pairs/s, peak memory, conjugate-gradient iterations, and the final max fluid speed and
# mean blob velocity; then the speed-up and the relative difference of the two answers.
# environment: SPH (default build/sph), MPIRUN (default "mpirun --oversubscribe"), OUT (default
#              output/implicit_viscosity_benchmark). The build must be Release.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}"   # the package python/sph, installed or not
RANKS="${1:-2}"
SPH="${SPH:-build/sph}"
MPIRUN="${MPIRUN:-mpirun --oversubscribe}"
OUT="${OUT:-output/implicit_viscosity_benchmark}"
RESULTS=benchmarks/results/implicit_viscosity.md
[[ -x "$SPH" ]] || { echo "implicit_viscosity_benchmark.sh: no solver at $SPH (build it: bash tools/build.sh)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
common=(--quiet --set time.end=8.0e-4 --set output.every_time=0 --set output.initial=false)
for i in 0 1 2; do common+=(--set "materials.$i.viscosity=1.0e+00"); done
rm -rf "$OUT"
for mode in explicit implicit; do
  flag=false; [[ $mode == implicit ]] && flag=true
  $MPIRUN -np "$RANKS" "$SPH" cases/blob_sinking.yaml --output "$OUT/$mode" "${common[@]}" \
    --set "physics.laminar_viscosity.implicit=$flag" > "$OUT.$mode.log" 2>&1 ||
    { cat "$OUT.$mode.log"; exit 1; }
done
python3 - "$OUT" "$RANKS" "$RESULTS" <<'PY'
import glob, os, sys
import numpy as np
from sph.run_summary import read_errors
from sph.snapshot import read_snapshot
out, ranks, results = sys.argv[1], sys.argv[2], sys.argv[3]
rows = {}
for mode in ("explicit", "implicit"):
    err = read_errors(os.path.join(out, mode, "errors.yaml"))
    snap = read_snapshot(sorted(glob.glob(os.path.join(out, mode, "snapshot_*.h5")))[-1])
    speed = float(np.linalg.norm(snap.vel, axis=1).max())
    blob = float(snap.vel[snap.material == 1, 1].mean())
    log = open(out + "." + mode + ".log").read()
    cg = [l.split(":", 1)[1].strip() for l in log.splitlines() if l.startswith("implicit viscosity:")]
    rows[mode] = dict(err=err, speed=speed, blob=blob, cg=cg[0] if cg else "-")
e, i = rows["explicit"], rows["implicit"]
def f(r, key):
    value = r["err"].get(key, "nan")
    try:
        return f"{float(value):.4g}"
    except ValueError:
        return value
lines = ["# Implicit against explicit viscosity: the sinking blob at 1 Pa s", "",
         f"bash benchmarks/implicit_viscosity_benchmark.sh {ranks}: cases/blob_sinking.yaml, mu = 1 Pa s, c = 5 m/s, "
         f"t = 8e-4 s (20 pressure-relaxation times), {ranks} rank(s).", "",
         "| quantity | explicit | implicit |", "|---|---|---|"]
for label, key in (("particles", "particles"), ("steps", "steps"), ("wall time [s]", "wall_time_s"),
                   ("particle-steps/s", "particle_steps_per_s"), ("pairs/s", "pairs_per_s"),
                   ("peak memory per rank [MiB]", "peak_memory_mib"), ("smallest stability limit [s]", "smallest_stability_limit")):
    lines.append(f"| {label} | {f(e, key)} | {f(i, key)} |")
lines.append(f"| conjugate-gradient iterations | - | {i['cg']} |")
lines.append(f"| final max fluid speed [m/s] | {e['speed']:.6e} | {i['speed']:.6e} |")
lines.append(f"| final mean blob velocity v_y [m/s] | {e['blob']:.6e} | {i['blob']:.6e} |")
speedup = float(f(e, "wall_time_s")) / float(f(i, "wall_time_s"))
lines += ["", f"speed-up (wall time explicit / implicit): {speedup:.1f}; relative difference of the max speed "
          f"{abs(i['speed'] - e['speed']) / e['speed']:.2e}, of the blob velocity {abs(i['blob'] - e['blob']) / abs(e['blob']):.2e}"]
text = "\n".join(lines) + "\n"
open(results, "w").write(text)
print(text + f"wrote {results}")
PY
