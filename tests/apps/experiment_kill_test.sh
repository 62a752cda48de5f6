#!/usr/bin/env bash
# kill -9 at seeded random moments of `rpb experiment` and `rpb merge`, then the same command
# again, and two commands on one folder at once.
# - A killed experiment leaves only whole unit files (each byte-identical to an uninterrupted
#   run's); resuming it gives a folder byte-identical to an uninterrupted run's (timing.json
#   aside) and leaves nothing beside it.
# - A killed merge, into a new folder or into a merged folder of fewer shards, leaves nothing, the
#   old merged folder or the new one, never a mix; rerunning it gives the files of an
#   uninterrupted merge, which are the unsharded experiment's.
# - While an experiment holds its folder, a second experiment and a merge into it fail at once
#   with the "in use" line and touch nothing; the first finishes as if alone.
# Usage: experiment_kill_test.sh PATH_TO_RPB [SEED] [KILLS]
set -u
rpb=$(realpath "$1")
seed=${2:-14}
kills=${3:-8}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

args=(experiment phi --world dst --backend grid --scale quick --jobs 1)
now() { date +%s%N; }
start=$(now)
"$rpb" "${args[@]}" --out "$tmp/reference" >/dev/null 2>&1 || { echo "FAIL: the reference experiment"; exit 1; }
duration=$(($(now) - start))  # nanoseconds; only spreads the kill points
"$rpb" "${args[@]}" --shard 1/2 --out "$tmp/s1" >/dev/null 2>&1 || { echo "FAIL: shard 1"; exit 1; }
"$rpb" "${args[@]}" --shard 2/2 --out "$tmp/s2" >/dev/null 2>&1 || { echo "FAIL: shard 2"; exit 1; }
"$rpb" merge --out "$tmp/old" "$tmp/s1" >/dev/null 2>&1 || { echo "FAIL: the merge of shard 1"; exit 1; }
start=$(now)
"$rpb" merge --out "$tmp/merged" "$tmp/s1" "$tmp/s2" >/dev/null 2>&1 || { echo "FAIL: the merge"; exit 1; }
merge_duration=$(($(now) - start))

same() { diff -r -x timing.json "$1" "$2" >/dev/null 2>&1; }
same "$tmp/merged" "$tmp/reference" && pass || fail "the merged shards differ from the unsharded experiment"
# Sleeps a random part of $1 nanoseconds (up to 1.1 times it).
random_sleep() {
  local delay=$((RANDOM * $1 / 32768 * 11 / 10))
  sleep "$(printf '%d.%09d' $((delay / 1000000000)) $((delay % 1000000000)))"
}
# Whether every file of folder $1 (hidden temporaries and timing.json aside) is the same file of $2.
whole_units() {
  local f
  while IFS= read -r f; do cmp -s "$1/$f" "$2/$f" || return 1; done < <(cd "$1" && find . -type f ! -name '.*' ! -name timing.json)
}

# After a kill in folder $2 (label $1): reruns the command "${@:4}" into $2/out and checks that it
# succeeds, that $2/out equals the reference $3, and that nothing else is left in $2.
rerun_matches() {
  local label=$1 dir=$2 reference=$3
  shift 3
  if ! "$@" >/dev/null 2>&1; then
    fail "$label: the rerun failed"
  elif ! same "$dir/out" "$reference"; then
    fail "$label: the rerun differs from an uninterrupted one"
  elif [ "$(ls -A "$dir")" != out ]; then
    fail "$label: left beside the folder: $(ls -A "$dir")"
  else
    pass
  fi
}

