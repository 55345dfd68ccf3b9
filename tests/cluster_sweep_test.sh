#!/usr/bin/env bash
# The benchmark sweep through Slurm (ctest label "cluster"): on the one-node cluster of scripts/slurm-cluster, `bench`
# runs as an `sbatch --array=1-4` of shards, and a merge job that waits for them (--dependency=afterok) reads every
# shard's log into one database with OMPL's ompl_benchmark_statistics. The same sweep run in one process with the
# same seed must give a database with exactly the same runs: the same (planner, run_index, run_seed) rows, as many.
# The job scripts are the README's recipe ("Benchmarking"). Without Slurm's packages this test fails (it does not
# skip): scripts/setup installs them.
#
#   tests/cluster_sweep_test.sh PUMA_BLOCKS_BINARY SOURCE_DIR
#
# It starts the cluster and stops it at the end, unless the cluster was already running (then it is left so).
set -euo pipefail

binary="$(realpath "${1:?usage: cluster_sweep_test.sh PUMA_BLOCKS_BINARY SOURCE_DIR}")"
source_dir="$(realpath "${2:?usage: cluster_sweep_test.sh PUMA_BLOCKS_BINARY SOURCE_DIR}")"
cluster="$source_dir/scripts/slurm-cluster"
scenario="$source_dir/scenarios/seed-5-two-stacks.yaml"
shards=4
runs=8
planners=rrt,rrtconnect
# A small sweep, so that the test takes seconds: one query, 8 runs of each of 2 planners, 4 shards of 4 runs.
sweep=(bench "$scenario" --planners "$planners" --query home --runs "$runs" --time-limit 5 --seed 11 --threads 1 --quiet)
merge_wait="${PUMA_CLUSTER_TEST_WAIT:-150}"
start=$SECONDS

fail() { echo "cluster_sweep_test: FAILED: $*" >&2; exit 1; }
note() { echo "cluster_sweep_test: [$(( SECONDS - start )) s] $*"; }

