#!/usr/bin/env bash
# hostile_corpus.sh: runs the `sph` binary on every scene of tests/bad_scenes and on a list of
# hostile command lines (non-regular files, missing files, directories, bad options and --set
# arguments), on 1 and 2 ranks, each under a timeout, and classifies each run:
#   refused  exit 2 with an `sph: error:` line, within --slow seconds (the only good outcome)
#   crash    a signal, exit >= 128, MPI_ABORT, or exit 3 with "run failed on rank"
#   hang     killed by the timeout
#   slow     refused, but after more than --slow seconds
#   accept   exit 0 (the bad input was silently accepted)
#   wrong    any other exit (3 for bad input, 1, ...) or exit 2 without an `sph: error:` line
# It prints the counts per rank count and every case that is not `refused`, and exits 1 when any
# case is not refused (0 otherwise).
#
# usage: tools/hostile_corpus.sh [--sph PATH | --build DIR] [--ranks "1 2"] [--timeout S] [--slow S]
#                                [--jobs N] [--scenes-only | --commands-only] [--verbose]
#   --sph PATH      the binary (default: BUILD/sph, BUILD from --build, else build/)
#   --ranks LIST    rank counts to run (default "1 2"; 1 runs the binary as a singleton)
#   --timeout S     seconds before a run counts as a hang (default 10)
#   --slow S        seconds above which a refusal counts as slow (default 5)
#   --jobs N        cases run at once (default 1; each run spends most of its second starting MPI,
#                   so 4 on 2 cores is about 3x faster, with longer times per case)
#   --verbose       print every case with its outcome and time
set -u

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
sph=""
build="$root/build"
ranks="1 2"
limit=10
slow=5
scenes=1
commands=1
verbose=0
jobs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --sph) sph="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --ranks) ranks="$2"; shift 2 ;;
    --timeout) limit="$2"; shift 2 ;;
    --slow) slow="$2"; shift 2 ;;
    --scenes-only) commands=0; shift ;;
    --commands-only) scenes=0; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    --verbose) verbose=1; shift ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "hostile_corpus.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$sph" ] || sph="$build/sph"
if [ ! -x "$sph" ]; then
  echo "hostile_corpus.sh: no sph binary at '$sph' (build it, or give --sph PATH)" >&2
  exit 2
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Under an mpirun (ctest under mpirun, a batch job) its variables would make the binary join that
# job instead of starting as a singleton: drop them.
for v in $(env | sed -n 's/^\(OMPI_COMM_WORLD[A-Z_]*\|OMPI_MCA_ess[A-Z_]*\|OMPI_MCA_orte[A-Z_]*\|OMPI_MCA_pmix[A-Z_]*\|PMIX_[A-Z_]*\)=.*/\1/p'); do
  unset "$v"
done

work="$(mktemp -d "${TMPDIR:-/tmp}/hostile_corpus.XXXXXX")"
cleanup() { rm -rf "$work"; }
trap cleanup EXIT

# Inputs the command lines refer to.
good="$root/cases/sod_cubic_spline.yaml"
mkfifo "$work/fifo.yaml"
ln -s /dev/zero "$work/link_to_dev_zero.yaml"
mkdir "$work/empty_dir"
{ cat "$good"; head -c $((17 * 1024 * 1024)) /dev/zero | tr '\0' '#'; echo; } > "$work/oversized.yaml"
printf 'scene: x\n' > "$work/not_a_snapshot.h5"

# name|argument list (bash words; $good, $work and $sph expand). A good scene with a bad option
# ends at t = 0.005 s, so an accept is quick.
short="--set time.end=0.005"
command_cases=(
  "no_arguments|"
  "missing_scene_file|/nonexistent_dir/no_such_scene.yaml"
  "directory_as_scene|$root/tests/bad_scenes"
  "dev_null_as_scene|/dev/null"
  "dev_zero_as_scene|/dev/zero"
  "dev_urandom_as_scene|/dev/urandom"
  "fifo_without_writer_as_scene|$work/fifo.yaml"
  "symlink_to_dev_zero_as_scene|$work/link_to_dev_zero.yaml"
  "oversized_scene_17_MiB|$work/oversized.yaml"
  "binary_file_as_scene|$sph"
  "empty_output|$good $short --output ''"
  "output_without_value|$good $short --output"
  "output_below_a_regular_file|$good $short --output $good/run"
  "unknown_set_key|$good $short --set time.frobnicate=1"
  "set_without_equals|$good $short --set time.end"
  "set_without_key|$good $short --set =1"
  "set_unclosed_list|$good $short --set 'time.end=[0.1'"
  "set_quoted_number|$good $short --set 'time.end=\"0.005\"'"
  "set_alias|$good $short --set 'materials=&a [*a]'"
  "set_anchor|$good $short --set 'time.end=&a 0.005'"
  "set_second_document|$good $short --set 'time.end=0.005
---
x: 1'"
  "set_overflowing_number|$good $short --set time.end=1e400"
  "set_subnormal_end_time|$good $short --set time.end=4.9e-324"
  "set_subnormal_smoothing_length|$good $short --set smoothing_length.value=4.9e-324"
  "set_below_a_scalar|$good $short --set dimension.x=1"
  "set_list_index_out_of_range|$good $short --set initial_conditions.lattices.99.spacing=1"
  "set_invalid_utf8|$good $short --set $'scene=bad\\xff\\xfe'"
  "set_without_value|$good $short --set"
  "empty_restart|$good $short --restart ''"
  "restart_missing|$good $short --restart /nonexistent_dir/snapshot_0000.h5"
  "restart_dev_zero|$good $short --restart /dev/zero"
  "restart_fifo|$good $short --restart $work/fifo.yaml"
  "restart_empty_directory|$good $short --restart $work/empty_dir"
  "restart_not_hdf5|$good $short --restart $work/not_a_snapshot.h5"
  "ic_file_fifo|$good $short --set 'initial_conditions={builder: file, file: $work/fifo.yaml}'"
  "ic_file_dev_zero|$good $short --set 'initial_conditions={builder: file, file: /dev/zero}'"
  "ic_file_directory|$good $short --set 'initial_conditions={builder: file, file: $work/empty_dir}'"
  "wall_time_negative|$good $short --wall-time -1"
  "wall_time_not_a_number|$good $short --wall-time abc"
  "wall_time_nan|$good $short --wall-time nan"
  "wall_time_empty|$good $short --wall-time ''"
  "unknown_option|$good $short --frobnicate"
  "two_scene_files|$good $good $short"
)

