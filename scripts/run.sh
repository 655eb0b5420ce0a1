#!/usr/bin/env bash
# The main job from a clean clone: install what is missing, build, and run the quick report
# (`testbed report --quick`: every reference check and the benchmarks as one offline page,
# docs/report.md). Prints where the page is; with a display, offers to open it, and the complete
# example (examples/complete_example) when it is built.
# Usage: scripts/run.sh [--full] [more testbed report options]   (--full: the full report, not --quick)
# Exit status: the report's (0 every check passed, 1 one failed, 2 bad input).
set -euo pipefail
cd "$(dirname "$0")/.."
quick=(--quick)
if [[ "${1:-}" == "--full" ]]; then quick=(); shift; fi
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0; fi
bash scripts/install-deps.sh
cmake --preset release
# The report runs what is built: testbed, the benchmark programs and the samples (examples/<name>/).
known=$(cmake --build --preset release --target help | sed -n 's/^\([A-Za-z0-9_.-]*\): .*/\1/p')
targets=(testbed)
wanted=(bench_narrow bench_broad)
for dir in examples/*/; do
  name=$(basename "$dir")
  if [[ "$name" != plugins ]]; then wanted+=("$name"); fi
done
for t in "${wanted[@]}"; do
  if grep -qx "$t" <<< "$known"; then targets+=("$t"); fi
done
cmake --build --preset release --target "${targets[@]}"
status=0
./build/release/testbed/testbed report "${quick[@]}" --out out/report "$@" || status=$?
page="$(pwd)/out/report/index.html"
echo "run: the page is $page (open it in any browser; file://$page)"
if [[ -n "${DISPLAY:-}" && -t 0 ]]; then
  read -r -p "run: open it now? [y/N] " answer
  if [[ "$answer" == [yY]* ]]; then xdg-open "$page" >/dev/null 2>&1 || echo "run: xdg-open failed; open $page by hand"; fi
  complete=build/release/examples/complete_example/complete_example
  if [[ -x "$complete" ]]; then
    read -r -p "run: start the complete example ($complete)? [y/N] " answer
    if [[ "$answer" == [yY]* ]]; then "$complete" || true; fi
  fi
fi
exit "$status"
