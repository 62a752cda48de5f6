#!/usr/bin/env bash
# Checks the C++ sources against the project's tooling (docs/reliability.md, "Lint"): clang-format (.clang-format)
# on every tracked .h/.cpp file, then clang-tidy (.clang-tidy) on every tracked .cpp file of the
# libraries, the apps, the tests and the fuzzers, with the compile commands of build/ (run
# scripts/build.sh first). Any formatting difference or clang-tidy warning fails.
#   scripts/lint.sh            check
#   scripts/lint.sh --fix      rewrite the files clang-format would change, then check
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh --lint
mapfile -t sources < <(git ls-files '*.h' '*.cpp')
if [ "${1:-}" = "--fix" ]; then clang-format-14 -i "${sources[@]}"; fi
if ! clang-format-14 --dry-run --Werror "${sources[@]}" 2>/tmp/rpb-format.$$; then
  grep -E '^[^ ]+:[0-9]+:[0-9]+: ' /tmp/rpb-format.$$ | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'
  rm -f /tmp/rpb-format.$$
  echo "clang-format: run scripts/lint.sh --fix"
  exit 1
fi
rm -f /tmp/rpb-format.$$
echo "clang-format: ${#sources[@]} files formatted"
[ -f build/compile_commands.json ] || { echo "no build/compile_commands.json: run scripts/build.sh first"; exit 1; }
# Every file the build compiles (the fuzzers are built in build-fuzz/ by another compiler), with
# the diagnostics of the project's own headers.
units=$(grep -c '"file":' build/compile_commands.json)
run-clang-tidy-14 -quiet -p build -j "$(nproc)" -warnings-as-errors='*' \
  -header-filter="^$root/(physics|worlds|learning|render|apps|tests)/" >/tmp/rpb-tidy.$$ 2>&1 || {
  grep -E 'warning:|error:' /tmp/rpb-tidy.$$ | sort -u | head -n 50
  rm -f /tmp/rpb-tidy.$$
  echo "clang-tidy: failed"
  exit 1
}
rm -f /tmp/rpb-tidy.$$
echo "clang-tidy: $units files clean"
