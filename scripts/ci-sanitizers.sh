#!/usr/bin/env bash
# Face Cloner Studio — the sanitizer + fuzzing CI job (core only, no Qt/VTK):
#   1. configures core + its tests + the CLI + tests/fuzz with clang, ASan + UBSan (any UB
#      report aborts), -O1 -g with assertions on, FC_BUILD_STUDIO=OFF, FC_BUILD_BENCHMARKS=OFF,
#      in build-asan/, and builds it (through ccache when installed, as the normal build);
#   2. runs the core ctest suite under the sanitizers;
#   3. runs every libFuzzer target of tests/fuzz for a bounded time on its seed corpus
#      (tests/fuzz/corpus/<target>; new inputs go to a scratch copy, never into the repo),
#      printing each target's executions.
# Exits non-zero on any failing test, sanitizer report or fuzzer finding (crash, leak,
# timeout, out-of-memory); the input that triggered a finding is kept in
# <build>/fuzz-artifacts/ — add it to the target's corpus once fixed.
#   scripts/ci-sanitizers.sh [--build-dir DIR] [--fuzz-seconds N] [--fuzz-runs N] [--jobs N] [--modules "mesh;pose;..."]
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build-asan"
fuzz_seconds=15
fuzz_runs=0  # > 0: exactly this many inputs per target, from a fixed seed (a deterministic gate)
jobs=2
modules=""   # empty: every core module (FC_CORE_MODULES' default)
# Targets with a known finding that is not guarded yet (docs/reliability.md says which and why):
# built, but not run here, so the job stays a regression gate. None at present.
skip_targets=${FC_FUZZ_SKIP-}
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift ;;
    --fuzz-seconds) fuzz_seconds=$2; shift ;;
    --fuzz-runs) fuzz_runs=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --modules) modules=$2; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "ci-sanitizers.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

start=$(date +%s)
sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
if ! command -v clang++ >/dev/null; then
  echo "ci-sanitizers.sh: installing clang (Debian's default version)"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends clang
fi
# libFuzzer and the sanitizer runtimes are Debian's libclang-rt-<version>-dev.
clang_major=$(clang++ -dumpversion | cut -d. -f1)
if ! dpkg-query -W -f='${Status}' "libclang-rt-$clang_major-dev" 2>/dev/null | grep -q "install ok installed"; then
  echo "ci-sanitizers.sh: installing libclang-rt-$clang_major-dev (libFuzzer, ASan, UBSan runtimes)"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "libclang-rt-$clang_major-dev"
fi
# fuzz_glb compiles tinygltf's implementation, which includes stb_image.h (Debian's libstb-dev).
if ! dpkg-query -W -f='${Status}' libstb-dev 2>/dev/null | grep -q "install ok installed"; then
  echo "ci-sanitizers.sh: installing libstb-dev (stb_image.h, for fuzz_glb)"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends libstb-dev
fi
# Cache hits across checkouts in different folders (worktrees, CI workspaces): paths relative
# to the base, and (this build has -g1) the build folder left out of the hash.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$here")}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
if [ -x "$here/scripts/fetch-test-data.sh" ]; then
  "$here/scripts/fetch-test-data.sh" "$here/tests/data/external"
fi

# -fno-sanitize-recover: UBSan otherwise prints and carries on, and the job would pass.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
module_args=()
[ -z "$modules" ] || module_args=(-DFC_CORE_MODULES="$modules")
# -O1 -g1: ASan's recommended level, line tables enough for its stack traces; a Debug
# build type without its -O0 keeps assertions on, which a sanitizer build wants.
CC=clang CXX=clang++ cmake -S "$here" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFC_BUILD_STUDIO=OFF -DFC_BUILD_BENCHMARKS=OFF -DFC_BUILD_TESTS=ON -DFC_BUILD_FUZZERS=ON \
  "${module_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
built=$(date +%s)
echo "ci-sanitizers.sh: build took $(( built - start )) s"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# OpenCV's gphoto2 backend runs a USB camera autodetect on every VideoCapture open, and
# libgphoto2/libusb leak in it (LeakSanitizer aborts the CLI tests): not our code, so off.
export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0
failed=0
ctest --test-dir "$build_dir" --output-on-failure --timeout 600 -j "$jobs" || failed=1
tested=$(date +%s)
echo "ci-sanitizers.sh: sanitized ctest took $(( tested - built )) s$([ $failed -eq 0 ] || echo ', with FAILURES')"

# Fuzzing: each target for fuzz_seconds on a scratch copy of its seed corpus.
# -rss_limit_mb/-malloc_limit_mb make an input that makes the loader allocate without
# bound a finding, not a machine that swaps; -timeout does the same for one that hangs.
artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
report=()
for fuzzer in "$build_dir"/tests/fuzz/fuzz_*; do
  name=$(basename "$fuzzer")
  [[ "$name" != fuzz_make_* ]] && [ -f "$fuzzer" ] && [ -x "$fuzzer" ] || continue
  if [[ " $skip_targets " == *" $name "* ]]; then
    report+=("$(printf '%-16s %10s' "$name" "skipped (known open finding, see docs/reliability.md)")")
    continue
  fi
  seeds="$here/tests/fuzz/corpus/$name"
  work="$build_dir/fuzz-corpus/$name"
  rm -rf "$work"; mkdir -p "$work"
  log="$build_dir/fuzz-$name.log"
  status=ok
  # With --fuzz-runs, a fixed seed and a fixed number of inputs: CI then tries the same
  # inputs on every machine and every run, so a red CI means a change broke something, not
  # that the fuzzer got lucky (a fuzz run with a clock limit found a new OFF hang in CI once;
  # it is fixed and in the corpus). Longer, random runs: --fuzz-seconds alone.
  # (no clock limit then: libFuzzer would stop early on a slow machine and still exit 0; the
  # per-input -timeout guards against hangs)
  limit=(-max_total_time="$fuzz_seconds")
  # The video targets decode through FFmpeg (≈ 100 inputs/s under ASan, 30× slower than the
  # file readers): a tenth of the count keeps this stage as short as it was before them;
  # scripts/fuzz-campaign.sh runs them long.
  runs_here=$fuzz_runs
  [[ "$name" != fuzz_video_* ]] || runs_here=$(( fuzz_runs / 10 ))
  [ "$fuzz_runs" -le 0 ] || limit=(-runs="$runs_here" -seed=1)
  "$fuzzer" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$name-" "$work" "$seeds" >"$log" 2>&1 || status=FINDING
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  seeds_n=$(find "$seeds" -type f | wc -l)
  corpus_n=$(( $(find "$work" -type f | wc -l) + seeds_n ))
  report+=("$(printf '%-16s %10s execs  %4s seeds  %5s corpus  %s' "$name" "${execs:-?}" "$seeds_n" "$corpus_n" "$status")")
  if [ "$status" != ok ]; then
    failed=1
    echo "ci-sanitizers.sh: $name found a problem; its log ($log) ends:"
    tail -40 "$log"
  fi
done
echo "ci-sanitizers.sh: fuzzing, $([ "$fuzz_runs" -gt 0 ] && echo "$fuzz_runs inputs (seed 1)" || echo "${fuzz_seconds} s") per target:"
printf '  %s\n' "${report[@]}"
echo "ci-sanitizers.sh: total $(( $(date +%s) - start )) s"
exit $failed
