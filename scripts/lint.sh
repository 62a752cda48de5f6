#!/usr/bin/env bash
# Checks the C++ sources against the project's tooling (docs/reliability.md, "Lint"):
# clang-format (.clang-format) on every tracked .h/.cpp file, then clang-tidy (.clang-tidy) on
# every file that build/ compiles (libraries, command-line tool, tests, Python binding; the
# fuzzers and the consumer test projects are built elsewhere), with the project's own headers.
# Run scripts/build.sh (or scripts/test.sh) first. Any formatting difference or clang-tidy
# diagnostic fails.
#   scripts/lint.sh            check
#   scripts/lint.sh --fix      rewrite the files clang-format would change, then check
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[ -f build/compile_commands.json ] || { echo "no build/compile_commands.json: run scripts/build.sh first"; exit 1; }
bash scripts/setup.sh --lint
log=$(mktemp)
trap 'rm -f "$log"' EXIT

mapfile -t sources < <(git ls-files '*.h' '*.cpp')
[ ${#sources[@]} -gt 0 ] || { echo "lint: no tracked C++ sources found"; exit 1; }
if [ "${1:-}" = "--fix" ]; then clang-format-14 -i "${sources[@]}"; fi
if ! clang-format-14 --dry-run --Werror "${sources[@]}" >"$log" 2>&1; then
  { grep -E '^[^ ]+:[0-9]+:[0-9]+: ' "$log" | cut -d: -f1 | sort -u | sed 's/^/not formatted: /'; } || cat "$log"
  echo "clang-format: failed (scripts/lint.sh --fix formats the files)"
  exit 1
fi
echo "clang-format: ${#sources[@]} files formatted"

# .clang-tidy makes every warning an error; a diagnostic in the log fails even if the exit
# status does not say so.
units=$(grep -c '"file":' build/compile_commands.json)
status=0
run-clang-tidy-14 -quiet -p build -j "$(nproc)" -header-filter='/(physics|worlds|learning|render|runs|apps|tests|python)/' \
  >"$log" 2>&1 || status=$?
sed -i 's/\x1b\[[0-9;]*m//g' "$log"
if [ "$status" -ne 0 ] || grep -qE '(warning|error): ' "$log"; then
  { grep -E '(warning|error): ' "$log" | sort -u | head -n 50; } || tail -n 20 "$log"
  echo "clang-tidy: failed"
  exit 1
fi
echo "clang-tidy: $units files clean"
