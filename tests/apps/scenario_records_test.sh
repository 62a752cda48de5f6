#!/usr/bin/env bash
# Scenarios are recorded as their contents: a golden file, plan.json and the records beside
# outputs hold the scenario's contents and its map's, the path being information only. A golden
# check replays from the stored contents from any folder; an experiment resumes with the same
# contents named from elsewhere and refuses changed contents. Golden check exits 0 identical,
# 1 differs, 2 on an error, and verifies every stored hash. Force-only settings given under servo
# are refused; defaults nobody gave are not. (docs/scenarios.md, "Scenario files", "Golden runs".)
# Usage: scenario_records_test.sh PATH_TO_RPB
set -u
rpb=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# check_exit DESCRIPTION STATUS PATTERN ARGS...: exit STATUS, and PATTERN on stdout where it
# printed there, else as its one stderr line (an error: nothing on stdout).
check_exit() {
  local what=$1 want=$2 pattern=$3; shift 3
  "$rpb" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$?
  if [ "$rc" -ne "$want" ]; then fail "$what: exit $rc, not $want: $(cat "$tmp/out" "$tmp/err")"; return; fi
  local stream=$tmp/out
  if [ ! -s "$tmp/out" ]; then
    stream=$tmp/err
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || { fail "$what: not one stderr line: $(cat "$tmp/err")"; return; }
  fi
  grep -qE -e "$pattern" "$stream" && pass || fail "$what: '$(cat "$stream")' does not match '$pattern'"
}

# A scenario in folder A that names a map beside it (the canonical sar map without the fire at
# row 4, column 0).
mkdir -p "$tmp/A" "$tmp/B" "$tmp/away"
sed 's/^F\.\.\.S#\.\.\.$/....S#.../' "$root/maps/sar.map" >"$tmp/A/my-sar.map"
cmp -s "$tmp/A/my-sar.map" "$root/maps/sar.map" && fail "the test map is the canonical one"
cat >"$tmp/A/s.json" <<'JSON'
{
  "world": "sar",
  "map": "my-sar.map",
  "dynamics": "force",
  "physics": {"friction": 3},
  "seed": 9
}
JSON

# 1. Golden files hold the map's contents; a check from another folder, with the scenario and the
# map moved away, is identical.
(cd "$tmp/A" && "$rpb" golden record --scenario s.json --episodes 3 --out g.json >/dev/null) || fail "golden record in A"
python3 - "$tmp/A/g.json" "$tmp/A/my-sar.map" <<'PY' && pass || fail "the golden file holds the scenario's and the map's contents"
import json, sys
g = json.load(open(sys.argv[1]))
s = g["scenario"]
assert s["path"] == "s.json" and s["contents"]["map"] == "my-sar.map", s
assert s["map"]["path"] == "my-sar.map" and s["map"]["contents"] == open(sys.argv[2]).read(), s["map"]
PY
python3 - "$tmp/A/g.json" "$tmp/A/g-old.json" "$tmp/A/g-map.json" "$root/maps/sar.map" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
old = json.loads(json.dumps(g)); del old["scenario"]["map"]  # as golden files were written before
json.dump(old, open(sys.argv[2], "w"))
# The stored map edited: the fire back where the canonical map has it (a behaviour change).
m = json.loads(json.dumps(g))
m["scenario"]["map"]["contents"] = open(sys.argv[4]).read()
json.dump(m, open(sys.argv[3], "w"))
PY
cd "$tmp/A" || exit 1
check_exit "an old golden file (no stored map) in its folder, its map still there" 0 '^identical: 3 episodes' golden check g-old.json
cd "$tmp" || exit 1
mv "$tmp/A/s.json" "$tmp/A/my-sar.map" "$tmp/away/"
cd "$tmp/B" || exit 1
check_exit "golden check from folder B, scenario and map moved away" 0 '^identical: 3 episodes' golden check ../A/g.json
check_exit "an old golden file whose map is gone" 2 "my-sar\.map" golden check ../A/g-old.json
cd "$tmp" || exit 1
check_exit "a golden file whose stored map was edited" 1 '^differs: episode 0, step [0-9]+ ' golden check "$tmp/A/g-map.json"

