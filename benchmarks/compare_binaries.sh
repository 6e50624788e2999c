#!/usr/bin/env bash
# compare_binaries.sh: the throughput of two solver binaries on the same scenes, runs interleaved
# (A, B, A, B, ...) so that the machine's load affects both alike; prints each run and the ratio of
# the medians (B over A) of particle-steps per second. For "no slower than before" checks of a change.
#
# usage: bash benchmarks/compare_binaries.sh BINARY_A BINARY_B [REPEATS]   (REPEATS default 3)
# environment: RANKS (default 1), OUT (run folders, default output/compare_binaries)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
A="${1:?binary A}"; B="${2:?binary B}"; REPEATS="${3:-3}"
RANKS="${RANKS:-1}"; OUT="${OUT:-output/compare_binaries}"
if [[ "$(id -u)" == 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# scene | overrides: the 1e5 2D box (full gas physics), the Sod tube at 40 000 particles, the 40 x 40 cavity
SCENES=(
  "benchmarks/scenes/box_2d.yaml|--set time.max_steps=20"
  "cases/sod_cubic_spline.yaml|--set initial_conditions.lattices.0.spacing=0.00001875 --set initial_conditions.lattices.1.spacing=0.000075 --set smoothing_length.value=0.00015 --set time.dt=0.000025 --set time.end=0.0025"
  "cases/cavity_adami_morris.yaml|--set time.max_steps=1000"
)
mkdir -p "$OUT"
rate() { python3 -c "import sys,yaml; print(yaml.safe_load(open(sys.argv[1]))['particle_steps_per_s'])" "$1/errors.yaml" 2>/dev/null ||
         grep '^particle_steps_per_s:' "$1/errors.yaml" | awk '{print $2}'; }
printf '%-28s %-4s %-3s %14s\n' scene bin run particle-steps/s
for entry in "${SCENES[@]}"; do
  scene="${entry%%|*}"; overrides="${entry#*|}"; name="$(basename "$scene" .yaml)"
  ra=(); rb=()
  for ((k = 1; k <= REPEATS; ++k)); do
    for which in A B; do
      bin="$A"; [[ $which == B ]] && bin="$B"
      dir="$OUT/${name}_${which}_$k"
      # shellcheck disable=SC2086
      mpirun --oversubscribe -np "$RANKS" "$bin" "$scene" --output "$dir" $overrides --set output.every_time=0 \
        --set output.initial=false > "$dir.log" 2>&1 || { echo "run failed: $dir.log"; tail -3 "$dir.log"; exit 1; }
      r="$(rate "$dir")"
      printf '%-28s %-4s %-3s %14s\n' "$name" "$which" "$k" "$r"
      if [[ $which == A ]]; then ra+=("$r"); else rb+=("$r"); fi
    done
  done
  python3 - "$name" "${ra[*]}" "${rb[*]}" <<'PY'
import statistics, sys
name, a, b = sys.argv[1], [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
ma, mb = statistics.median(a), statistics.median(b)
print(f"{name}: median A {ma:.4g}, B {mb:.4g} particle-steps/s; B/A = {mb / ma:.3f}")
PY
done