RANDOM=$seed
declare -A seen=()
for k in $(seq 1 "$kills"); do
  # experiment: killed, then resumed.
  dir=$tmp/experiment-$k
  mkdir "$dir"
  "$rpb" "${args[@]}" --out "$dir/out" >/dev/null 2>&1 &
  pid=$!
  random_sleep "$duration"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ -e "$dir/out" ] && ! whole_units "$dir/out" "$tmp/reference"; then
    fail "experiment kill $k: a file differs from the uninterrupted run's"
  else
    rerun_matches "experiment kill $k" "$dir" "$tmp/reference" "$rpb" "${args[@]}" --out "$dir/out"
  fi

  # merge: killed, into a new folder or over the merge of shard 1 alone, then run again.
  dir=$tmp/merge-$k
  mkdir "$dir"
  replacing=$((k % 2))
  shards=("$tmp/s1" "$tmp/s2")
  if [ "$replacing" -eq 1 ]; then cp -r "$tmp/old" "$dir/out"; shards=("$tmp/s2"); fi
  "$rpb" merge --out "$dir/out" "${shards[@]}" >/dev/null 2>&1 &
  pid=$!
  random_sleep "$merge_duration"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ ! -e "$dir/out" ] && [ "$replacing" -eq 0 ]; then
    state=nothing
  elif [ -e "$dir/out" ] && same "$dir/out" "$tmp/merged"; then
    state=new
  elif [ "$replacing" -eq 1 ] && [ -e "$dir/out" ] && same "$dir/out" "$tmp/old"; then
    state=old
  else
    fail "merge kill $k: the folder holds neither the old nor the new merged folder"
    continue
  fi
  seen[$state]=$(( ${seen[$state]:-0} + 1 ))
  rerun_matches "merge kill $k" "$dir" "$tmp/merged" "$rpb" merge --out "$dir/out" "${shards[@]}"
done
echo "after the merge kills: nothing ${seen[nothing]:-0}, old folder ${seen[old]:-0}, new folder ${seen[new]:-0}"

# Two commands on one folder: an experiment caught holding its lock (stopped there with SIGSTOP,
# so that the check does not depend on timing) makes a second experiment and a merge into that
# folder fail at once with the "in use" line; let go, it finishes as if alone.
stopped() {  # whether process $1 is stopped (waits up to a second for a sent SIGSTOP to land)
  local i state
  for i in $(seq 100); do
    state=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null) || return 1
    case $state in T | t) return 0 ;; Z | X | "") return 1 ;; esac
    sleep 0.01
  done
  return 1
}
hold() {  # starts an experiment on $1 and stops it once it holds the lock; sets $pid
  local try lock
  lock="$(dirname "$1")/.$(basename "$1").rpb-lock"
  for try in $(seq 50); do
    rm -rf "$1"
    "$rpb" "${args[@]}" --out "$1" >/dev/null 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null; do
      if [ -e "$lock" ] && [ -e "$1/plan.json" ]; then
        kill -STOP "$pid" 2>/dev/null
        # The experiment may have finished between the look and the signal: only a stopped
        # process (not a zombie) whose lock is still there counts.
        if stopped "$pid" && [ -e "$lock" ]; then return 0; fi
        kill -CONT "$pid" 2>/dev/null
        break
      fi
    done
    wait "$pid" 2>/dev/null
  done
  return 1
}
in_use() { [ "$(wc -l <"$1")" -eq 1 ] && grep -qE "^rpb: error: '.*$2' is in use by another rpb \\(process $3\\)" "$1"; }
if hold "$tmp/both"; then
  "$rpb" "${args[@]}" --out "$tmp/both" >/dev/null 2>"$tmp/b.err"
  rb=$?
  "$rpb" merge --out "$tmp/both" "$tmp/s1" "$tmp/s2" >/dev/null 2>"$tmp/m.err"
  rm=$?
  kill -CONT "$pid"
  wait "$pid"; ra=$?
  [ "$rb" -ne 0 ] && in_use "$tmp/b.err" both "$pid" && pass ||
    fail "a second experiment on a folder in use: exit $rb: $(head -c 300 "$tmp/b.err")"
  [ "$rm" -ne 0 ] && in_use "$tmp/m.err" both "$pid" && pass ||
    fail "a merge into a folder in use: exit $rm: $(head -c 300 "$tmp/m.err")"
  [ "$ra" -eq 0 ] && same "$tmp/both" "$tmp/reference" && pass ||
    fail "the experiment beside the refused commands: exit $ra or other files"
else
  fail "no experiment was caught holding its lock"
fi
[ -z "$(ls -A "$tmp" | grep -E '\.rpb-')" ] && pass || fail "left beside the folders: $(ls -A "$tmp")"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