# 2. Outputs' records hold the map's contents too (simulate's OUT.csv.json, run's summary.json).
cp "$tmp/away/s.json" "$tmp/away/my-sar.map" "$tmp/A/"
(cd "$tmp/A" && "$rpb" simulate --scenario s.json --episodes 2 --out sim.csv >/dev/null &&
  "$rpb" run --scenario s.json --episodes-per-pref 3 --prefs paper --out run >/dev/null 2>&1) || fail "simulate and run with the scenario"
python3 - "$tmp/A/sim.csv.json" "$tmp/A/run/summary.json" "$tmp/A/my-sar.map" <<'PY' && pass || fail "output records hold the map's contents"
import json, sys
text = open(sys.argv[3]).read()
for record in (json.load(open(sys.argv[1]))["scenario"], json.load(open(sys.argv[2]))["config"]["scenario"]):
    assert record["map"]["contents"] == text and record["contents"]["map"] == "my-sar.map", record
PY

# 3. An experiment resumes with the same scenario contents named from another folder (a copy at
# another path), and refuses changed contents, saying what differs.
printf '{\n  "world": "dst",\n  "backend": "grid",\n  "seed": 4\n}\n' >"$tmp/A/ex.json"
(cd "$tmp/A" && "$rpb" experiment stationary --scenario ex.json --scale quick --out "$tmp/ex" >/dev/null 2>&1) || fail "experiment in A"
cp "$tmp/A/ex.json" "$tmp/B/copy.json"
(cd "$tmp/B" && "$rpb" experiment stationary --scenario copy.json --scale quick --out "$tmp/ex" >/dev/null 2>"$tmp/err") && pass ||
  fail "the same scenario from folder B was refused: $(cat "$tmp/err")"
printf '{"seed": 4, "backend": "grid", "world": "dst"}\n' >"$tmp/B/reordered.json"
(cd "$tmp/B" && "$rpb" experiment stationary --scenario reordered.json --scale quick --out "$tmp/ex" >/dev/null 2>"$tmp/err") && pass ||
  fail "the same contents in another key order were refused: $(cat "$tmp/err")"
printf '{\n  "world": "dst",\n  "backend": "grid",\n  "seed": 5\n}\n' >"$tmp/B/changed.json"
cd "$tmp/B" || exit 1
check_exit "changed scenario contents" 1 "holds another experiment \(scenario 'seed' 4, not 5\); use another folder$" \
  experiment stationary --scenario changed.json --seed 4 --scale quick --out "$tmp/ex"
cd "$tmp" || exit 1

# 4. Golden check: 1 for "differs", 2 for an error; a return-only difference is reported at the
# episode's last step; the stored step hashes are verified.
printf '{\n  "world": "rg",\n  "dynamics": "force",\n  "seed": 3\n}\n' >"$tmp/rg.json"
"$rpb" golden record --scenario "$tmp/rg.json" --episodes 4 --out "$tmp/g.json" >/dev/null || fail "golden record rg"
check_exit "an unchanged golden file" 0 '^identical: 4 episodes$' golden check "$tmp/g.json"
python3 - "$tmp/g.json" "$tmp" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
out = sys.argv[2]
def write(name, edit):
    h = json.loads(json.dumps(g)); edit(h)
    open(f"{out}/{name}.json", "w").write(json.dumps(h))
def ret(h): h["episodes"][1]["returns"][0] += 1
def zero(h): h["episodes"][2]["step_hashes"] = "0" * len(h["episodes"][2]["step_hashes"])
def one(h):  # the third step's hash of episode 0, one digit changed
    s = h["episodes"][0]["step_hashes"]; d = "1" if s[16] != "1" else "2"
    h["episodes"][0]["step_hashes"] = s[:16] + d + s[17:]
