#!/usr/bin/env bash
# fuzz.sh [SECONDS]: build the libFuzzer targets of fuzz/ with clang (ASan + UBSan) and run each for
# SECONDS (default 600): the scene loader, seeded with tests/bad_scenes, cases and fuzz/seed_scenes,
# and the snapshot reader of --restart, seeded with snapshots the solver writes for fuzz/seed_scenes
# and the reproducers in tests/bad_snapshots. Prints, per target, the executions, executions per
# second, coverage and crashes; exits 1 when a target crashed, hung (10 s per input) or ran out of
# memory (2 GiB resident), with the reproducer's path. Environment: SPH_FUZZ_BUILD_DIR (default build-fuzz),
# SPH_FUZZ_TARGETS (default "scene_loader snapshot_reader"), SPH_FUZZ_JOBS (build jobs).
# Reproduce a finding: BUILD/fuzz/fuzz_TARGET CRASH_FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
build="${SPH_FUZZ_BUILD_DIR:-build-fuzz}"
targets="${SPH_FUZZ_TARGETS:-scene_loader snapshot_reader}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Leak reports are off: Open MPI's own allocations at exit are reported as leaks and are not this code's.
# Memory: an input may use at most 2 GiB (-rss_limit_mb), but a single allocation may be larger, up to
# 8 GiB (-malloc_limit_mb, allocator_may_return_null): HDF5 1.10 allocates what a corrupt size field says
# (4 GiB for a local heap, tests/bad_snapshots/local_heap_size_4gib.h5) before it finds the file
# shorter and fails; untouched, such an allocation costs nothing, and a failed one is an error. But
# AddressSanitizer writes the shadow of every allocation (1/8 of its size), so a 16 GiB one would pass
# the RSS limit by the sanitizer's own bookkeeping (fuzz/hdf5_oom/local_heap_size_16gib.h5); above
# 8 GiB the run stops at the allocation with its stack, and one made inside HDF5 is reported as
# HDF5's, not failed on (below).
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

bash tools/install_deps.sh
if ! command -v clang++ > /dev/null; then
  echo "installing: clang (libFuzzer)"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang
fi
mkdir -p "$build"
log="$build/fuzz-build.log"
launcher=(); command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHDF5_PREFER_PARALLEL=ON \
  -DSPH_FUZZ=ON -DSPH_BUILD_TESTS=OFF "${launcher[@]}" > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build "$build" -j "${SPH_FUZZ_JOBS:-$(nproc)}" --target sph fuzz_scene_loader fuzz_snapshot_reader \
  >> "$log" 2>&1 || { tail -50 "$log"; exit 1; }

# Seeds of the snapshot reader: the snapshots the solver writes for the tiny scenes of fuzz/seed_scenes.
seeds="$build/fuzz-seeds/snapshot_reader"
mkdir -p "$seeds"
for scene in fuzz/seed_scenes/*.yaml; do
  name="$(basename "$scene" .yaml)"
  out="$build/fuzz-seeds/runs/$name"
  [ -f "$seeds/$name-initial.h5" ] && continue
  rm -rf "$out"; mkdir -p "$(dirname "$out")"
  # The solver is built with the sanitizers too: a report while it writes the seeds is shown (the
  # sanitizer suite, tools/test_sanitizers.sh, is what tests the solver), a failed run stops here.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=0 "$build/sph" "$scene" --output "$out" > "$out.log" 2>&1 ||
    { cat "$out.log"; exit 1; }
  grep -aq 'runtime error\|ERROR: AddressSanitizer' "$out.log" &&
    echo "warning: a sanitizer report while the solver wrote the seed $name (log: $out.log):" &&
    grep -a -m 3 'runtime error\|ERROR: AddressSanitizer' "$out.log"
  cp "$out/snapshot_0000.h5" "$seeds/$name-initial.h5"
  last="$(ls "$out"/snapshot_*.h5 | sort | tail -1)"
  cp "$last" "$seeds/$name-final.h5"
done

# A dictionary for the scene loader: YAML's syntax and every key of the scenes in the repository.
dict="$build/fuzz-seeds/scene.dict"
{
  for token in ': ' '- ' '[' ']' '{' '}' ', ' '&a ' '*a' '!!str ' '!!float ' '---' '...' '? ' '|' '>' '#' \
               '"' "'" '~' 'null' 'true' 'false' '.inf' '-.inf' '.nan' '0x' '1e308' '1e-320'; do
    printf '"%s"\n' "$(printf '%s' "$token" | sed 's/\\/\\\\/g; s/"/\\"/g')"
  done
  echo '"\x0a  "'
  cat cases/*.yaml tests/bad_scenes/*.yaml fuzz/seed_scenes/*.yaml | grep -av '^ *#' |
    grep -aoE '[A-Za-z_][A-Za-z0-9_]*:' | sort -u | sed 's/.*/"&"/'
} > "$dict"

