#!/usr/bin/env bash
# Proves the Slurm scripts for real on this machine: installs Debian's slurm-wlm and munge, starts
# munged, slurmctld and slurmd as a one-node cluster on localhost, submits an experiment at quick
# scale through submit.sh, waits, and compares the merged result with an unsharded run of the
# same experiment. Stops the daemons when done. Run as root.
# Usage: local_cluster.sh [RPB] [N] [experiment options...]   (default: build/apps/rpb, 3 shards,
#        --world dst --backend grid --scale quick)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rpb=$(realpath "${1:-$root/build/apps/rpb}")
n=${2:-3}
shift $(( $# > 2 ? 2 : $# ))
args=("$@")
[ ${#args[@]} -eq 0 ] && args=(--world dst --backend grid --scale quick)

export DEBIAN_FRONTEND=noninteractive
dpkg-query -W -f='${Status}' slurm-wlm 2>/dev/null | grep -q "install ok installed" ||
  { apt-get update -qq && apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null; }

work=$(mktemp -d /tmp/rpb-slurm.XXXXXX)
chmod 755 "$work"
host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(free -m | awk '/^Mem:/ {print $2}') * 8 / 10 ))
mkdir -p "$work"/{spool,state,log} /run/munge /etc/munge /var/log/munge /var/lib/munge
chown munge:munge /run/munge /etc/munge /var/log/munge /var/lib/munge
[ -f /etc/munge/munge.key ] || { mungekey -c -f -k /etc/munge/munge.key; chown munge:munge /etc/munge/munge.key; chmod 400 /etc/munge/munge.key; }
cat >"$work/slurm.conf" <<CONF
ClusterName=rpb-local
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
ReturnToService=2
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
sudo_munge() { if command -v runuser >/dev/null; then runuser -u munge -- "$@"; else su -s /bin/sh munge -c "$*"; fi; }
sudo_munge /usr/sbin/munged --foreground >"$work/log/munged.out" 2>&1 & pids+=($!)
sleep 1
slurmctld -D >"$work/log/slurmctld.out" 2>&1 & pids+=($!)
sleep 2
slurmd -D >"$work/log/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 30); do sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed" && break; sleep 1; done
echo "== sinfo"
sinfo

echo "== submitting ${args[*]} in $n shards"
final=$(bash "$root/scripts/slurm/submit.sh" "$rpb" "$work/run" "$n" "${args[@]}")
while squeue -h | grep -q .; do sleep 2; done
echo "== job outputs (final merge: job $final)"
for f in "$work"/run/*.out; do echo "-- $(basename "$f")"; cat "$f"; done

echo "== unsharded run of the same experiment"
"$rpb" experiment all "${args[@]}" --out "$work/whole" >/dev/null 2>&1
if diff -r -x timing.json "$work/whole" "$work/run/merged" >/dev/null; then
  echo "Slurm-sharded ($n array tasks per phase) and merged output equals the unsharded output"
else
  diff -r -x timing.json "$work/whole" "$work/run/merged" | head -5
  echo "Slurm-sharded output differs from the unsharded output"
  exit 1
fi
