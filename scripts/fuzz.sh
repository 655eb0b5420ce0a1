#!/usr/bin/env bash
# Runs the fuzz/sat libFuzzer target for N seconds (default 1800) with progress, on the corpus in
# fuzz/corpus/sat; new inputs that grow coverage are merged back into the corpus, and any crash is
# minimised (-minimize_crash) and kept in the corpus as crash-*.
#   scripts/fuzz.sh [SECONDS] [JOBS]
# FUZZ_BUILD=DIR builds in DIR (same settings as the fuzz preset) instead of build/fuzz.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-1800}
jobs=${2:-1}
if [ -n "${FUZZ_BUILD:-}" ]; then
  build=$FUZZ_BUILD
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DTESTBED_FUZZ=ON -DTESTBED_SANITIZE=ON -DTESTBED_BUILD_TESTS=OFF \
    -DTESTBED_BUILD_BENCH=OFF >/dev/null
else
  build=$root/build/fuzz
  cmake --preset fuzz -S "$root" >/dev/null
fi
cmake --build "$build" --target fuzz_sat -j2
corpus=$root/fuzz/corpus/sat
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/new"
status=0
if [ "$jobs" -gt 1 ]; then
  # Parallel jobs: libFuzzer writes each job's progress to fuzz-N.log in the current folder.
  (cd "$work" && "$build/fuzz/fuzz_sat" -max_total_time="$seconds" -print_final_stats=1 -jobs="$jobs" \
    -workers="$jobs" -artifact_prefix="$work/" -max_len=1024 "$work/new" "$corpus") || status=$?
  tail -n 20 "$work"/fuzz-*.log || true
else
  "$build/fuzz/fuzz_sat" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/" \
    -max_len=1024 "$work/new" "$corpus" || status=$?
fi
for crash in "$work"/crash-* "$work"/oom-* "$work"/timeout-*; do
  [ -e "$crash" ] || continue
  "$build/fuzz/fuzz_sat" -minimize_crash=1 -runs=10000 -exact_artifact_path="$crash.min" "$crash" || true
  cp "${crash}.min" "$corpus/$(basename "$crash")" 2>/dev/null || cp "$crash" "$corpus/"
  echo "finding kept in $corpus/$(basename "$crash")"
done
# Keep the corpus small: merge the new coverage into it.
"$build/fuzz/fuzz_sat" -merge=1 "$corpus" "$work/new" >/dev/null 2>&1 || true
exit $status
