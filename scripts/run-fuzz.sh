#!/usr/bin/env bash
# run-fuzz.sh BUILD_DIR SECONDS JOBS: fuzzes each target listed in
# BUILD_DIR/fuzz-targets.txt for SECONDS, JOBS targets at a time (one core
# each), with its corpus (tests/fuzz/corpus/<target>, and what it finds in
# BUILD_DIR/corpus/<target>) and its dictionary where there is one. Every
# target runs its whole budget; then the ones that found a problem are
# shown (their logs' ends) and the status is 1.
set -u
build=$1
seconds=$2
jobs=$3
mkdir -p "$build/artifacts"

fuzz_one() {
  local t=$1
  mkdir -p "$build/corpus/$t"
  local dict=()
  if [ -f "tests/fuzz/$t.dict" ]; then dict=("-dict=tests/fuzz/$t.dict"); fi
  "$build/bin/$t" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" \
    "$build/corpus/$t" "tests/fuzz/corpus/$t" > "$build/$t.log" 2>&1
  echo $? > "$build/$t.status"
}

targets=$(cat "$build/fuzz-targets.txt")
running=0
for t in $targets; do
  echo "---- fuzz: $t for $seconds s"
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

failed=0
for t in $targets; do
  echo "---- fuzz: $t"
  grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss)' "$build/$t.log"
  if [ "$(cat "$build/$t.status")" -ne 0 ]; then
    tail -n 80 "$build/$t.log"
    echo "fuzz: $t found a problem; its input is in $build/artifacts/"
    echo "      (fix it, then add the input to tests/fuzz/corpus/$t)"
    failed=1
  fi
done
exit "$failed"
