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
  if ! grep -qE -e "$pattern" "$tmp/err"; then fail "$what: '$(cat "$tmp/err")' does not match '$pattern'"; return; fi
  if [ -s "$tmp/out" ]; then fail "$what: wrote to stdout"; return; fi
  pass
}

# The worlds table.
out=$("$rpb" worlds) || fail "worlds exited non-zero"
# Every canonical map's world is listed.
for m in "$(dirname "$0")"/../../maps/*.map; do w=$(basename "$m" .map); grep -qE "^$w +" <<<"$out" && pass || fail "worlds does not list $w"; done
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

# run: outputs, identical for any --jobs, errors.
"$rpb" run --world dst --backend grid --runs 3 --episodes-per-pref 100 --jobs 1 --out "$tmp/j1" >/dev/null 2>&1 || fail "run --jobs 1"
"$rpb" run --world dst --backend grid --runs 3 --episodes-per-pref 100 --jobs 2 --out "$tmp/j2" >/dev/null 2>&1 || fail "run --jobs 2"
for f in episodes.csv summary.json policies/run-000.rpbcs policies/run-002.rpbcs; do
  cmp -s "$tmp/j1/$f" "$tmp/j2/$f" && pass || fail "--jobs 1 and --jobs 2 differ in $f"
done
[ "$(head -1 "$tmp/j1/episodes.csv")" = "run,pref_index,episode,steps,terminated,scalarized,w_time,w_treasure,time,treasure" ] && pass || fail "episodes.csv header: $(head -1 "$tmp/j1/episodes.csv")"
[ "$(wc -l <"$tmp/j1/episodes.csv")" -eq $((3 * 9 * 100 + 1)) ] && pass || fail "episodes.csv rows"
python3 - "$tmp/j1/summary.json" <<'PY' && pass || fail "summary.json contents"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["config"]["rpb"] == {"phi": 0.15, "distance": "euclidean", "robustness": "stability"}, s["config"]
assert s["config"]["episodes_per_preference"] == 100 and s["config"]["runs"] == 3
assert len(s["seeds"]["runs"]) == 3 and len(s["preferences"]) == 9 and len(s["changes"]) == 8
assert set(s["preferences"][0]["gamma_c"]) == {"mean", "sd"} and "mean" in s["mean_loss"]
assert s["world"]["version"] == 1 and s["rpb_version"]
PY
[ -f "$tmp/j1/timing.json" ] && pass || fail "timing.json missing"
printf '0.5,0.5\n-0.2,1.2\n' >"$tmp/neg.txt"
printf '0.5,0.6\n' >"$tmp/sum.txt"
printf 'nan,0.5\n' >"$tmp/nan.txt"
expect_error "negative weight" "neg.txt:2: preference has a negative weight" run --world dst --prefs "$tmp/neg.txt" --out "$tmp/e1"
expect_error "weights not summing to 1" "sum.txt:1: preference has weights that sum to 1.1, not 1" run --world dst --prefs "$tmp/sum.txt" --out "$tmp/e2"
expect_error "NaN weight" "nan.txt:1: preference has a weight that is not a finite number" run --world dst --prefs "$tmp/nan.txt" --out "$tmp/e3"
expect_error "phi zero" "--phi: must be a number > 0" run --world dst --phi 0 --out "$tmp/e4"
expect_error "phi beyond the largest distance" "phi 1.5 is beyond the largest euclidean distance" run --world dst --phi 1.5 --out "$tmp/e5"
expect_error "phi beyond the largest cosine distance" "phi 1.2 is beyond the largest cosine distance" run --world dst --phi 1.2 --distance cosine --out "$tmp/e5"
expect_error "unknown algorithm" "unknown algorithm 'dqn'" run --world dst --algo dqn --out "$tmp/e6"
expect_error "unknown distance" "unknown distance 'chebyshev'" run --world dst --distance chebyshev --out "$tmp/e7"
expect_error "unknown robustness" "unknown robustness metric 'sharpe'" run --world dst --robustness sharpe --out "$tmp/e8"
expect_error "zero episodes" "--episodes-per-pref: must be a whole number from 1 to 1000000" run --world dst --episodes-per-pref 0 --out "$tmp/e10"
expect_error "window beyond the episodes" "window must be 1 to 40" run --world dst --episodes-per-pref 40 --window 41 --out "$tmp/e11"
expect_error "missing --out" "out" run --world dst
expect_error "RPB that never bootstraps" "RPB would never bootstrap: no change of the schedule has a cosine distance above phi 0.35 \(the largest is 0.2[0-9]*\)" \
  run --world sar --backend grid --algo rpb --distance cosine --phi 0.35 --out "$tmp/e12"
expect_error "unknown configuration" "unknown configuration 'best'" run --world dst --config best --out "$tmp/e13"
expect_error "unknown initial values" "unknown initial values 'random:1,0'" run --world dst --init random:1,0 --out "$tmp/e14"
expect_error "unknown state encoding" "unknown state encoding 'full'" run --world dst --state full --out "$tmp/e15"
# Fewer episodes per preference than the default window of 50: the window shrinks to fit.
"$rpb" run --world dst --backend grid --algo sql --episodes-per-pref 20 --runs 1 --out "$tmp/w20" >/dev/null 2>&1 &&
  python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["config"]; assert c["window"]==20, c' "$tmp/w20/summary.json" &&
  pass || fail "--episodes-per-pref 20 without --window"
# The paper configuration: random initial values, the paper's state encoding, recorded; RPB bootstraps.
"$rpb" run --world sar --backend grid --config paper --episodes-per-pref 30 --runs 2 --out "$tmp/paper" >/dev/null 2>&1 &&
  python3 - "$tmp/paper/summary.json" <<'PY' && pass || fail "paper configuration summary"
import json, sys
s = json.load(open(sys.argv[1]))
c = s["config"]
assert c["preset"] == "paper" and c["state"] == "paper" and c["sql"]["initial_values"] == "random:0,1", c
assert s["world"]["states"] == 81 * 8, s["world"]
assert s["bootstraps"]["mean"] == 4, s["bootstraps"]  # 5 of the 8 changes exceed the Euclidean phi 0.25; the first hands back its own policy
assert all("greedy_end" in p for p in s["preferences"]) and "mean_greedy_loss" in s
PY
expect_error "existing run kept" "already holds a run" run --world dst --backend grid --episodes-per-pref 60 --out "$tmp/j1"
cmp -s "$tmp/j1/summary.json" "$tmp/j2/summary.json" && pass || fail "a refused run changed the existing summary"
for d in e1 e2 e3 e4 e5 e6 e7 e8 e10 e11 e12 e13 e14 e15; do [ -e "$tmp/$d/summary.json" ] && fail "$d left a summary"; done; pass

# pareto prints the exact CCS.
out=$("$rpb" pareto --world dst) || fail "pareto exited non-zero"
[ "$(echo "$out" | head -1)" = "time,treasure,w_time_from,w_time_to" ] && pass || fail "pareto header: $out"
[ "$(echo "$out" | wc -l)" -eq 3 ] && pass || fail "dst CCS should have two points: $out"
[ "$("$rpb" pareto --world dst-convex --gamma 0.99 | wc -l)" -eq 11 ] && pass || fail "dst-convex gamma 0.99 should have ten points"
# --front pareto prints the whole front: Deep Sea Treasure's ten published points, concave ones too.
out=$("$rpb" pareto --world dst --front pareto) || fail "pareto --front pareto exited non-zero"
[ "$(echo "$out" | head -1)" = "time,treasure" ] && pass || fail "pareto front header: $out"
[ "$(echo "$out" | sed -n 2p)" = "-19,124" ] && [ "$(echo "$out" | sed -n 6p)" = "-9,16" ] && [ "$(echo "$out" | wc -l)" -eq 11 ] && pass || fail "dst front: $out"
expect_error "pareto front beyond the budget" "needs more than .* vector comparisons; its convex coverage set is within reach" pareto --world sar --front pareto
expect_error "pareto unknown front" "--front: .*not in" pareto --world dst --front convex
expect_error "pareto gamma out of range" "--gamma: must be a number in \[0, 1\]" pareto --world dst --gamma 1.5

# The comparison algorithms run through the same command, deterministic for any --jobs.
for algo in ols tlo rfpb; do
  "$rpb" run --world dst --backend grid --algo "$algo" --runs 2 --episodes-per-pref 60 --max-offline-episodes 1000 --jobs 1 --out "$tmp/$algo-1" >/dev/null 2>&1 || fail "$algo --jobs 1"
  "$rpb" run --world dst --backend grid --algo "$algo" --runs 2 --episodes-per-pref 60 --max-offline-episodes 1000 --jobs 2 --out "$tmp/$algo-2" >/dev/null 2>&1 || fail "$algo --jobs 2"
  cmp -s "$tmp/$algo-1/summary.json" "$tmp/$algo-2/summary.json" && cmp -s "$tmp/$algo-1/episodes.csv" "$tmp/$algo-2/episodes.csv" && pass || fail "$algo differs between --jobs 1 and 2"
  python3 -c 'import json,sys; q=json.load(open(sys.argv[1]))["coverage_quality"]; assert q["true_cardinality"]["mean"] == 2' "$tmp/$algo-1/summary.json" && pass || fail "$algo summary has no coverage quality"
done
"$rpb" run --world dst --backend grid --robustness regret --runs 1 --episodes-per-pref 60 --out "$tmp/regret" >/dev/null 2>&1 && pass || fail "rpb with the regret metric"
expect_error "unknown execution mode" "unknown execution mode 'online'" run --world dst --algo ols --execution online --out "$tmp/e12"

# render: a video of a saved policy, and clear errors.
"$rpb" render --world dst --policy "$tmp/j1/policies/run-000.rpbcs" --pref 0.2,0.8 --width 320 --height 240 --out "$tmp/v.mp4" --frames "$tmp/frames" >/dev/null 2>&1 && pass || fail "render a saved policy"
[ -s "$tmp/v.mp4" ] && [ -s "$tmp/frames/frame-000000.png" ] && pass || fail "render wrote no video or frames"
"$rpb" render --world rg --width 160 --height 120 --episodes 1 --out "$tmp/r.avi" >/dev/null 2>&1 && [ -s "$tmp/r.avi" ] && pass || fail "render a random policy to avi"
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['command'] == 'render' and r['world'] == 'rg' and r['video'].endswith('r.avi') and r['scenario'] is None and 'physics' in r, r" "$tmp/r.avi.json" && pass || fail "render's record beside the video"
expect_error "policy for another world" "the policy file is for world 'dst', not 'rg'" render --world rg --policy "$tmp/j1/policies/run-000.rpbcs" --out "$tmp/x.mp4"
printf 'garbage' >"$tmp/bad.rpbcs"
expect_error "corrupt policy file" "bad.rpbcs: not a coverage-set file" render --world dst --policy "$tmp/bad.rpbcs" --out "$tmp/x.mp4"
expect_error "unwritable video path" "does not exist" render --world dst --out "$tmp/no/dir/x.mp4"
expect_error "bad video extension" "must end in .mp4 or .avi" render --world dst --out "$tmp/x.mkv"
expect_error "bad preference" "--pref: preference has weights that sum to 1.2, not 1" render --world dst --pref 0.5,0.7 --out "$tmp/x.mp4"
expect_error "odd frame size" "must be even" render --world dst --width 321 --out "$tmp/x.mp4"
[ ! -e "$tmp/x.mp4" ] && pass || fail "a failed render left a video"

# experiment: resuming after lost runs gives the same files; errors.
"$rpb" experiment all --world dst --backend grid --scale quick --out "$tmp/ex" >/dev/null 2>&1 || fail "quick experiment"
cp -r "$tmp/ex" "$tmp/ex-full"
rm "$tmp/ex/phi/dst/phi-0.05/run-000.json" "$tmp/ex/stationary/dst/ols/run-001.json" "$tmp/ex/results.json"
"$rpb" experiment all --world dst --backend grid --scale quick --out "$tmp/ex" >/dev/null 2>&1 || fail "resumed experiment"
diff -r -x timing.json "$tmp/ex" "$tmp/ex-full" >/dev/null && pass || fail "a resumed experiment differs from an uninterrupted one"
expect_error "unknown experiment" "unknown experiment 'bogus'" experiment bogus --out "$tmp/e13"
expect_error "bad shard" "--shard '3/2' must be K/N" experiment all --shard 3/2 --out "$tmp/e14"
expect_error "another design in the folder" "holds another experiment" experiment all --world rg --backend grid --scale quick --out "$tmp/ex"
expect_error "merge of a non-experiment" "is not an experiment folder" merge --out "$tmp/e15" "$tmp/frames"
# experiment --scenario: the file gives the world, backend and seed, an option overrides it,
# plan.json records it (path and contents); a key the plan fixes is refused, naming it and its line.
printf '{\n  "world": "rg",\n  "backend": "grid",\n  "seed": 4\n}\n' >"$tmp/exs.json"
"$rpb" experiment stationary --scenario "$tmp/exs.json" --world dst --scale quick --out "$tmp/exs" >/dev/null 2>&1 || fail "experiment --scenario"
python3 - "$tmp/exs/plan.json" "$tmp/exs.json" <<'PY' && pass || fail "plan.json records the scenario and its values"
import json, sys
p = json.load(open(sys.argv[1]))
assert p["worlds"] == ["dst"] and p["backend"] == "grid" and p["seed"] == 4, p
assert p["scenario"]["path"] == sys.argv[2] and p["scenario"]["contents"] == {"world": "rg", "backend": "grid", "seed": 4}, p["scenario"]
PY
expect_error "experiment resumed without its scenario" "holds another experiment \(scenario " experiment stationary --world dst --backend grid --seed 4 --scale quick --out "$tmp/exs"
printf '{\n  "world": "dst",\n  "dynamics": "force"\n}\n' >"$tmp/exbad.json"
expect_error "experiment scenario key the plan fixes" "exbad.json:3: 'dynamics' does not apply to an experiment \(it takes world, backend, physics.ticks_per_action, seed\)" experiment stationary --scenario "$tmp/exbad.json" --out "$tmp/e16"
printf '{\n  "physics": {\n    "ticks_per_action": 4,\n    "thrust": 3\n  }\n}\n' >"$tmp/exbad2.json"
expect_error "experiment scenario physics key" "exbad2.json:4: 'physics.thrust' does not apply to an experiment" experiment stationary --scenario "$tmp/exbad2.json" --out "$tmp/e17"

# An interrupted run leaves no file that looks whole.
"$rpb" run --world sar --runs 50 --jobs 1 --out "$tmp/killed" >/dev/null 2>&1 &
pid=$!
sleep 0.5
kill -TERM "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
[ ! -e "$tmp/killed/summary.json" ] && [ ! -e "$tmp/killed/episodes.csv" ] && pass || fail "an interrupted run left output files"

# Output folders: --force replaces a whole run, a folder in use is refused, a killed run's lock
# and leftovers block nothing.
"$rpb" run --world dst --backend grid --runs 3 --episodes-per-pref 50 --out "$tmp/f" >/dev/null 2>&1 || fail "run of 3"
"$rpb" run --world dst --backend grid --runs 1 --episodes-per-pref 50 --force --out "$tmp/f" >/dev/null 2>&1 || fail "--force"
[ "$(ls "$tmp/f/policies")" = "run-000.rpbcs" ] && pass || fail "--force kept the old set's policies: $(ls "$tmp/f/policies")"
"$rpb" run --world sar --runs 50 --jobs 1 --out "$tmp/busy" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -e "$tmp/.busy.rpb-new-$pid" ] && break; sleep 0.1; done  # locked, staging begun
expect_error "a folder in use" "'.*busy' is in use by another rpb \\(process $pid\\)" run --world dst --backend grid --out "$tmp/busy"
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
"$rpb" run --world dst --backend grid --episodes-per-pref 50 --out "$tmp/busy" >/dev/null 2>&1 && pass || fail "a killed run's lock blocked the next"
[ -z "$(ls -A "$tmp" | grep -E '^\.busy\.rpb-')" ] && pass || fail "leftovers of the killed run: $(ls -A "$tmp")"

# Force dynamics: a run replays bit-identically for a seed on any --jobs, and records its physics.
for j in 1 2; do
  "$rpb" run --world sar --dynamics force --runs 3 --episodes-per-pref 20 --prefs paper --jobs $j --out "$tmp/force-$j" >/dev/null 2>&1 || fail "force run --jobs $j"
done
cmp -s "$tmp/force-1/episodes.csv" "$tmp/force-2/episodes.csv" && cmp -s "$tmp/force-1/summary.json" "$tmp/force-2/summary.json" && pass || fail "force dynamics differs between --jobs 1 and 2"
python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["config"]["physics"]; assert p["dynamics"]=="force" and p["thrust_n"]==16, p' "$tmp/force-1/summary.json" && pass || fail "force run summary lacks its physics"
expect_error "unknown dynamics" "unknown dynamics 'jet' \(expected servo or force\)" simulate --dynamics jet
expect_error "force on the grid" "force dynamics needs the bullet backend" simulate --dynamics force --backend grid
expect_error "restitution out of range" "--restitution: must be a number in \[0, 1\]" simulate --dynamics force --restitution 2
# Rolling debris: replays bit-identically on any --jobs, recorded in the summary; servo refuses it.
for j in 1 2; do
  "$rpb" run --world sar --dynamics force --debris on --runs 3 --episodes-per-pref 10 --prefs paper --jobs $j --out "$tmp/debris-$j" >/dev/null 2>&1 || fail "debris run --jobs $j"
done
cmp -s "$tmp/debris-1/episodes.csv" "$tmp/debris-2/episodes.csv" && cmp -s "$tmp/debris-1/summary.json" "$tmp/debris-2/summary.json" && pass || fail "debris differs between --jobs 1 and 2"
python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["config"]["physics"]; assert len(p["debris"])==3 and p["debris"][0]["mass_kg"]==2, p' "$tmp/debris-1/summary.json" && pass || fail "debris run summary lacks its debris"
python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["config"]["physics"]; assert "debris" not in p, p' "$tmp/force-1/summary.json" && pass || fail "a run without debris records some"
expect_error "debris in servo" "rolling debris needs the force dynamics" simulate --debris on
expect_error "debris not on or off" "--debris must be on or off, got 'maybe'" simulate --dynamics force --debris maybe
# Pursuing enemies: replay bit-identically on any --jobs, recorded in the summary; servo and a
# world without pursuers refuse them.
for j in 1 2; do
  "$rpb" run --world rg --dynamics force --pursuit on --runs 3 --episodes-per-pref 10 --prefs paper --jobs $j --out "$tmp/pursuit-$j" >/dev/null 2>&1 || fail "pursuit run --jobs $j"
done
cmp -s "$tmp/pursuit-1/episodes.csv" "$tmp/pursuit-2/episodes.csv" && cmp -s "$tmp/pursuit-1/summary.json" "$tmp/pursuit-2/summary.json" && pass || fail "pursuit differs between --jobs 1 and 2"
python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["config"]["physics"]["pursuit"]; assert p["kind"]=="enemy" and p["zone_m"]==2.5 and p["speed_m_per_s"]==2, p' "$tmp/pursuit-1/summary.json" && pass || fail "pursuit run summary lacks its pursuit"
expect_error "pursuit in servo" "pursuing enemies need the force dynamics \(--dynamics force\)$" simulate --world rg --pursuit on
expect_error "pursuit not on or off" "--pursuit must be on or off, got 'maybe'" simulate --world rg --dynamics force --pursuit maybe

# Scenario files: values, command-line overrides, the record in outputs, line-precise errors.
cat >"$tmp/s.json" <<'JSON'
{
  "world": "dst",
  "dynamics": "force",
  "physics": {
    "thrust": 12,
    "friction": 3
  },
  "seed": 5
}
JSON
"$rpb" run --scenario "$tmp/s.json" --episodes-per-pref 5 --prefs paper --friction 2.5 --out "$tmp/scen" >/dev/null 2>&1 || fail "run --scenario"
python3 - "$tmp/scen/summary.json" <<'PY' && pass || fail "scenario values, overrides and record"
import json, sys
j = json.load(open(sys.argv[1]))
c = j["config"]
assert c["world"] == "dst" and c["physics"]["dynamics"] == "force", c
assert c["physics"]["thrust_n"] == 12 and c["physics"]["friction_per_s"] == 2.5, c["physics"]
assert c["scenario"]["contents"]["physics"]["thrust"] == 12, c["scenario"]
assert j["seeds"]["base"] == 5, j["seeds"]
PY
"$rpb" simulate --scenario "$tmp/s.json" --episodes 3 >"$tmp/sim1" && "$rpb" simulate --scenario "$tmp/s.json" --episodes 3 >"$tmp/sim2" && cmp -s "$tmp/sim1" "$tmp/sim2" && pass || fail "simulate --scenario replays"
# Every output file records the scenario it ran: simulate's CSV and render's video have OUT.json
# beside them (command, scenario path and contents, physics); the CSV itself is unchanged.
"$rpb" simulate --scenario "$tmp/s.json" --episodes 3 --friction 2.5 --out "$tmp/sim3.csv" >/dev/null && cmp -s "$tmp/sim3.csv" <("$rpb" simulate --scenario "$tmp/s.json" --episodes 3 --friction 2.5) && pass || fail "simulate --out writes the CSV it prints"
python3 - "$tmp/sim3.csv.json" "$tmp/s.json" <<'PY' && pass || fail "simulate's record"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["format"] == "rpb-output" and r["command"] == "simulate" and r["episodes"] == 3 and r["seed"] == 5, r
assert r["scenario"]["path"] == sys.argv[2] and r["scenario"]["contents"]["physics"]["thrust"] == 12, r["scenario"]
assert r["physics"]["dynamics"] == "force" and r["physics"]["thrust_n"] == 12 and r["physics"]["friction_per_s"] == 2.5, r["physics"]
PY
"$rpb" simulate --world dst --episodes 1 --out "$tmp/sim4.csv" >/dev/null && python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['scenario'] is None and r['physics']['dynamics'] == 'servo', r" "$tmp/sim4.csv.json" && pass || fail "simulate's record without a scenario"
printf '{\n  "world": "dst",\n  "physics": {\n    "thrust": -1\n  }\n}\n' >"$tmp/bad1.json"
expect_error "scenario value out of range" "bad1.json:4: 'physics.thrust' must be a number in \[0, " simulate --scenario "$tmp/bad1.json"
printf '{\n  "world": "dst",\n  "gravity": 9.8\n}\n' >"$tmp/bad2.json"
expect_error "scenario unknown key" "bad2.json:3: unknown key 'gravity'" simulate --scenario "$tmp/bad2.json"
printf '{\n  "world": "dst",\n  "dynamics": "force",,\n}\n' >"$tmp/bad3.json"
expect_error "scenario syntax" "bad3.json:3: not valid JSON" simulate --scenario "$tmp/bad3.json"
printf '{\n  "world": "mars"\n}\n' >"$tmp/bad4.json"
printf '{\n  "world": "dst",\n  "physics": {"mass": 1e3084}\n}\n' >"$tmp/bad5.json"
expect_error "scenario number beyond double" "bad5.json:3: not valid JSON: number overflow parsing '1e3084'" simulate --scenario "$tmp/bad5.json"
expect_error "scenario unknown world" "bad4.json:2: 'world' is 'mars'" simulate --scenario "$tmp/bad4.json"
# The command line and the scenario take the same ranges (rpb/runs/limits.h): an action of
# 1e-7 s and a relocated fraction of 1e-10 are accepted by both, an action of 0 s refused by both
# with the same open interval.
"$rpb" simulate --world dst --backend grid --action-seconds 1e-7 --nonstationary --relocate-fraction 1e-10 --episodes 1 >/dev/null && pass || fail "tiny action and fraction on the command line"
printf '{\n  "world": "dst",\n  "backend": "grid",\n  "physics": {"action_seconds": 1e-7},\n  "nonstationary": {"fraction": 1e-10}\n}\n' >"$tmp/tiny.json"
"$rpb" simulate --scenario "$tmp/tiny.json" --episodes 1 >/dev/null && pass || fail "tiny action and fraction in a scenario"
expect_error "zero action on the command line" "--action-seconds: must be a number in \(0, 60\]" simulate --world dst --action-seconds 0
printf '{\n  "world": "dst",\n  "physics": {"action_seconds": 0}\n}\n' >"$tmp/zero.json"
expect_error "zero action in a scenario" "zero.json:3: 'physics.action_seconds' must be a number in \(0, 60\], got 0" simulate --scenario "$tmp/zero.json"

# Golden runs: a replay of the same scenario is identical (exit 0); a changed behaviour is found
# at its first episode and step (exit 1).
"$rpb" golden record --scenario "$tmp/s.json" --episodes 4 --out "$tmp/golden.json" >/dev/null || fail "golden record"
out=$("$rpb" golden check "$tmp/golden.json"); rc=$?
[ $rc -eq 0 ] && grep -q '^identical: 4 episodes' <<<"$out" && pass || fail "golden check of an unchanged scenario: $rc $out"
python3 - "$tmp/golden.json" "$tmp/golden-changed.json" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
g["scenario"]["contents"]["physics"]["friction"] = 3.01  # a behavioural change
json.dump(g, open(sys.argv[2], "w"))
PY
out=$("$rpb" golden check "$tmp/golden-changed.json"); rc=$?
[ $rc -eq 1 ] && grep -qE '^differs: episode 0, step [0-9]+ ' <<<"$out" && pass || fail "golden check of a changed behaviour: $rc $out"
"$rpb" golden record --scenario "$tmp/s.json" --algo sql --train-episodes 5 --episodes 2 --out "$tmp/golden-sql.json" >/dev/null || fail "golden record --algo"
"$rpb" golden check "$tmp/golden-sql.json" | grep -q '^identical: 2 episodes and the learning run' && pass || fail "golden check --algo"
expect_error "golden record without a scenario" "golden record needs --scenario FILE" golden record --out "$tmp/g2.json"
echo '{"format":"other"}' >"$tmp/notgolden.json"
expect_error "not a golden file" "not a golden file" golden check "$tmp/notgolden.json"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
