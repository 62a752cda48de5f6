#!/usr/bin/env bash
# The rpb command line: outputs, reproducibility, and one-line errors with a non-zero exit that
# leave existing files untouched. Usage: cli_test.sh PATH_TO_RPB
set -u
rpb=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error DESCRIPTION PATTERN ARGS...: non-zero exit, one stderr line matching PATTERN, no stdout.
expect_error() {
  local what=$1 pattern=$2; shift 2
  "$rpb" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$?
  local lines; lines=$(wc -l <"$tmp/err")
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 128 ]; then fail "$what: exit $rc"; return; fi
  if [ "$lines" -ne 1 ]; then fail "$what: $lines stderr lines: $(cat "$tmp/err")"; return; fi
  if ! grep -qE "$pattern" "$tmp/err"; then fail "$what: '$(cat "$tmp/err")' does not match '$pattern'"; return; fi
  if [ -s "$tmp/out" ]; then fail "$what: wrote to stdout"; return; fi
  pass
}

# The worlds table.
out=$("$rpb" worlds) || fail "worlds exited non-zero"
for w in sar dst dst-convex rg; do grep -qE "^$w +" <<<"$out" && pass || fail "worlds does not list $w"; done
grep -qE '^dst +time,treasure +110 +4 +100' <<<"$out" && pass || fail "dst row: $out"
grep -qE '^rg +resources,enemy ' <<<"$out" && pass || fail "rg objectives"
grep -qE '^sar +fire,time ' <<<"$out" && pass || fail "sar objectives"

# simulate: header, row count, same seed same bytes, default backend bullet.
"$rpb" simulate --world rg --episodes 5 --seed 3 >"$tmp/a.csv" || fail "simulate exited non-zero"
[ "$(head -1 "$tmp/a.csv")" = "episode,steps,terminated,truncated,resources,enemy" ] && pass || fail "header: $(head -1 "$tmp/a.csv")"
[ "$(wc -l <"$tmp/a.csv")" -eq 6 ] && pass || fail "expected 5 rows"
"$rpb" simulate --world rg --episodes 5 --seed 3 --backend bullet --out "$tmp/b.csv" || fail "simulate --out"
cmp -s "$tmp/a.csv" "$tmp/b.csv" && pass || fail "same seed gave different bytes (or default backend is not bullet)"
"$rpb" simulate --world sar --episodes 20 --seed 3 --nonstationary --relocate-every 5 >"$tmp/c.csv" &&
  "$rpb" simulate --world sar --episodes 20 --seed 3 --nonstationary --relocate-every 5 >"$tmp/d.csv" &&
  cmp -s "$tmp/c.csv" "$tmp/d.csv" && pass || fail "non-stationary simulate is not reproducible"
"$rpb" simulate --world dst --backend grid --episodes 3 --seed 1 --map "$(dirname "$0")/../../maps/dst.map" >"$tmp/e.csv" && pass || fail "--map with a good map"

# bench prints one JSON object with the required keys.
json=$("$rpb" bench --world dst --backend grid --seconds 0.2) || fail "bench exited non-zero"
python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["world"]=="dst" and d["backend"]=="grid" and d["steps_per_second"]>0' "$json" && pass || fail "bench JSON: $json"

# Bad input.
printf 'world sar\nmap\nS.?\n..V\nend\n' >"$tmp/bad.map"
printf 'world rg\nmap\nH.G\n...\nend\n' >"$tmp/rg.map"
echo "precious" >"$tmp/keep.csv"
expect_error "unknown world" "unknown world 'moon'" simulate --world moon
expect_error "unknown backend" "unknown backend 'ode'" simulate --world sar --backend ode
expect_error "non-numeric episodes" "episodes" simulate --world sar --episodes abc
expect_error "negative episodes" "episodes" simulate --world sar --episodes -2
expect_error "negative seed" "seed" simulate --world sar --seed -1
expect_error "missing map" "cannot read map file" simulate --world sar --map "$tmp/none.map"
expect_error "malformed map" "bad.map:3:3: unknown character '\?'" simulate --world sar --map "$tmp/bad.map"
expect_error "map of another world" "the map is for world 'rg', not 'sar'" simulate --world sar --map "$tmp/rg.map"
expect_error "bad output keeps the file" "unknown world" simulate --world moon --out "$tmp/keep.csv"
[ "$(cat "$tmp/keep.csv")" = "precious" ] && pass || fail "an existing output file was changed by a failed run"
expect_error "output into a missing folder" "cannot write" simulate --world dst --backend grid --episodes 1 --out "$tmp/no/such/dir.csv"
expect_error "zero bench time" "seconds" bench --world sar --seconds 0
expect_error "unknown subcommand" "." fly
expect_error "no subcommand" "subcommand" 
expect_error "bad relocation fraction" "relocate-fraction" simulate --world sar --nonstationary --relocate-fraction 2

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
