#!/usr/bin/env bash
# Every deferred mode's composite against forward's on the device (tests/render/deferred_forward_test.cpp):
# the shipped scenes and scenes/checks at SIZE, then COUNT random scenes (testbed random-scenes'
# generator, each at its own size) from SEED on. Prints each comparison and, per mode, the covered
# pixels, those beyond 2 steps of forward's image (and their share) and the failed images. Exit 0 when
# every image is within the tolerance of docs/rendering.md, 1 otherwise, 2 on bad input.
#
# Usage: scripts/deferred-vs-forward.sh [--count N] [--seed S] [--size WxH] [--tests PATH]
#   --count N   random scenes (default 40)          --seed S    the first one's seed (default 26001)
#   --size WxH  the shipped scenes' size (default 333x217, check-render-all's)
#   --tests PATH  the test binary (default build/release/tests/render/deferred_forward_tests)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tests=$root/build/release/tests/render/deferred_forward_tests count=40 seed=26001 size=333x217
usage() { echo "deferred-vs-forward.sh: $1 (see --help)" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --count|--seed|--size|--tests) [[ $# -ge 2 ]] || usage "$1 needs a value" ;;&
    --count) count=$2; shift ;;
    --seed) seed=$2; shift ;;
    --size) size=$2; shift ;;
    --tests) tests=$2; shift ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage "unknown argument '$1'" ;;
  esac
  shift
done
[[ $count =~ ^[0-9]+$ ]] || usage "--count '$count': expected a whole number"
[[ $seed =~ ^[0-9]+$ ]] || usage "--seed '$seed': expected a whole number"
[[ $size =~ ^[0-9]+x[0-9]+$ ]] || usage "--size '$size': expected WxH"
[[ -x $tests ]] || usage "no test binary at '$tests' (build the target deferred_forward_tests, or --tests PATH)"
# A failed comparison leaves result / reference (forward's image) / heat-map PNGs here.
images=${TESTBED_TEST_IMAGE_DIR:-${TMPDIR:-/tmp}/deferred-vs-forward}
status=0
out=$(TESTBED_TEST_IMAGE_DIR=$images TESTBED_VALIDATION=1 TESTBED_IMAGE_SIZE=$size TESTBED_RANDOM_SCENES=$count TESTBED_RANDOM_SEED=$seed \
      "$tests" 2>&1) || status=$?
grep '^deferred-vs-forward ' <<<"$out" || true
grep '^\[  FAILED  \]\|^\[  PASSED  \]' <<<"$out" || true
# Per mode and scene set (shipped: scenes/ and scenes/checks/; random): covered pixels, pixels beyond
# 2 steps, images over the tolerance.
grep '^deferred-vs-forward ' <<<"$out" |
  sed -E 's/^deferred-vs-forward ([^ ]+) ([^ ]+) .*covered ([0-9]+)\).*\(([0-9]+) beyond.*: (PASS|FAIL)$/\1 \2 \3 \4 \5/' |
  awk '{ k = $2 ($1 ~ /^random-/ ? " random" : " shipped"); c[k] += $3; b[k] += $4; n[k]++; f[k] += ($5 == "FAIL") }
       END { for (m in c) printf "%-28s covered %d, beyond 2 steps %d (%.3f%%), images over tolerance %d of %d\n",
                                 m, c[m], b[m], 100 * b[m] / (c[m] ? c[m] : 1), f[m], n[m] }' | sort
[[ $status -eq 0 ]] || { echo "deferred-vs-forward: images over the tolerance (PNGs in $images)"; exit 1; }
