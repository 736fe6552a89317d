#!/usr/bin/env bash
# Face Cloner Studio — a long fuzzing campaign over every libFuzzer target of tests/fuzz
# (CI's scripts/ci-sanitizers.sh runs a short, fixed-seed gate; this is the exploration).
#
#   scripts/fuzz-campaign.sh [--build-dir DIR] [--runs N | --seconds S] [--seeds "11 12 13"]
#                            [--targets "fuzz_mesh_ply fuzz_take ..."] [--out DIR]
#                            [--update-corpus] [--core N] [--timeout S] [--no-build]
#
# For each target, one libFuzzer run per seed, one after the other (never in parallel: the
# machine is shared), each with --runs/#seeds inputs (rounded up, so the seeds add up to --runs) or --seconds/#seeds seconds, all on one
# working corpus that starts from tests/fuzz/corpus/<target> (plus, for the video targets,
# the real kphotoalbum clip when scripts/fetch-test-data.sh has fetched it). Then the working
# corpus is merged (libFuzzer -merge=1) into a minimal set that keeps its coverage, and the
# summary says, per target: inputs executed, coverage features of the committed corpus
# before and of the merged one after, crashes/timeouts/out-of-memory (the inputs are kept in
# OUT/artifacts/), and the slowest input of the merged corpus (replayed one by one).
# --update-corpus copies the merged inputs that add coverage into tests/fuzz/corpus/<target>/
# (named by their hash, as libFuzzer names them; not for the video targets, whose inputs grow
# from the kphotoalbum clip); commit them with the summary's figures.
#
# Runs under `nice -n 19`, pinned to one CPU (--core, default the last one) with taskset.
# --timeout: seconds one input may take before it counts as a hang (default 10). At nice 19
# a build beside the campaign can starve one input that long; such a "timeout" replays in
# milliseconds (the summary's slowest input shows it), so a loaded machine wants more.
# Builds the targets first (clang, ASan + UBSan, as ci-sanitizers.sh configures build-asan/)
# unless --no-build. Exits 1 if any target had a finding.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build-asan"
runs=0
seconds=0
seeds="11 12 13"
targets=""
out=""
update=no
build=yes
core=$(( $(nproc) - 1 ))
timeout=10
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift ;;
    --runs) runs=$2; shift ;;
    --seconds) seconds=$2; shift ;;
    --seeds) seeds=$2; shift ;;
    --targets) targets=$2; shift ;;
    --out) out=$2; shift ;;
    --update-corpus) update=yes ;;
    --core) core=$2; shift ;;
    --timeout) timeout=$2; shift ;;
    --no-build) build=no ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "fuzz-campaign.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
if [ "$runs" -le 0 ] && [ "$seconds" -le 0 ]; then runs=1000000; fi
out=${out:-$build_dir/fuzz-campaign}
mkdir -p "$out/artifacts" "$out/logs"
nseeds=$(wc -w <<<"$seeds")
run=(nice -n 19)
command -v taskset >/dev/null && run+=(taskset -c "$core")

if [ $build = yes ]; then
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    echo "fuzz-campaign.sh: no $build_dir; configure it with scripts/ci-sanitizers.sh --build-dir $build_dir (or pass --no-build)" >&2
    exit 2
  fi
  want=$targets
  [ -n "$want" ] || want=$(cmake --build "$build_dir" --target help | sed -n 's/^\(fuzz_[a-z0-9_]*\):.*/\1/p' | grep -v '^fuzz_make_' | tr '\n' ' ')
  # shellcheck disable=SC2086
  "${run[@]}" cmake --build "$build_dir" --target $want -j 1
fi
if [ -z "$targets" ]; then
  for f in "$build_dir"/tests/fuzz/fuzz_*; do
    n=$(basename "$f")
    [[ "$n" != fuzz_make_* ]] && [ -f "$f" ] && [ -x "$f" ] && targets+=" $n"
  done
fi

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0
# Each input goes through a file (the readers take paths): in memory, not on the disk.
[ -n "${TMPDIR-}" ] || { [ -w /dev/shm ] && export TMPDIR=/dev/shm; }
limits=(-timeout="$timeout" -rss_limit_mb=2048 -malloc_limit_mb=1024 -report_slow_units=1 -print_final_stats=1)

# "#N INITED cov: C ft: F corp: ..." of a run over dir(s) without mutation: the features a
# corpus reaches (libFuzzer's finest coverage measure).
features() {
  local fuzzer=$1; shift
  "${run[@]}" "$fuzzer" -runs=0 "${limits[@]}" "$@" 2>&1 | sed -n 's/.*INITED cov: \([0-9]*\) ft: \([0-9]*\).*/\2/p' | tail -1
}

