#!/usr/bin/env bash
# The bad-input corpus: every case of a table (bad_inputs.tsv) run against rpb in a folder of
# fixtures, each asserting the exact outcome: a non-zero exit that is not a signal or a hang,
# exactly one stderr line "rpb: error: ..." matching the case's pattern, nothing on stdout, and
# the fixture folder unchanged byte for byte (no file created, none changed, none removed).
# Usage: bad_input_test.sh PATH_TO_RPB TABLE
set -u
rpb=$(realpath "$1")
table=$(realpath "$2")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
fix=$work/fix
mkdir -p "$fix"
chmod 755 "$work" "$fix"  # cases marked nobody run as an unprivileged user

# Fixtures.
cd "$fix" || exit 1
cp "$root"/maps/*.map .
mkdir adir adir.mp4 ro foreign frames-plus
echo "notes" >foreign/notes.txt
echo "not a frame" >frames-plus/readme.txt
echo "precious" >keep.csv
mkfifo fifo
printf '\v\n' >vt.map
printf 'world sar\nmap\nS.?\n..V\nend\n' >bad-char.map
printf 'world mo\x01on\nmap\n' >ctrl.map
printf 'world rg\nmap\nH.G\n...\nend\n' >rg-small.map
printf 'world dst\nmap\nS.\n.T\nend\nat 1 1 value=2e8\n' >rich.map
printf 'world dst\nmap\nS.\n.T\nend\nat 1 1 value=abc\n' >value.map
printf 'world sar\nmap\nSFV\n...\nend\nat 0 1 period=0\n' >period.map
printf 'world sar\nmap\nS.V\n\n...\nend\n' >blank.map
printf 'world sar\nmap\nS.V\n...\n' >no-end.map
printf 'world sar\nmap\nS.V\n..S\nend\n' >two-starts.map
printf 'world sar\nmap\nS#V\n##.\nend\n' >unreachable.map
python3 - <<'PY'
import struct
def sar(victims, rows=64, cols=64):
    first = 'S' + '.' * (cols - 1 - victims) + 'V' * victims
    return 'world sar\nmap\n' + '\n'.join([first] + ['.' * cols] * (rows - 1)) + '\nend\n'
open('states.map', 'w').write(sar(8))            # 8,388,608 states
open('plan-budget.map', 'w').write(sar(4))       # 2.65e8 outcome evaluations per plan
open('tall.map', 'w').write('world dst\nmap\nS.\n.T\n' + '..\n' * 63 + 'end\n')
open('wide.map', 'w').write('world dst\nmap\nS' + '.' * 64 + '\n')
open('word.map', 'w').write('x' * 500000 + '\n')
open('huge.map', 'w').write('#' * (1 << 21) + '\n')
path = '0,1' + ''.join(';0,1' if k % 2 else ';0,2' for k in range(4096))
open('path.map', 'w').write('world sar\nmap\nSF.\n..V\nend\nat 0 1 path=' + path + '\n')
# Scenarios: force-only settings under servo, duplicate keys, drift out of range.
open('servo-thrust.json', 'w').write('{\n  "world": "sar",\n  "physics": {\n    "thrust": 12\n  }\n}\n')
open('force-friction.json', 'w').write('{\n  "world": "dst",\n  "dynamics": "force",\n  "physics": {"friction": 3}\n}\n')
open('servo-drift.json', 'w').write('{\n  "world": "sar",\n  "drift": ["friction=1:2,every=5"]\n}\n')
open('dup.json', 'w').write('{\n  "world": "dst",\n  "world": "rg"\n}\n')
open('dup-physics.json', 'w').write('{\n  "dynamics": "force",\n  "physics": {\n    "thrust": 12,\n    "thrust": 13\n  }\n}\n')
open('drift-range.json', 'w').write('{\n  "dynamics": "force",\n  "drift": ["friction=8:2,every=5"]\n}\n')
open('drift-mass.json', 'w').write('{\n  "dynamics": "force",\n  "drift": [\n    "mass=0:1,every=5"\n  ]\n}\n')
open('drift-form.json', 'w').write('{\n  "dynamics": "force",\n  "drift": ["friction"]\n}\n')
open('neg.txt', 'w').write('0.5,0.5\n-0.2,1.2\n')
open('sum.txt', 'w').write('0.5,0.6\n')
open('nan.txt', 'w').write('nan,0.5\n')
open('gap.txt', 'w').write('0.5,,0.5\n')
open('trail.txt', 'w').write('0.5,0.5,\n')
open('three.txt', 'w').write('0.2,0.3,0.5\n')
open('word.txt', 'w').write('0.5,0.5x\n')
open('ctrl.txt', 'w').write('0.5\x1b[2J,0.5\n')
open('many.txt', 'w').write('0.5,0.5\n' * 1001)
open('comments.txt', 'w').write('# nothing but comments\n\n')
open('garbage.rpbcs', 'wb').write(b'garbage')
def forge(header, body=b''):
    h = header.encode()
    out = b'RPBCS\r\n\x1a' + struct.pack('<II', 1, len(h)) + h + body
    x = 0xcbf29ce484222325
    for c in out:
        x = ((x ^ c) * 0x100000001b3) & 0xffffffffffffffff
    return out + struct.pack('<Q', x)
policy = '{"w":[0.5,0.5],"beta":0,"value":[],"threshold":[]}'
def header(states, policies):
    return ('{"world":"dst","world_version":1,"algorithm":"rpb","states":%d,"actions":4,"objectives":2,"policies":[%s]}'
            % (states, ','.join([policy] * policies)))
empty = struct.pack('<dddI', 1.0, 1.0, 1.0, 0)
open('states.rpbcs', 'wb').write(forge(header(1 << 24, 1), empty))
open('policies.rpbcs', 'wb').write(forge(header(110, 1000), empty))
open('memory.rpbcs', 'wb').write(forge(header(1 << 20, 40), empty * 40))
open('nan.rpbcs', 'wb').write(forge(header(110, 1), struct.pack('<dddI', float('nan'), 1.0, 1.0, 0)))
open('newer.rpbcs', 'wb').write(forge(header(110, 1).replace('"world_version":1', '"world_version":9'), empty))
open('version.rpbcs', 'wb').write(forge('{"world":"dst","world_version":1.5,"algorithm":"rpb","states":110,"actions":4,'
                                        '"objectives":2,"policies":[]}'))
plan = '{"experiments":["phi"],"worlds":["%s"],"backend":"grid","scale":"quick","config":"paper","seed":0,"ticks_per_action":4}\n'
import os
for d, w in [('ex-dst', 'dst'), ('ex-rg', 'rg')]:
    os.mkdir(d)
    open(d + '/plan.json', 'w').write(plan % w)
PY
"$rpb" run --world dst --backend grid --runs 1 --episodes-per-pref 60 --out run-ok >/dev/null 2>&1 || { echo "FAIL: fixture run"; exit 1; }
head -c 300 run-ok/policies/run-000.rpbcs >truncated.rpbcs
# Experiment folders: two units of a quick grid plan (phi-0.05 and phi-0.30, run 0), the first
# moved into a folder of the bullet plan, into another unit's place, edited, and truncated; a
# plan of another seed; a merged folder.
"$rpb" experiment phi --world dst --backend grid --scale quick --shard 1/10 --out ex-grid >/dev/null 2>&1 ||
  { echo "FAIL: fixture experiment"; exit 1; }
unit=phi/dst/phi-0.05/run-000.json
for d in ex-moved ex-misplaced ex-edited ex-broken ex-seed; do mkdir -p "$d/phi/dst/phi-0.05"; done
sed 's/"grid"/"bullet"/' ex-grid/plan.json >ex-moved/plan.json
cp "ex-grid/$unit" ex-moved/$unit
cp ex-grid/plan.json ex-misplaced/plan.json
cp "ex-grid/$unit" ex-misplaced/phi/dst/phi-0.05/run-001.json
cp ex-grid/plan.json ex-edited/plan.json
sed 's/"gamma_c":\[[^,]*,/"gamma_c":[1000,/' "ex-grid/$unit" >ex-edited/$unit
cp ex-grid/plan.json ex-broken/plan.json
head -c 200 "ex-grid/$unit" >ex-broken/$unit
sed 's/"seed": 0/"seed": 7/' ex-grid/plan.json >ex-seed/plan.json
"$rpb" merge --out ex-merged ex-grid >/dev/null 2>&1 || { echo "FAIL: fixture merge"; exit 1; }
chmod 555 ro
# Cases run as an unprivileged user where one is available (root writes anywhere).
runas=()
if [ "$(id -u)" -eq 0 ]; then
  if command -v setpriv >/dev/null && id nobody >/dev/null 2>&1; then
    runas=(setpriv --reuid=nobody --regid=nogroup --clear-groups --)
  else
    runas=(skip)
  fi
fi

snapshot() {
  (cd "$fix" && find . -mindepth 1 -printf '%p %y %m %s\n' | LC_ALL=C sort &&
    find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
}
before=$(snapshot)
declare -A tally=()
passed=0 failed=0 skipped=0 number=0

while IFS=$'\t' read -r who pattern args; do
  [[ -z "$who" || "$who" == \#* ]] && continue
  number=$((number + 1))
  eval "argv=($args)"
  sub=${argv[0]:-rpb}
  case " worlds simulate bench pareto run render experiment merge " in *" $sub "*) ;; *) sub=rpb ;; esac
  tally[$sub]=$(( ${tally[$sub]:-0} + 1 ))
  prefix=()
  if [ "$who" = nobody ]; then
    if [ "${runas[0]:-}" = skip ]; then skipped=$((skipped + 1)); continue; fi
    prefix=("${runas[@]}")
  fi
  (cd "$fix" && timeout 120 "${prefix[@]}" "$rpb" "${argv[@]}" </dev/null >"$work/out" 2>"$work/err")
  rc=$?
  what="case $number (${argv[*]:0:6})"
  lines=$(wc -l <"$work/err")
  after=$(snapshot)
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 124 ]; then
    echo "FAIL: $what: exit $rc"; failed=$((failed + 1))
  elif [ "$lines" -ne 1 ] || [ "$(wc -c <"$work/err")" -gt 520 ]; then
    echo "FAIL: $what: $lines stderr lines: $(head -c 600 "$work/err")"; failed=$((failed + 1))
  elif ! grep -qE -e "^rpb: error: .*$pattern" "$work/err"; then
    echo "FAIL: $what: '$(cat "$work/err")' does not match '$pattern'"; failed=$((failed + 1))
  elif [ -s "$work/out" ]; then
    echo "FAIL: $what: wrote to stdout"; failed=$((failed + 1))
  elif [ "$after" != "$before" ]; then
    echo "FAIL: $what: the fixture folder changed:"; diff <(echo "$before") <(echo "$after") | head -5
    failed=$((failed + 1))
    before=$after
  else
    passed=$((passed + 1))
  fi
done <"$table"

for sub in worlds simulate bench pareto run render experiment merge rpb; do printf '%s %s, ' "$sub" "${tally[$sub]:-0}"; done
echo "cases: $number"
echo "$passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ] && [ "$number" -ge 80 ]
