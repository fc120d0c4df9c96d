#!/usr/bin/env bash
# The Slurm path for real: a one-node cluster on localhost (cluster.sh), a 4-shard job array of
# tests/slurm/mc_slurm.yaml and its afterok merge submitted by `hexbench slurm --submit`, waited
# for (at most 300 s), and the merged result compared with one unsharded run: every file byte
# for byte but record.json, whose tables and summary must be the same. The cluster is stopped
# by its pid files whatever happens.
#
#   tests/slurm/slurm_test.sh HEXBENCH    (as root, with slurm-wlm and munge installed;
#                                          exit 77, a skip for CTest, when they are not there)
set -euo pipefail
hexbench=$1
here=$(cd "$(dirname "$0")" && pwd)
if [ "$(id -u)" -ne 0 ] || ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm_test: skipped: needs root and Debian's slurm-wlm and munge (./dev.sh test installs them)"
  exit 77
fi
# One test at a time on this machine (Slurm's ports): a lock, waited for at most 600 s.
exec 9>/tmp/hexbench-slurm.lock
flock -w 600 9 || { echo "slurm_test: FAILED: another Slurm test held the lock for 600 s"; exit 1; }
# Holding the lock, any other folder of this test's is a killed run's: its cluster (if its
# daemons still run) still holds the ports. Stopped (by its pid files, checked) and removed.
for old in /tmp/hexbench-slurm.*/; do
  [ -d "$old" ] || continue
  "$here/cluster.sh" stop "${old}cluster" >/dev/null 2>&1 || true
  rm -rf "$old"
done
work=$(mktemp -d /tmp/hexbench-slurm.XXXXXX)
chmod 755 "$work"  # munged runs as user munge and keeps its socket and log in here
cleanup() {
  "$here/cluster.sh" stop "$work/cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT

now_ms() { echo $(($(date +%s%N) / 1000000)); }
seconds_since() { local ms=$(($(now_ms) - $1)); printf '%d.%03d' $((ms / 1000)) $((ms % 1000)); }
started=$(now_ms)
conf=$("$here/cluster.sh" start "$work/cluster")
eval "$conf"
echo "slurm_test: cluster up in $(seconds_since "$started") s ($(sinfo -h -o '%D node(s), %c CPUs, partition %P'))"

submitted=$(now_ms)
output=$("$hexbench" slurm "$here/mc_slurm.yaml" --shards 4 --out "$work/cluster-run" --submit)
echo "$output"
array=$(echo "$output" | sed -n 's/^submitted: array job \([0-9]*\), merge job \([0-9]*\).*/\1/p')
merge=$(echo "$output" | sed -n 's/^submitted: array job \([0-9]*\), merge job \([0-9]*\).*/\2/p')
[ -n "$array" ] && [ -n "$merge" ] || { echo "slurm_test: FAILED: no job ids in the output"; exit 1; }

# Bounded wait for both jobs to leave the queue.
for _ in $(seq 1 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.5
done
elapsed=$(seconds_since "$submitted")
if [ -n "$(squeue -h -j "$array,$merge" 2>/dev/null)" ]; then
  echo "slurm_test: FAILED: the jobs did not finish in 300 s"
  squeue
  scancel "$array" "$merge" || true
  exit 1
fi
state=$(scontrol show job "$merge" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
tasks=$(scontrol show job "$array" | grep -c 'JobState=COMPLETED' || true)
echo "slurm_test: array job $array: $tasks of 4 tasks completed; merge job $merge: $state;" \
     "$elapsed s from submission to the merged result"
for log in "$work/cluster-run/mc_slurm.slurm/"*.log; do
  echo "--- $(basename "$log")"
  cat "$log"
done
[ "$state" = "COMPLETED" ] && [ "$tasks" = 4 ] || { echo "slurm_test: FAILED: a job did not complete"; exit 1; }

# Every option hexbench writes into an #SBATCH line is exactly what Slurm reads: the array of a
# scenario whose name uses the characters allowed there (hexbench refuses all others), with a
# partition, a time (whole minutes: Slurm rounds seconds up) and CPUs per task, submitted held, read back with scontrol and cancelled.
odd_name='mc-opts_a.b+c=d@e,f~g'
sed "s|^hexapod: .*|hexapod: $here/../../scenarios/hexapod.yaml|" "$here/mc_slurm.yaml" > "$work/$odd_name.yaml"
"$hexbench" slurm "$work/$odd_name.yaml" --shards 3 --out "$work/opts" --partition debug --time 1-02:03:00 \
  --cpus-per-task 2 >/dev/null
held=$(cd "$work/opts/$odd_name.slurm" && sbatch --hold --parsable array.sbatch)
held=${held%%;*}
shown=$(scontrol show job "$held")
scancel "$held" || true
options_ok=1
for expected in "JobName=$odd_name-shards" "Partition=debug" "TimeLimit=1-02:03:00" "ArrayTaskId=1-3" "CPUs/Task=2" \
                "StdOut=$work/opts/$odd_name.slurm/shard-"; do
  if ! grep -qF -- "$expected" <<<"$shown"; then
    echo "slurm_test: FAILED: the held array $held does not show $expected"
    options_ok=0
  fi
done
if grep -qE 'Comment=|Dependency=[^(]' <<<"$shown"; then
  echo "slurm_test: FAILED: the held array $held has an option hexbench did not write"
  options_ok=0
fi
if [ $options_ok -ne 1 ]; then
  echo "$shown"
  exit 1
fi
echo "slurm_test: a held array's options read back by scontrol are those hexbench wrote (name $odd_name-shards)"

# The same scenario in one run, and the comparison.
"$hexbench" run "$here/mc_slurm.yaml" --out "$work/single" --jobs 2 --quiet
merged="$work/cluster-run/mc_slurm" single="$work/single/mc_slurm"
status=0
if ! diff <(cd "$single" && ls -A) <(cd "$merged" && ls -A); then
  echo "slurm_test: FAILED: the merged folder holds other files than the single run's"
  status=1
fi
compared=0
for file in "$single"/*; do
  name=$(basename "$file")
  [ "$name" = record.json ] && continue
  if ! cmp -s "$file" "$merged/$name"; then
    echo "slurm_test: FAILED: $name differs between the single run and the merge"
    status=1
  fi
  compared=$((compared + 1))
done
# record.json: the tables and the summary are the same; only how it was run differs.
section() { sed -n '/^ "tables": \[/,/^ "summary"/p' "$1" | sed '$ s/,$//'; }
if [ "$(section "$single/record.json")" != "$(section "$merged/record.json")" ] || [ -z "$(section "$single/record.json")" ]; then
  echo "slurm_test: FAILED: record.json's tables or summary differ"
  status=1
fi
[ $status -eq 0 ] && echo "slurm_test: merge check passed: $compared files byte for byte the same as the single run's, record.json's tables and summary the same"
exit $status