summary=()
failed=0
start=$(date +%s)
for name in $targets; do
  fuzzer="$build_dir/tests/fuzz/$name"
  [ -x "$fuzzer" ] || { echo "fuzz-campaign.sh: $fuzzer not built" >&2; failed=1; continue; }
  committed="$here/tests/fuzz/corpus/$name"
  mkdir -p "$committed"
  work="$out/corpus/$name"
  merged="$out/merged/$name"
  rm -rf "$work" "$merged"; mkdir -p "$work" "$merged"
  extra=()
  max_len=8192  # the readers' grammars fit in a few KB; longer inputs only run slower
  clip="$here/tests/data/external/kphotoalbum/movie.avi"
  if [[ "$name" == fuzz_video_* ]] && [ -f "$clip" ]; then
    # The real clip (491 KB) cut to its first 64 KB: the header, index-less, and the first
    # frames; libFuzzer keeps inputs within -max_len anyway.
    mkdir -p "$out/extra/$name"; head -c 65536 "$clip" >"$out/extra/$name/kphotoalbum-movie-64k.avi"
    extra=("$out/extra/$name")
  fi
  [[ "$name" != fuzz_video_* ]] || max_len=65536
  before=$(features "$fuzzer" "$committed")
  execs=0; findings=0; t0=$(date +%s)
  for seed in $seeds; do
    log="$out/logs/$name-seed$seed.log"
    if [ "$runs" -gt 0 ]; then budget=(-runs=$(( (runs + nseeds - 1) / nseeds ))); else budget=(-max_total_time=$(( seconds / nseeds ))); fi
    status=ok
    "${run[@]}" "$fuzzer" -seed="$seed" "${budget[@]}" "${limits[@]}" -max_len=$max_len \
      -artifact_prefix="$out/artifacts/$name-seed$seed-" "$work" "$committed" "${extra[@]}" >"$log" 2>&1 || status=finding
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    execs=$(( execs + ${n:-0} ))
    if [ $status != ok ]; then
      findings=$(( findings + 1 )); failed=1
      echo "fuzz-campaign.sh: $name seed $seed: finding ($(grep -m1 -E 'ERROR|==[0-9]+==|timeout|out-of-memory|deadly signal|contract violated' "$log" || echo see log)); log $log"
    fi
  done
  secs=$(( $(date +%s) - t0 ))
  "${run[@]}" "$fuzzer" -merge=1 "${limits[@]}" "$merged" "$committed" "$work" >"$out/logs/$name-merge.log" 2>&1 || true
  after=$(features "$fuzzer" "$merged")
  # The slowest merged input, replayed one by one ("Executed <file> in N ms").
  slow=$(find "$merged" -type f -print0 | xargs -0 -r -n 200 "${run[@]}" "$fuzzer" "${limits[@]}" 2>&1 |
         sed -n 's/^Executed \(.*\) in \([0-9]*\) ms$/\2 \1/p' | sort -n | tail -1)
  added=0
  # Video inputs are not committed: they grow from the kphotoalbum clip, whose bytes stay in
  # Debian's package (the committed video seeds are the synthetic ones).
  if [ $update = yes ] && [[ "$name" != fuzz_video_* ]] && [ "${after:-0}" -gt "${before:-0}" ]; then
    # Only the merged inputs not already committed (libFuzzer names inputs by their SHA-1).
    declare -A have=()
    for f in "$committed"/*; do [ -f "$f" ] && have[$(sha1sum <"$f" | cut -d' ' -f1)]=1; done
    for f in "$merged"/*; do
      h=$(sha1sum <"$f" | cut -d' ' -f1)
      [ -n "${have[$h]-}" ] || { cp "$f" "$committed/$h"; added=$(( added + 1 )); }
    done
    unset have
  fi
  line=$(printf '| %-20s | %10d | %6d s | %6s/s | %6s → %-6s | %5d → %-5d | %4d | %s | %s |' "$name" "$execs" "$secs" \
         "$(( secs > 0 ? execs / secs : execs ))" "${before:-?}" "${after:-?}" "$(find "$committed" -type f | wc -l)" \
         "$(find "$merged" -type f | wc -l)" "$findings" "${slow:+${slow%% *} ms ($(basename "${slow#* }"))}" \
         "$([ $update = yes ] && echo "+$added committed" || echo -)")
  summary+=("$line")
  echo "$line"
done

{
  echo "fuzz-campaign.sh: seeds [$seeds], $([ "$runs" -gt 0 ] && echo "$runs inputs" || echo "$seconds s") per target, $(date -u +%FT%TZ), $(( $(date +%s) - start )) s"
  echo
  echo '| target | inputs | wall | rate | features before → after | corpus committed → merged | findings | slowest input | corpus update |'
  echo '|---|---|---|---|---|---|---|---|---|'
  printf '%s\n' "${summary[@]}"
} | tee "$out/summary.md"
exit $failed
