#!/usr/bin/env bash
# The experiment report (scripts/report.py, docs/rendering.md "Reports") opened in headless
# Chromium: every image decodes (naturalWidth > 0), every video reaches readyState >= 2 with a
# positive duration, and the console shows no error. The report is built from a quick-scale
# stationary comparison on DST (grid backend, a few seconds) with the figures of a documented
# experiment folder (docs/results/paper-grid) laid beside it: one world, two algorithms, each
# filmed from the coverage set the experiment saved (docs/experiments.md, "Saved coverage sets").
# Usage: report_browser_test.sh RPB_EXE SOURCE_DIR
set -euo pipefail
rpb=$1
src=$2
command -v chromium >/dev/null || { echo "chromium is not installed"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$rpb" experiment stationary --world dst --backend grid --scale quick --jobs 2 --out "$dir/exp" >/dev/null 2>&1
cp -r "$src/docs/results/paper-grid/figures" "$dir/exp/figures"
/usr/bin/python3 "$src/scripts/report.py" "$dir/exp" --out "$dir/exp/report" --rpb "$rpb" --worlds dst \
  --algorithms sql,rpb --size 320x240 >/dev/null
# Both videos come from the saved sets, and the figure draws their policies' value vectors.
for algo in sql rpb; do
  grep -q "saved coverage set stationary/dst/$algo/policy-000.rpbcs in its run's layout" "$dir/exp/report/index.html" ||
    fail "$algo was not filmed from its saved coverage set"
done
grep -q "trained for this report" "$dir/exp/report/index.html" && fail "a policy was trained for the report"
[ "$(grep -o "its set holds [0-9]* polic" "$dir/exp/report/index.html" | wc -l)" -eq 2 ] ||
  fail "the learned sets' value vectors are missing"

# A folder that is no experiment's: one line, non-zero exit, no page.
if /usr/bin/python3 "$src/scripts/report.py" "$dir" --out "$dir/none" --rpb "$rpb" 2>"$dir/err"; then
  fail "a folder without plan.json was accepted"
fi
[ "$(wc -l <"$dir/err")" -eq 1 ] || fail "expected one error line, got: $(cat "$dir/err")"
[ ! -e "$dir/none/index.html" ] || fail "a page was written for a bad folder"

# Bad runs: one line, non-zero exit; one that fails while filming leaves the report there as it was
# and nothing half-written beside it.
one_line_failure() {  # WHAT ARGS...
  local what=$1
  shift
  if /usr/bin/python3 "$src/scripts/report.py" "$@" 2>"$dir/err" >/dev/null; then fail "$what was accepted"; fi
  [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "$what: expected one error line, got: $(cat "$dir/err")"
}
before=$(cd "$dir/exp/report" && find . -type f -exec md5sum {} + | sort)
printf '#!/usr/bin/env bash\n[ "$1" = render ] && { echo "render failed" >&2; exit 1; }\nexec "%s" "$@"\n' "$rpb" \
  >"$dir/failing-rpb"
chmod +x "$dir/failing-rpb"
one_line_failure "a report whose filming fails" "$dir/exp" --out "$dir/exp/report" --rpb "$dir/failing-rpb" \
  --worlds dst --algorithms sql --size 320x240
one_line_failure "an unknown algorithm" "$dir/exp" --out "$dir/exp/report" --rpb "$rpb" --algorithms sql,nope
one_line_failure "an odd size" "$dir/exp" --out "$dir/exp/report" --rpb "$rpb" --size 321x240
one_line_failure "a missing rpb" "$dir/exp" --out "$dir/exp/report" --rpb "$dir/no-such-rpb"
touch "$dir/a-file"
one_line_failure "--out naming a file" "$dir/exp" --out "$dir/a-file" --rpb "$rpb"
[ "$(cd "$dir/exp/report" && find . -type f -exec md5sum {} + | sort)" = "$before" ] ||
  fail "a failed run changed the existing report"
[ -z "$(find "$dir/exp" -maxdepth 1 -name '.report.partial-*')" ] || fail "a failed run left a partial report"

page="$dir/exp/report/index.html"
[ -s "$page" ] || fail "no page"
# The check runs in the page: the script is added to a copy beside it, so the videos' relative
# paths still hold.
python3 - "$page" "$dir/exp/report/check.html" <<'PY'
import sys
page = open(sys.argv[1]).read()
probe = """<script>
window.__errors = [];
window.addEventListener('error', e => window.__errors.push('error: ' + (e.message || (e.target && (e.target.src || e.target.tagName)))), true);
const origError = console.error;
console.error = (...a) => { window.__errors.push('console: ' + a.join(' ')); origError(...a); };
window.addEventListener('load', () => {
  const imgs = [...document.images], vids = [...document.querySelectorAll('video')];
  const verdict = () => {
    const badImg = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt);
    const badVid = vids.filter(v => !(v.readyState >= 2 && v.duration > 0)).map(v => v.src.split('/').pop() + ':' + v.readyState);
    document.body.setAttribute('data-check', JSON.stringify({images: imgs.length, videos: vids.length, badImg, badVid, errors: window.__errors}));
  };
  let waiting = vids.length;
  if (!waiting) verdict();
  vids.forEach(v => {
    const done = () => { if (--waiting === 0) verdict(); };
    if (v.readyState >= 2) done(); else { v.addEventListener('loadeddata', done, {once: true}); v.addEventListener('error', done, {once: true}); }
    v.load();
  });
  setTimeout(verdict, 20000);
});
</script>"""
open(sys.argv[2], "w").write(page.replace("<head>", "<head>" + probe, 1))
PY
# The page's verdict comes after its videos load or after 20 s of Chromium's virtual time,
# which runs ahead of the media decoder on a loaded machine: a video still loading then (readyState
# below 2) is looked at again in a fresh browser, up to three times in all, so a video that never
# loads fails on the third; a broken image or a page error fails at once.
for attempt in 1 2 3; do
  timeout 120 chromium --headless=new --no-sandbox --disable-gpu --mute-audio --virtual-time-budget=30000 \
    --enable-logging=stderr --v=0 --dump-dom "file://$dir/exp/report/check.html" >"$dir/dom" 2>"$dir/log" || true
  check=$(grep -o "data-check=\"[^\"]*\"" "$dir/dom" | head -1 | sed 's/^data-check="//; s/"$//; s/&quot;/"/g; s/&amp;/\&/g')
  [ -n "$check" ] || fail "the page's check did not run: $(tail -3 "$dir/log")"
  echo "check ($attempt): $check"
  verdict=0
  python3 - "$check" <<'PY' || verdict=$?
import json, sys
c = json.loads(sys.argv[1])
ok = c["images"] >= 5 and c["videos"] == 2 and not c["badImg"] and not c["badVid"] and not c["errors"]
still_loading = not c["badImg"] and not c["errors"] and all(v.endswith((":0", ":1")) for v in c["badVid"])
if not ok:
    print("FAIL:", c)
sys.exit(0 if ok else (2 if still_loading else 1))
PY
  [ "$verdict" -eq 0 ] && break
  [ "$verdict" -eq 2 ] && [ "$attempt" -lt 3 ] || exit 1
done
# Console errors the page's own hooks cannot see (a failed resource load, a script error).
if grep -E 'CONSOLE.*(Uncaught|Error|Failed)' "$dir/log"; then fail "console errors"; fi
echo "ok"
