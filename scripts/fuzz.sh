#!/usr/bin/env bash
# Runs a libFuzzer target of the fuzz preset (clang, ASan + UBSan) for a while, on a private work
# corpus seeded from the committed one (fuzz/corpus/<target> is only read, never written), and copies
# every finding out as a case line (docs/commands.md, "Fuzz replay drivers").
#
#   scripts/fuzz.sh [--target sat|bvh|scene] [--plugin PATH.so] [--seconds N] [--jobs J] [--work DIR]
#                   [--rss-limit-mb MB]
#
#   --target T      sat (default; fuzz/sat: pairs of shapes against the exact oracle), bvh (fuzz/bvh:
#                   the broad phase) or scene (the fuzz_scene target, corpus fuzz/corpus/scene)
#   --plugin PATH   put a collider plug-in under test instead of robust (sat only;
#                   include/testbed/collider_plugin.h): TESTBED_FUZZ_PLUGIN=PATH
#   --seconds N     how long to fuzz (default 1800)
#   --jobs J        fuzz J processes at once through libFuzzer's own -fork=J (default 1): each
#                   child fuzzes, crashes are kept and the fuzzing goes on; libFuzzer's older
#                   -jobs=J -workers=J runs J independent processes that each stop at their first
#                   crash (fuzz-N.log each) - pass it yourself if you want that
#   --work DIR      the private work folder (default build/fuzz-work/<target>): corpus/ (grows
#                   from run to run), artifacts/ (crash-*, timeout-*, oom-* inputs; slow-unit-* are not findings), findings.jsonl
#                   (the case line of every finding, appended)
#   --rss-limit-mb MB  libFuzzer's -rss_limit_mb (default 4096 for sat, whose corpus replay with the
#                   exact oracle passes libFuzzer's own 2048, else 2048); 0 turns the limit off
# The fuzz build (FUZZ_BUILD=DIR, default build/fuzz; preset "fuzz") needs clang; measured for the
# sat and bvh targets: 17 minutes and 160 MB the first time (2 cores shared with other builds, cold
# ccache; most of it the exact oracle's CGAL code), seconds when only a target changed. The script
# prints the build's time and size each run. To replay a finding, or the corpus, in the release build (no clang):
#   build/release/fuzz/fuzz_sat_replay build/fuzz-work/sat/artifacts   (see --help)
#   build/release/testbed/testbed collide --cases build/fuzz-work/sat/findings.jsonl --oracle cgal
# A finding's case line is itself an input: copy one into the work corpus to fuzz around it.
# Exit: 0 no finding, 1 a finding (listed at the end), 2 bad usage.
set -euo pipefail
usage() { sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; }
root=$(cd "$(dirname "$0")/.." && pwd)
target=sat plugin="" seconds=1800 jobs=1 work="" rss=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --target|--plugin|--seconds|--jobs|--work|--rss-limit-mb)
      [[ $# -ge 2 ]] || { echo "fuzz.sh: $1 needs a value (see --help)" >&2; exit 2; }
      case "$1" in
        --target) target=$2 ;; --plugin) plugin=$2 ;; --seconds) seconds=$2 ;; --jobs) jobs=$2 ;; --work) work=$2 ;;
        --rss-limit-mb) rss=$2 ;;
      esac
      shift 2 ;;
    *) echo "fuzz.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$target" in
  sat) name=fuzz_sat max_len=1024 rss=${rss:-4096} ;;
  bvh) name=fuzz_bvh max_len=1024 ;;
  scene) name=fuzz_scene max_len=131072 ;;  # its seeds (the shipped scenes) go up to 69 KB
  *) echo "fuzz.sh: --target expects sat, bvh or scene, got '$target'" >&2; exit 2 ;;
esac
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ]] || { echo "fuzz.sh: --seconds expects a whole number >= 1, got '$seconds'" >&2; exit 2; }
[[ "$jobs" =~ ^[0-9]+$ && "$jobs" -ge 1 ]] || { echo "fuzz.sh: --jobs expects a whole number >= 1, got '$jobs'" >&2; exit 2; }
rss=${rss:-2048}
[[ "$rss" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --rss-limit-mb expects a whole number of MB (0: no limit), got '$rss'" >&2; exit 2; }
if [[ -n "$plugin" ]]; then
  [[ "$target" == sat ]] || { echo "fuzz.sh: --plugin works with --target sat only" >&2; exit 2; }
  [[ -r "$plugin" ]] || { echo "fuzz.sh: --plugin: cannot read $plugin" >&2; exit 2; }
  export TESTBED_FUZZ_PLUGIN=$(cd "$(dirname "$plugin")" && pwd)/$(basename "$plugin")
fi
committed=$root/fuzz/corpus/$target
[[ -d "$committed" ]] || { echo "fuzz.sh: no corpus $committed (is the $target target in this checkout?)" >&2; exit 2; }
work=${work:-$root/build/fuzz-work/$target}
mkdir -p "$work/corpus" "$work/artifacts"
work=$(cd "$work" && pwd)

# The build: its time and disk are printed (the first one is the long one).
build=${FUZZ_BUILD:-$root/build/fuzz}
start=$(date +%s)
if [[ -n "${FUZZ_BUILD:-}" ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DTESTBED_FUZZ=ON -DTESTBED_SANITIZE=ON -DTESTBED_BUILD_TESTS=OFF \
    -DTESTBED_BUILD_BENCH=OFF >/dev/null
else
  cmake --preset fuzz -S "$root" >/dev/null
fi
cmake --build "$build" --target "$name" -j"$(nproc)" >&2
binary=$(find "$build" -name "$name" -type f -perm -u+x | head -n 1)
[[ -n "$binary" ]] || { echo "fuzz.sh: the build made no $name" >&2; exit 2; }
echo "fuzz.sh: fuzz build $(( $(date +%s) - start )) s, $(du -sh "$build" | cut -f1) in $build" >&2

# Seed the private corpus from the committed one (only new files: the work corpus keeps its growth).
cp -n "$committed"/* "$work/corpus/" 2>/dev/null || true
export FUZZ_FINDINGS=$work/findings.jsonl  # the targets append each finding's case line here
lines() { if [[ -f "$1" ]]; then wc -l < "$1"; else echo 0; fi; }
before=$(lines "$FUZZ_FINDINGS")
status=0
fork=()
[[ "$jobs" -gt 1 ]] && fork=(-fork="$jobs" -ignore_crashes=1)
"$binary" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
  -max_len="$max_len" -rss_limit_mb="$rss" "${fork[@]}" "$work/corpus" || status=$?
after=$(lines "$FUZZ_FINDINGS")
# crash-, leak-, timeout- and oom- inputs are findings; slow-unit- inputs (libFuzzer's note of a run
# over 10 s, not an error) are counted apart and do not fail the run.
artifacts=$(find "$work/artifacts" -type f -newermt "@$start" ! -name 'slow-unit-*' | wc -l)
slow=$(find "$work/artifacts" -type f -newermt "@$start" -name 'slow-unit-*' | wc -l)
echo "fuzz.sh: $((after - before)) new case lines in $FUZZ_FINDINGS, $artifacts new inputs in $work/artifacts ($slow slow units besides, not findings)" >&2
if [[ $((after - before)) -gt 0 ]]; then tail -n $((after - before)) "$FUZZ_FINDINGS"; fi
if [[ $((after - before)) -gt 0 || "$artifacts" -gt 0 || "$status" -ne 0 ]]; then exit 1; fi
exit 0
