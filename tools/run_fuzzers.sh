#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (Clang, ASan + UBSan, in build-sanitize/) and runs each
# for SECONDS (default 45) on a copy of its seed corpus, one process on one core. Prints each
# target's executions, executions per second, coverage (libFuzzer's cov: edges and ft:
# features) and final corpus size; fails if any target crashed, leaked, hung (30 s per input: the last fit's judgement takes seconds under the sanitizers on a loaded machine)
# or exceeded 2 GB, leaving the input that did it in build-sanitize/fuzz-artifacts/<target>/.
# Usage: tools/run_fuzzers.sh [SECONDS] [TARGET...]  (targets as in fuzz/corpus/, default all)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
seconds=${1:-45}
shift || true
build=build-sanitize
bash tools/sanitizer_build.sh fuzzers
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=($(ls fuzz/corpus))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1 UBSAN_OPTIONS=print_stacktrace=1
status=0
summary=()
for target in "${targets[@]}"; do
  cp -r "fuzz/corpus/$target" "$work/$target"
  artifacts="$build/fuzz-artifacts/$target"
  mkdir -p "$artifacts"
  log="$build/fuzz-artifacts/$target.log"
  echo "run_fuzzers: $target for ${seconds} s (log: $log)"
  result=ok
  "$build/fuzz/fuzz_$target" "$work/$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1 || { result=FAILED; status=1; }
  done_line=$(grep -E '^#[0-9]+\s+DONE' "$log" | tail -1 || true)
  field() { grep -oE "$1: *[0-9]+" <<<"$done_line" | grep -oE '[0-9]+$' || echo "?"; }
  corpus=$(grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' <<<"$done_line" | cut -d' ' -f2 || true)
  summary+=("$(printf '%-18s %-6s %12s %8s %7s %7s %12s' "$target" "$result" \
    "$(grep -oE 'number_of_executed_units: [0-9]+' "$log" | grep -oE '[0-9]+' || echo '?')" \
    "$(grep -oE 'average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+' || echo '?')" \
    "$(field cov)" "$(field ft)" "${corpus:-?}")")
  [ "$result" = ok ] || { echo "run_fuzzers: $target failed; the end of its log:"; tail -40 "$log"; }
done
printf '%-18s %-6s %12s %8s %7s %7s %12s\n' target result executions exec/s cov ft corpus
printf '%s\n' "${summary[@]}"
exit $status
