#!/usr/bin/env bash
# A seeded judging campaign, sharded over the local cores (or many hosts) with GNU parallel:
# `testbed collide --generate N --seed S --shard I/K --oracle cgal` for I = 1..K, each shard's stats
# written with --stats-json, then `testbed merge-stats` adds them up. The K shards together are
# exactly the single run `testbed collide --generate N --seed S --oracle cgal` (docs/commands.md,
# "Campaigns"), so the merged stats are that run's, whatever K, the job count or the hosts.
#
#   scripts/campaign.sh --cases N [--seed S] [--shards K] [--jobs J] [--impl IMPL]... [--out DIR]
#                       [--families F,...] [--types T,...] [--contacts] [--testbed PATH] [--sshloginfile FILE]
#
#   --cases N          cases in the whole run (required)
#   --seed S           the generator's seed (default 1)
#   --shards K         how many shards (default: 4 x the jobs); a shard is one process
#   --jobs J           shards at once per host (default: the cores, nproc)
#   --impl IMPL        an implementation to judge, repeatable (default robust): robust, legacy,
#                      plugin:PATH.so (the path must exist on every host)
#   --families, --types  passed to collide --generate
#   --contacts         judge contacts (depth, normal, witness points) instead of verdicts: one --impl
#   --out DIR          where shard-I.json, wrong-I.txt (the wrong cases' result lines), merged.json
#                      and log.txt go (default: campaign-S-N in the current folder)
#   --testbed PATH     the testbed program (default build/release/testbed/testbed of this checkout)
#   --sshloginfile F   run the shards on the hosts of F (GNU parallel's format: one [N/]user@host per
#                      line, ":" for this machine). Each host needs the testbed (and plug-ins) at the
#                      same paths; the shard files come back with parallel's --return. Not tested here
#                      (one machine only); the local path is.
# Exit: merge-stats's: 0 no case wrong, 1 a case wrong or failed, 2 bad usage or a failed shard.
# For a cluster with Slurm instead of ssh, see scripts/slurm/campaign.sbatch.
set -euo pipefail
usage() { awk 'NR == 1 { next } !/^#/ { exit } { sub(/^# ?/, ""); print }' "$0"; }
root=$(cd "$(dirname "$0")/.." && pwd)
cases="" seed=1 shards="" jobs=$(nproc) out="" testbed="$root/build/release/testbed/testbed" sshlogin=""
impls=() extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --contacts) extra+=(--contacts); shift ;;
    --cases|--seed|--shards|--jobs|--impl|--out|--testbed|--sshloginfile|--families|--types)
      [[ $# -ge 2 ]] || { echo "campaign.sh: $1 needs a value (see --help)" >&2; exit 2; }
      case "$1" in
        --cases) cases=$2 ;; --seed) seed=$2 ;; --shards) shards=$2 ;; --jobs) jobs=$2 ;;
        --impl) impls+=(--impl "$2") ;; --out) out=$2 ;; --testbed) testbed=$2 ;;
        --sshloginfile) sshlogin=$2 ;; --families|--types) extra+=("$1" "$2") ;;
      esac
      shift 2 ;;
    *) echo "campaign.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
number() { [[ "$2" =~ ^[0-9]+$ ]] || { echo "campaign.sh: $1 expects a whole number, got '$2'" >&2; exit 2; }; }
[[ -n "$cases" ]] || { echo "campaign.sh: give --cases N (see --help)" >&2; exit 2; }
number --cases "$cases"; number --seed "$seed"; number --jobs "$jobs"
shards=${shards:-$((4 * jobs))}
number --shards "$shards"
[[ "$shards" -ge 1 && "$jobs" -ge 1 ]] || { echo "campaign.sh: --shards and --jobs must be at least 1" >&2; exit 2; }
[[ -x "$testbed" ]] || { echo "campaign.sh: --testbed: $testbed is not an executable (build it first)" >&2; exit 2; }
[[ -z "$sshlogin" || -r "$sshlogin" ]] || { echo "campaign.sh: --sshloginfile: cannot read $sshlogin" >&2; exit 2; }
command -v parallel >/dev/null || { echo "campaign.sh: GNU parallel is missing (scripts/install-deps.sh)" >&2; exit 2; }
[[ ${#impls[@]} -gt 0 ]] || impls=(--impl robust)
out=${out:-campaign-$seed-$cases}
mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -f "$out"/shard-*.json "$out"/wrong-*.txt "$out"/merged.json

# One shard: its wrong cases' result lines to wrong-I.txt, its stats to shard-I.json (relative names:
# with --sshloginfile they are made in the remote work folder and returned here).
job=("$testbed" collide --generate "$cases" --seed "$seed" --shard "{}/$shards" "${extra[@]}" "${impls[@]}"
     --oracle cgal --only-wrong --stats-json "shard-{}.json")
remote=()
if [[ -n "$sshlogin" ]]; then
  remote=(--sshloginfile "$sshlogin" --workdir ... --return "shard-{}.json" --return "wrong-{}.txt" --cleanup)
fi
start=$(date +%s)
status=0
(cd "$out" && seq 1 "$shards" | parallel --jobs "$jobs" --joblog "$out/log.txt" "${remote[@]}" \
  "${job[@]@Q}" '>' "wrong-{}.txt") || status=$?
# collide exits 1 when a shard has a wrong case: that is a result, not a failure of the campaign.
missing=0
for i in $(seq 1 "$shards"); do [[ -s "$out/shard-$i.json" ]] || missing=$((missing + 1)); done
if [[ "$missing" -gt 0 ]]; then
  echo "campaign.sh: $missing of $shards shards wrote no stats (exit $status; see $out/log.txt)" >&2
  exit 2
fi
echo "campaign.sh: $shards shards of $cases cases (seed $seed) in $(( $(date +%s) - start )) s, $jobs at once" >&2
files=()
for i in $(seq 1 "$shards"); do files+=("$out/shard-$i.json"); done
"$testbed" merge-stats "${files[@]}" --out "$out/merged.json"
