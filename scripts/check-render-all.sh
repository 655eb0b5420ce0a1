#!/usr/bin/env bash
# Runs `testbed check-render` for every shipped scene (scenes/*.json, scenes/checks/*.json) x every
# render mode the build offers x every view, and prints one line per check plus a summary. Exit 0
# when every check is within the image tolerance of docs/rendering.md, 1 when any is over it, 2 on
# bad input (a usage error, a scene that does not exist, a check refused as bad input). Paths given
# on the command line are taken from the caller's folder.
#
# Usage: scripts/check-render-all.sh [--testbed PATH] [--width W] [--height H] [--device NAME]
#                                    [--modes M,...] [--views V,...] [--keep DIR] [SCENE.json ...]
#   --testbed PATH  the testbed binary (default: this repository's build/release/testbed/testbed)
#   --width/--height  image size (default 333x217: not a multiple of 16 either way)
#   --device NAME   the Vulkan device whose name contains NAME (default: automatic, lavapipe here)
#   --modes/--views comma-separated subsets (default: every one the binary lists in --help)
#   --keep DIR      keep every result, reference and heat-map PNG in DIR (default: failures only,
#                   into ./check-render)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
testbed=$root/build/release/testbed/testbed width=333 height=217 device="" modes="" views="" keep=""
scenes=()
usage() { echo "check-render-all.sh: $1 (see --help)" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --testbed|--width|--height|--device|--modes|--views|--keep) [[ $# -ge 2 ]] || usage "$1 needs a value" ;;&
    --testbed) testbed=$2; shift ;;
    --width) width=$2; shift ;;
    --height) height=$2; shift ;;
    --device) device=$2; shift ;;
    --modes) modes=$2; shift ;;
    --views) views=$2; shift ;;
    --keep) keep=$2; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) usage "unknown option '$1'" ;;
    *) scenes+=("$1") ;;
  esac
  shift
done
[[ -x $testbed ]] || { echo "check-render-all.sh: no testbed binary at '$testbed' (build first, or --testbed PATH)" >&2; exit 2; }
# The choices CLI11 prints for --mode and --view, e.g. "--mode MODE:{forward,deferred,...}".
choices() { "$testbed" check-render --help | sed -n "s/.*--$1 [A-Z]*:{\([^}]*\)}.*/\1/p"; }
[[ -n $modes ]] || modes=$(choices mode)
[[ -n $views ]] || views=$(choices view)
[[ ${#scenes[@]} -gt 0 ]] || scenes=("$root"/scenes/*.json "$root"/scenes/checks/*.json)
for scene in "${scenes[@]}"; do [[ -f $scene ]] || usage "no scene file '$scene'"; done
args=(--width "$width" --height "$height")
[[ -n $device ]] && args+=(--device "$device")
[[ -n $keep ]] && args+=(--keep "$keep")
total=0 failed=0 bad=0
for scene in "${scenes[@]}"; do
  for mode in ${modes//,/ }; do
    for view in ${views//,/ }; do
      total=$((total + 1))
      status=0
      out=$("$testbed" check-render "$scene" --mode "$mode" --view "$view" "${args[@]}" 2>&1) || status=$?
      # The device line once; then one result line per check (and any error).
      [[ $total -eq 1 ]] && grep '^device: \|^tolerance: ' <<<"$out" || true
      grep -v '^device: \|^tolerance: \|^wrote ' <<<"$out" || true
      [[ $status -eq 0 ]] || failed=$((failed + 1))
      if [[ $status -eq 2 ]]; then bad=$((bad + 1)); fi
    done
  done
done
echo "check-render-all: $((total - failed)) of $total checks within tolerance${keep:+ (PNGs in $keep)}"
[[ $bad -eq 0 ]] || { echo "check-render-all: $bad checks refused as bad input" >&2; exit 2; }
[[ $failed -eq 0 ]]