mkdir "$work/results"
serial=0

# run_case NAME RANKS ARGS...: one run, its outcome written to results/SERIAL as
# "ranks|outcome|name|exit|seconds|first line of the message".
run_case() {
  local name="$1" np="$2" id="$3"
  shift 3
  local dir="$work/case_$id"
  mkdir "$dir"
  local launcher=()
  [ "$np" -gt 1 ] && launcher=(mpirun --oversubscribe -np "$np")
  local t0 t1 rc
  t0=$(date +%s.%N)
  timeout -k 3 "$limit" "${launcher[@]}" "$sph" --quiet --output "$dir/out" "$@" </dev/null >"$dir/stdout" 2>"$dir/stderr"
  rc=$?
  t1=$(date +%s.%N)
  local seconds outcome first
  seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then outcome=hang
  elif [ "$rc" -eq 0 ]; then outcome=accept
  elif [ "$rc" -ge 128 ] || grep -aqE "run failed on rank|MPI_ABORT was invoked|exited on signal|Segmentation fault|core dumped" "$dir/stderr"; then
    outcome=crash
  elif [ "$rc" -eq 2 ] && grep -aq "sph: error:" "$dir/stderr"; then
    if awk -v s="$seconds" -v l="$slow" 'BEGIN { exit !(s > l) }'; then outcome=slow; else outcome=refused; fi
  else outcome=wrong
  fi
  first="$(grep -a -m1 "sph: " "$dir/stderr" | tr -d '\r' | cut -c1-220)"
  [ -n "$first" ] || first="$(head -c 600 "$dir/stderr" | tr '\n\r' '  ' | cut -c1-220)"
  printf '%s|%s|%s|%s|%s|%s\n' "$np" "$outcome" "$name" "$rc" "$seconds" "$first" >"$work/results/$id"
  rm -rf "$dir"
}

# start_case NAME RANKS ARGS...: run_case in the background, at most --jobs at once.
start_case() {
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  serial=$((serial + 1))
  local name="$1" np="$2"
  shift 2
  run_case "$name" "$np" "$(printf '%05d' "$serial")" "$@" &
}

# The script's --quiet --output come first, so that a case's own options (an empty --output, an
# option without its value at the end) are what the binary sees last.
for np in $ranks; do
  if [ "$scenes" -eq 1 ]; then
    for scene in "$root"/tests/bad_scenes/*.yaml; do
      start_case "$(basename "$scene")" "$np" "$scene"
    done
  fi
  if [ "$commands" -eq 1 ]; then
    for entry in "${command_cases[@]}"; do
      name="${entry%%|*}"
      args="${entry#*|}"
      eval "words=($args)"
      start_case "$name" "$np" "${words[@]}"
    done
  fi
done

wait

declare -A count
failures=()
total=0
for result in "$work"/results/*; do
  IFS='|' read -r np outcome name rc seconds first <"$result"
  count["$np,$outcome"]=$((${count["$np,$outcome"]:-0} + 1))
  total=$((total + 1))
  [ "$outcome" = refused ] || failures+=("np$np $outcome $name (exit $rc, $seconds s): $first")
  [ "$verbose" -eq 0 ] || printf 'np%s %-8s %6s s  %s: %s\n' "$np" "$outcome" "$seconds" "$name" "$first"
done

for np in $ranks; do
  line="np$np:"
  for outcome in refused crash hang slow accept wrong; do
    line+=" $outcome ${count["$np,$outcome"]:-0}"
  done
  echo "$line"
done
if [ ${#failures[@]} -gt 0 ]; then
  echo "not refused (${#failures[@]} of $total runs):"
  printf '  %s\n' "${failures[@]}"
  exit 1
fi
echo "all $total runs refused with exit 2 and an sph: error: line (timeout $limit s, slow above $slow s)"
exit 0
