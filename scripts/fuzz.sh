#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, AddressSanitizer + UndefinedBehaviorSanitizer, folder
# build-fuzz/) and runs each for SECONDS (default 30) from its committed seed corpus
# (fuzz/corpus/NAME) with its dictionary (fuzz/NAME.dict); the inputs it finds go to
# build-fuzz/corpus/NAME, emptied first unless RPB_FUZZ_KEEP=1. Prints per fuzzer the inputs run,
# inputs per second, edges covered, features and corpus size. A crash, a failed check, a leak, a
# slow input (10 s) or too much memory stops it with a non-zero exit; the input that did it is
# kept in build-fuzz/crashes/NAME/ (replay: build-fuzz/fuzz/fuzz_NAME FILE).
#   scripts/fuzz.sh [SECONDS] [NAME...]   NAME: map preferences coverage_set experiment_files cli_numbers scenario
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(map preferences coverage_set experiment_files cli_numbers scenario)
bash "$root/scripts/setup.sh" --fuzz
cmake -S "$root" -B "$root/build-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DRPB_FUZZ=ON >/dev/null
targets=()
for name in "${names[@]}"; do targets+=("fuzz_$name"); done
cmake --build "$root/build-fuzz" -j "$(nproc)" --target "${targets[@]}" >/dev/null
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# Per fuzzer: the longest input tried and the memory limit (coverage sets may ask for 1 GiB of
# tables, which the decoder allows).
max_len() { case $1 in map) echo 8192 ;; coverage_set) echo 32768 ;; cli_numbers) echo 64 ;; *) echo 4096 ;; esac; }
rss_mb() { case $1 in coverage_set) echo 4096 ;; *) echo 2048 ;; esac; }

printf '%-17s %10s %9s %7s %9s %7s %5s\n' fuzzer inputs inputs/s edges features corpus secs
for name in "${names[@]}"; do
  work=$root/build-fuzz/corpus/$name
  crashes=$root/build-fuzz/crashes/$name
  [ "${RPB_FUZZ_KEEP:-0}" = 1 ] || rm -rf "$work"
  mkdir -p "$work" "$crashes"
  log=$root/build-fuzz/fuzz-$name.log
  if ! "$root/build-fuzz/fuzz/fuzz_$name" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 \
      -max_len="$(max_len "$name")" -rss_limit_mb="$(rss_mb "$name")" -dict="$root/fuzz/$name.dict" \
      -artifact_prefix="$crashes/" "$work" "$root/fuzz/corpus/$name" >"$log" 2>&1; then
    echo "FAIL: fuzz_$name (log: $log)"
    tail -n 40 "$log"
    exit 1
  fi
  stat() { grep -E "^stat::$1:" "$log" | awk '{print $2}'; }
  last() { grep -oE "$1: [0-9]+" "$log" | tail -n 1 | awk '{print $2}'; }
  printf '%-17s %10s %9s %7s %9s %7s %5s\n' "$name" "$(stat number_of_executed_units)" "$(stat average_exec_per_sec)" \
    "$(last cov)" "$(last ft)" "$(last corp)" "$seconds"
done
