#!/usr/bin/env bash
# A judging campaign as a Slurm array job: array task I of K judges shard I/K of
# `testbed collide --generate N --seed S --oracle cgal`, writing shard-I.json (--stats-json) and
# wrong-I.txt (the wrong cases' result lines) into DIR; `testbed merge-stats DIR/shard-*.json` then
# gives exactly the single run's stats (docs/commands.md, "Campaigns"). UNTESTED under Slurm (no
# cluster here): the script was run by hand with SLURM_ARRAY_TASK_ID/COUNT set for 3 tasks, and
# their merge equalled the single run; the #SBATCH lines and sbatch itself were never exercised.
#
#   sbatch --array=1-K --export=ALL,CASES=N,SEED=S,DIR=/shared/campaign,TESTBED=/shared/testbed \
#          [--export=...,IMPLS="robust plugin:/shared/libmine.so"] scripts/slurm/campaign.sbatch
#   # when every task has ended (or: sbatch --dependency=afterany:JOBID with a one-line merge job):
#   /shared/testbed merge-stats /shared/campaign/shard-*.json --out /shared/campaign/merged.json
#
# DIR, TESTBED and any plug-in must be on a filesystem that every node sees.
#SBATCH --job-name=testbed-campaign
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=campaign-%A_%a.log
set -euo pipefail
: "${CASES:?set CASES (cases in the whole run)}" "${DIR:?set DIR (a shared folder)}" "${TESTBED:?set TESTBED}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-K}" "${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=1-K}"
i=$SLURM_ARRAY_TASK_ID
impls=()
for impl in ${IMPLS:-robust}; do impls+=(--impl "$impl"); done
mkdir -p "$DIR"
status=0
"$TESTBED" collide --generate "$CASES" --seed "${SEED:-1}" --shard "$i/$SLURM_ARRAY_TASK_COUNT" "${impls[@]}" \
  --oracle cgal --only-wrong --stats-json "$DIR/shard-$i.json" > "$DIR/wrong-$i.txt" || status=$?
# Exit 1 means the shard has wrong cases: a result (in the stats), not a failed task.
if [[ $status -eq 1 ]]; then status=0; fi
exit $status