missing=()
for b in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$b" >/dev/null 2>&1 || missing+=("$b")
done
[ ${#missing[@]} -eq 0 ] ||
  fail "Slurm is not installed (missing: ${missing[*]}): run scripts/setup as root (it installs slurmctld, slurmd, slurm-client and munge)"
[ -x "$binary" ] || fail "no puma-blocks binary at $binary"
[ -f /usr/bin/ompl_benchmark_statistics ] || fail "no /usr/bin/ompl_benchmark_statistics: run scripts/setup"

# One run of this test at a time on a machine (the cluster is one per machine).
slurm_dir="${PUMA_SLURM_DIR:-${TMPDIR:-/tmp}/puma-blocks-slurm}"
mkdir -p "$slurm_dir"
exec 9>"$slurm_dir/.test.lock"
flock -w 300 9 || fail "another cluster test held $slurm_dir/.test.lock for 300 s"

work="$(mktemp -d "${TMPDIR:-/tmp}/puma-blocks-cluster-test.XXXXXX")"
chmod 0755 "$work"
started_here=0
status=1
cleanup() {
  if [ $status -ne 0 ]; then
    echo "----- squeue / scontrol (the jobs of this test)" >&2
    timeout 10 squeue >&2 2>&1 || true
    for j in ${array_id:-} ${merge_id:-}; do timeout 10 scontrol show job "$j" >&2 2>&1 || true; done
    for f in "$work"/*.out; do
      [ -f "$f" ] || continue
      echo "----- $f" >&2
      tail -n 30 "$f" >&2
    done
    for f in "$slurm_dir"/log/slurmctld.log "$slurm_dir"/log/slurmd.log; do
      [ -f "$f" ] || continue
      echo "----- last lines of $f" >&2
      tail -n 20 "$f" >&2
    done
    echo "cluster_sweep_test: the job scripts, logs and databases are kept in $work" >&2
  else
    cd / && rm -rf "$work"
  fi
  if [ $started_here -eq 1 ]; then "$cluster" stop || true; fi
}
trap cleanup EXIT

if "$cluster" status >/dev/null 2>&1; then
  note "the cluster is already running: using it (and leaving it running)"
else
  started_here=1
fi
"$cluster" start || fail "scripts/slurm-cluster start failed (see above)"
eval "$("$cluster" env)"
note "cluster up ($SLURM_CONF)"

# The README's recipe, with the sweep above: a job array of shards, each writing its own log...
cat >"$work/bench-array.sh" <<EOF
#!/usr/bin/env bash
#SBATCH --job-name=bench
#SBATCH --cpus-per-task=1
#SBATCH --time=10
#SBATCH --output=shard-%a.out
set -euo pipefail
"$binary" ${sweep[*]@Q} \\
  --shard "\${SLURM_ARRAY_TASK_ID}/\${SLURM_ARRAY_TASK_COUNT}" --out "shard-\${SLURM_ARRAY_TASK_ID}.log"
EOF
# ...and a merge that waits for all of them and appends every shard's log to one database.
cat >"$work/merge.sh" <<'EOF'
#!/usr/bin/env bash
#SBATCH --job-name=merge
#SBATCH --time=10
#SBATCH --output=merge.out
set -euo pipefail
rm -f all.db
for f in shard-*.log; do /usr/bin/python3 /usr/bin/ompl_benchmark_statistics -a "$f" -d all.db; done
EOF

cd "$work"
array_id="$(sbatch --parsable --chdir="$work" --array=1-$shards bench-array.sh)" || fail "sbatch of the array failed"
array_id="${array_id%%;*}"
merge_id="$(sbatch --parsable --chdir="$work" --dependency=afterok:"$array_id" merge.sh)" || fail "sbatch of the merge failed"
merge_id="${merge_id%%;*}"
note "submitted the array $array_id (shards 1-$shards) and the merge $merge_id (afterok:$array_id)"

deadline=$(( SECONDS + merge_wait ))
state=""
while :; do
  job="$(timeout 10 scontrol show job "$merge_id" 2>/dev/null || true)"
  state="$(grep -oE 'JobState=[A-Z_]+' <<<"$job" | head -n 1)"
  state="${state#JobState=}"
  grep -q 'Reason=DependencyNeverSatisfied' <<<"$job" &&
    fail "the merge job $merge_id can never start: a shard of the array $array_id failed"
  case "$state" in
    COMPLETED) break ;;
    FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)
      fail "the merge job $merge_id ended $state (a shard failing cancels it: kill_invalid_depend)" ;;
  esac
  [ $SECONDS -lt $deadline ] || fail "the merge job $merge_id not done after $merge_wait s (state '${state:-unknown}')"
  sleep 1
done
note "the merge job $merge_id COMPLETED"

for i in $(seq 1 $shards); do
  [ -s "shard-$i.log" ] || fail "the array wrote no shard-$i.log"
  s="$(timeout 10 scontrol show job "${array_id}_$i" 2>/dev/null | grep -oE 'JobState=[A-Z_]+' | head -n 1)"
  [ "$s" = "JobState=COMPLETED" ] || fail "array task ${array_id}_$i: ${s:-no record}"
done
logs=(shard-*.log)
[ ${#logs[@]} -eq $shards ] || fail "expected $shards shard logs, found: ${logs[*]}"
[ -s all.db ] || fail "the merge job wrote no all.db"

# The same sweep in one process, with the same seed.
"$binary" "${sweep[@]}" --out one.log >one.out 2>&1 || { cat one.out >&2; fail "the single-process sweep failed"; }
/usr/bin/python3 /usr/bin/ompl_benchmark_statistics one.log -d one.db >one.stats.out 2>&1 ||
  { cat one.stats.out >&2; fail "ompl_benchmark_statistics on the single-process log failed"; }
note "ran the single-process sweep"

/usr/bin/python3 - all.db one.db "$shards" "$runs" "$planners" <<'EOF' || fail "the databases differ (see above)"
import sqlite3, sys
merged_db, single_db, shards, runs, planners = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
QUERY = ("SELECT p.name, r.run_index, r.run_seed FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
         "ORDER BY p.name, r.run_index")
def rows(db):
    return [tuple(r) for r in sqlite3.connect(db).execute(QUERY)]
merged, single = rows(merged_db), rows(single_db)
ok = True
def bad(msg):
    global ok
    ok = False
    print("cluster_sweep_test: " + msg, file=sys.stderr)
expected = runs * len(planners.split(","))
if len(single) != expected:
    bad(f"the single-process database has {len(single)} runs, expected {expected}")
if len(merged) != len(single):
    bad(f"the merged database has {len(merged)} runs, the single-process one {len(single)}")
if len(set(merged)) != len(merged):
    bad(f"the merged database has duplicate runs: {sorted(r for r in set(merged) if merged.count(r) > 1)}")
if set(merged) != set(single):
    bad(f"runs only in the merged database: {sorted(set(merged) - set(single))}")
    bad(f"runs only in the single-process database: {sorted(set(single) - set(merged))}")
experiments = sqlite3.connect(merged_db).execute("SELECT shard FROM experiments ORDER BY shard").fetchall()
if sorted(e[0] for e in experiments) != sorted(f"{i}/{shards}" for i in range(1, shards + 1)):
    bad(f"the merged database's experiments are not the {shards} shards: {experiments}")
if not ok:
    sys.exit(1)
print(f"cluster_sweep_test: the merged database of {shards} Slurm shards and the single-process one hold the same "
      f"{len(merged)} runs (planner, run_index, run_seed)")
EOF

status=0
note "PASSED"