def short(h): h["episodes"][0]["step_hashes"] = h["episodes"][0]["step_hashes"][:-8]
def algo(h): h["algo"] = "bogus"; h["train_episodes"] = 5
write("g-return", ret); write("g-zero", zero); write("g-one", one); write("g-short", short); write("g-algo", algo)
assert g["episodes"][0]["steps"] >= 3, "episode 0 is too short for the one-step edit"
PY
steps1=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["episodes"][1]["steps"])' "$tmp/g.json")
check_exit "a return-only difference at the episode's last step" 1 "^differs: episode 1, step $steps1 \(recorded $steps1 steps" golden check "$tmp/g-return.json"
check_exit "zeroed step hashes fail" 1 '^differs: episode 2, step 1 ' golden check "$tmp/g-zero.json"
check_exit "one edited step hash fails at its step" 1 '^differs: episode 0, step 3 ' golden check "$tmp/g-one.json"
check_exit "step hashes of the wrong length are an error" 2 "not a golden file: episode 0 needs steps >= 1, a hash of 16 hex digits and 8 per step" golden check "$tmp/g-short.json"
check_exit "an unknown algorithm is an error" 2 "unknown algorithm 'bogus'" golden check "$tmp/g-algo.json"
check_exit "an unreadable golden file is an error" 2 "no-such\.json" golden check "$tmp/no-such.json"
printf '{"format": "rpb-golden",' >"$tmp/g-bad.json"
check_exit "a golden file that is not JSON is an error" 2 "not a golden file" golden check "$tmp/g-bad.json"
check_exit "a golden check without its file is an error" 2 "file is required" golden check

# 5. Force-only settings under servo: refused when given (the one-line cases are in
# bad_inputs.tsv), never as defaults; a scenario's force settings apply under --dynamics force.
"$rpb" simulate --world sar --episodes 1 >/dev/null && pass || fail "servo with every force default refused"
printf '{\n  "world": "sar",\n  "physics": {"thrust": 12, "ticks_per_action": 4}\n}\n' >"$tmp/thrust.json"
"$rpb" simulate --scenario "$tmp/thrust.json" --dynamics force --episodes 1 >/dev/null && pass || fail "a scenario's thrust under --dynamics force"
printf '{\n  "world": "sar",\n  "physics": {"mass": 2, "ticks_per_action": 5}\n}\n' >"$tmp/servo.json"
"$rpb" simulate --scenario "$tmp/servo.json" --episodes 1 >/dev/null && pass || fail "servo settings in a servo scenario"

# 6. `--drift none` clears a scenario's drift (and is no force setting under servo).
printf '{\n  "world": "dst",\n  "dynamics": "force",\n  "drift": ["friction=2:6,every=2"]\n}\n' >"$tmp/drift.json"
"$rpb" run --scenario "$tmp/drift.json" --episodes-per-pref 4 --prefs paper --out "$tmp/drift" >/dev/null 2>&1 &&
  "$rpb" run --scenario "$tmp/drift.json" --drift none --episodes-per-pref 4 --prefs paper --out "$tmp/nodrift" >/dev/null 2>&1 || fail "runs with and without the scenario's drift"
python3 - "$tmp/drift" "$tmp/nodrift" <<'PY' && pass || fail "--drift none clears the scenario's drift"
import json, sys
with_drift, without = (json.load(open(d + "/summary.json"))["config"]["physics"]["drift"] for d in sys.argv[1:])
assert [d["parameter"] for d in with_drift] == ["friction"] and without == [], (with_drift, without)
assert "drift_friction" in open(sys.argv[1] + "/episodes.csv").readline()
assert "drift_" not in open(sys.argv[2] + "/episodes.csv").readline()
PY
"$rpb" simulate --world dst --drift none --episodes 1 >/dev/null && pass || fail "--drift none under servo"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
