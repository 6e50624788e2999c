# sod_benchmark.sh: time the cubic-spline Sod scene scaled to ~PARTICLES particles for a fixed number of steps on 1 and 2 ranks.
#
# usage: bash benchmarks/sod_benchmark.sh [PARTICLES]      (default 40000)
#
# The scene cases/sod_cubic_spline.yaml (400 particles) is scaled by f = PARTICLES / 400: both lattice
# spacings, the smoothing length h and the fixed step dt are divided by f (f = 100 by default), and
# time.end = STEPS * dt so that exactly STEPS steps are run (STEPS = 200 unless set in the environment).
# Runs use output.every_time=0, output.initial=false and --quiet, so the only file I/O inside the timed
# loop is the final snapshot (the solver always writes it). Each run prints, from its errors.yaml:
# particles, steps, wall time, particle-steps/s, pairs/s, time in exchange, peak memory per rank;
# then the parallel efficiency t1 / (2 t2). The figures go to benchmarks/results/sod_benchmark.md.
#
# environment: STEPS (default 200), SPH (default build/sph), MPIRUN (default "mpirun --oversubscribe"),
#              OUT (run folders, default output/sod_benchmark). The build must be Release.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}"   # the package python/sph, installed or not
PARTICLES="${1:-40000}"
STEPS="${STEPS:-200}"
SPH="${SPH:-build/sph}"
MPIRUN="${MPIRUN:-mpirun --oversubscribe}"
OUT="${OUT:-output/sod_benchmark}"
SCENE=cases/sod_cubic_spline.yaml
RESULTS=benchmarks/results/sod_benchmark.md

if [[ ! "$PARTICLES" =~ ^[0-9]+$ ]] || (( PARTICLES < 400 )); then
  echo "sod_benchmark.sh: PARTICLES must be an integer >= 400 (got '$PARTICLES')" >&2; exit 2
fi
[[ -x "$SPH" ]] || { echo "sod_benchmark.sh: no solver at $SPH (build it: cmake --build build -j2)" >&2; exit 2; }
if [[ -f build/CMakeCache.txt ]] && ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' build/CMakeCache.txt; then
  echo "sod_benchmark.sh: warning: build/ is not a Release build; timings are not representative" >&2
fi
if [[ "$(id -u)" == 0 ]]; then  # Open MPI refuses root without these
  export OMPI_ALLOW_RUN_AS_ROOT="${OMPI_ALLOW_RUN_AS_ROOT:-1}" OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}"
fi

# Scaled parameters, from the scene's base values (spacings 0.001875 / 0.0075 m, h 0.015 m, dt 0.0025 s).
read -r FACTOR S0 S1 H DT TEND < <(python3 - "$PARTICLES" "$STEPS" <<'EOF'
import sys
n, steps = int(sys.argv[1]), int(sys.argv[2])
f = n / 400.0
dt = 0.0025 / f
print(repr(f), repr(0.001875 / f), repr(0.0075 / f), repr(0.015 / f), repr(dt), repr(steps * dt))
EOF
)
SETS=(--set "initial_conditions.lattices.0.spacing=$S0" --set "initial_conditions.lattices.1.spacing=$S1"
      --set "smoothing_length.value=$H" --set "time.dt=$DT" --set "time.end=$TEND"
      --set output.every_time=0 --set output.initial=false)

echo "Sod benchmark: $SCENE scaled by $FACTOR (spacings $S0 / $S1 m, h = $H m, dt = $DT s), $STEPS steps (t_end = $TEND s)"
mkdir -p "$OUT"
for NP in 1 2; do
  rm -rf "$OUT/np$NP" "$OUT/np$NP.log"
  echo "running on $NP rank(s) ..."
  if ! $MPIRUN -np "$NP" "$SPH" "$SCENE" --output "$OUT/np$NP" --quiet "${SETS[@]}" >"$OUT/np$NP.log" 2>&1; then
    echo "sod_benchmark.sh: run on $NP rank(s) failed; last lines of $OUT/np$NP.log:" >&2
    tail -n 3 "$OUT/np$NP.log" >&2
    exit 3
  fi
done

mkdir -p "$(dirname "$RESULTS")"
python3 - "$OUT/np1/errors.yaml" "$OUT/np2/errors.yaml" "$RESULTS" "$PARTICLES" "$STEPS" "$FACTOR" "$H" "$DT" <<'EOF'
import datetime, os, platform, socket, subprocess, sys
from sph.run_summary import read_errors

e1, e2 = read_errors(sys.argv[1]), read_errors(sys.argv[2])
results, target, steps, factor, h, dt = sys.argv[3:9]
rows = [("particles", "particles", "{:d}", int), ("steps", "steps", "{:d}", int),
        ("wall time [s]", "wall_time_s", "{:.3f}", float),
        ("particle-steps/s", "particle_steps_per_s", "{:.4g}", float),
        ("pairs/s", "pairs_per_s", "{:.4g}", float),
        ("time in exchange [s]", "exchange_time_s", "{:.3f}", float),
        ("peak memory per rank [MiB]", "peak_memory_mib", "{:.1f}", float)]
t1, t2 = float(e1["wall_time_s"]), float(e2["wall_time_s"])
eff = t1 / (2.0 * t2)
lines = ["| quantity | 1 rank | 2 ranks |", "|---|---|---|"]
for label, key, spec, conv in rows:
    lines.append("| {} | {} | {} |".format(label, spec.format(conv(e1[key])), spec.format(conv(e2[key]))))
lines.append("| exchange share of wall time | {:.1%} | {:.1%} |".format(
    float(e1["exchange_time_s"]) / t1, float(e2["exchange_time_s"]) / t2))
lines.append("| speed-up t1/t2 | - | {:.2f} |".format(t1 / t2))
lines.append("| parallel efficiency t1/(2 t2) | - | {:.1%} |".format(eff))
table = "\n".join(lines)
print()
print(table)

try:
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip()
except OSError:
    commit, dirty = "unknown", ""
cpu = "unknown"
if os.path.exists("/proc/cpuinfo"):
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
with open(results, "w") as f:
    f.write("# Sod benchmark results (written by benchmarks/sod_benchmark.sh; measured, not edited)\n\n")
    f.write("- date: {} UTC\n".format(datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M:%S")))
    f.write("- host: {} ({}, {} logical cores, {})\n".format(socket.gethostname(), cpu, os.cpu_count(),
                                                            platform.platform()))
    f.write("- commit: {}{}\n".format(commit, " (with uncommitted changes)" if dirty else ""))
    f.write("- scene: cases/sod_cubic_spline.yaml scaled by {} (target {} particles): h = {} m, "
            "dt = {} s, {} steps; output.every_time=0, output.initial=false, --quiet\n".format(
                factor, target, h, dt, steps))
    f.write("- wall time includes the final snapshot write; peak memory is the maximum over ranks\n\n")
    f.write(table + "\n")
print("\nwrote " + results)
EOF