status=0
summary=()
for target in $targets; do
  corpus="$build/fuzz-corpus/$target"
  artifacts="$build/fuzz-artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  case "$target" in
    scene_loader) inputs=(tests/bad_scenes cases fuzz/seed_scenes); extra=(-dict="$dict") ;;
    snapshot_reader) inputs=("$seeds" tests/bad_snapshots); extra=() ;;
    *) echo "fuzz.sh: unknown target '$target' (scene_loader or snapshot_reader)" >&2; exit 2 ;;
  esac
  existing=(); for d in "${inputs[@]}"; do [ -d "$d" ] && existing+=("$d"); done
  runlog="$build/fuzz-$target.log"
  echo "fuzzing $target for $seconds s (log: $runlog)"
  rc=0
  start=$SECONDS
  "$build/fuzz/fuzz_$target" "$corpus" "${existing[@]}" "${extra[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=8192 -print_final_stats=1 -artifact_prefix="$artifacts/" > "$runlog" 2>&1 || rc=$?
  elapsed=$((SECONDS - start))
  execs="$(grep -aoE 'stat::number_of_executed_units: *[0-9]+' "$runlog" | grep -aoE '[0-9]+$' || true)"
  rate="$(grep -aoE 'stat::average_exec_per_sec: *[0-9]+' "$runlog" | grep -aoE '[0-9]+$' || true)"
  last="$(grep -aE '^#[0-9]+' "$runlog" | tail -1 || true)"
  cov="$(sed -nE 's/.*cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+).*/\1 edges, \2 features, \3 inputs in the corpus/p' <<< "$last")"
  line="$target: ${execs:-?} executions in $elapsed s (${rate:-?} exec/s), coverage ${cov:-?}"
  # The innermost frame of the crash that is not libc's or the sanitizer's: in libhdf5, the crash is
  # HDF5's own on a corrupt file (fuzz/hdf5_crashes), reported but not failed on; elsewhere it is ours.
  # The same for an out-of-memory stop: an allocation HDF5 makes as a corrupt size field says (the
  # allocator's own frames skipped) is HDF5's; one made by this code is ours.
  frame="$(grep -aE '^ +#[0-9]+ 0x' "$runlog" |
    grep -avE 'libc\.so|sysdeps|__interceptor_|__asan|__sanitizer|libFuzzer|fuzzer::| in (malloc|calloc|realloc|operator new)' |
    head -1 || true)"
  if [ "$rc" -ne 0 ]; then
    found="$(grep -aoE "Test unit written to [^ ]+" "$runlog" | tail -1 | sed 's/Test unit written to //')"
    grep -aE 'ERROR: |SUMMARY: |==[0-9]+==|#[0-9]+ 0x' "$runlog" | head -30 || true
    if grep -aq 'ERROR: AddressSanitizer: SEGV' "$runlog" && grep -aq 'libhdf5' <<< "$frame"; then
      line="$line; a crash inside HDF5 itself (not this code; see README, Fuzzing): ${found:-see $runlog}"
    elif grep -aq 'ERROR: libFuzzer: out-of-memory' "$runlog" && grep -aq 'libhdf5' <<< "$frame"; then
      line="$line; out of memory inside HDF5 itself (it allocates what a corrupt size field says; see README, Fuzzing): ${found:-see $runlog}"
    else
      status=1
      line="$line; FOUND A CRASH, HANG OR OOM (exit $rc): ${found:-see $runlog}"
    fi
  else
    line="$line; 0 crashes"
  fi
  echo "$line"
  summary+=("$line")
done
echo "fuzz summary:"
printf '  %s\n' "${summary[@]}"
exit "$status"
