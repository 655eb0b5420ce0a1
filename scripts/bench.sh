#!/usr/bin/env bash
# Builds the release preset and runs the benchmarks (bench/README.md): narrow phase against FCL and
# Bullet, broad phase and rays against Bullet and Embree, lighting cost against light count
# (`testbed bench-lights`). Writes Google Benchmark JSON, CSV tables, Markdown tables (tables.md) and
# PNG plots into the results folder (the lighting sweep in lights/), plus machine.txt (CPU, load,
# peer versions). Exits non-zero when a benchmark check fails (a pair count that disagrees).
#
# Usage: scripts/bench.sh [--quick] [--out DIR] [--repetitions N] [--only narrow|broad|lights]
#                         [--lights-args "ARGS"] [--no-build] [--build-dir DIR] [-- Google Benchmark flags]
#   --quick          tiny sizes, one repetition (the smoke test; numbers mean nothing)
#   --out DIR        results folder (default out/bench, or out/bench-quick with --quick)
#   --repetitions N  repetitions of every benchmark, interleaved at random (default 5)
#   --only WHICH     run only bench_narrow, only bench_broad or only testbed bench-lights
#   --lights-args A  more arguments for bench-lights (e.g. "--device NVIDIA --counts 1,...,65536");
#                    default "--sizes 1280x720" (lavapipe takes about an hour for all modes there)
#   --no-build       use the programs already built in the build folder
#   --build-dir DIR  the build folder (default build/release)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
quick=0 build=1 out="" reps=5 only="" build_dir="$root/build/release" extra=() lights_args="--sizes 1280x720"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 ;;
    --no-build) build=0 ;;
    --out) out=$2; shift ;;
    --repetitions) reps=$2; shift ;;
    --only) only=$2; shift ;;
    --lights-args) lights_args=$2; shift ;;
    --build-dir) build_dir=$2; shift ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "bench.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [[ -n "$only" && "$only" != narrow && "$only" != broad && "$only" != lights ]]; then
  echo "bench.sh: --only takes narrow, broad or lights, not '$only'" >&2; exit 2
fi
# run WHICH: whether step WHICH (narrow, broad, lights) is on.
run() { [[ -z "$only" || "$only" == "$1" ]]; }
if [[ $quick -eq 1 ]]; then reps=1; fi
if [[ -z "$out" ]]; then out="$root/out/bench$([[ $quick -eq 1 ]] && echo -quick)"; fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

step() { echo "bench.sh [$(date +%H:%M:%S)] $*" >&2; }

for tool in python3 gnuplot; do
  if ! command -v "$tool" >/dev/null; then
    echo "bench.sh: '$tool' is missing; run scripts/install-deps.sh (it installs gnuplot-nox)" >&2; exit 1
  fi
done

if [[ $build -eq 1 ]]; then
  step "building the release preset (bench_narrow, bench_broad, testbed)"
  (cd "$root" && cmake --preset release >/dev/null && cmake --build --preset release --target bench_narrow bench_broad testbed)
fi
needed=()
if run narrow; then needed+=(bench/bench_narrow); fi
if run broad; then needed+=(bench/bench_broad); fi
if run lights; then needed+=(testbed/testbed); fi
for p in "${needed[@]}"; do
  if [[ ! -x "$build_dir/$p" ]]; then echo "bench.sh: $build_dir/$p not built" >&2; exit 1; fi
done

# The machine and the peers, for bench/README.md.
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  for pkg in libfcl-dev libbullet-dev libembree-dev libbenchmark-dev; do
    echo "$pkg: $(dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null || echo 'not installed')"
  done
  echo "compiler: $(c++ --version | head -1)"
  echo "repetitions: $reps (interleaved at random), quick: $quick"
} > "$out/machine.txt"
step "machine: $(sed -n 's/^cpu: //p' "$out/machine.txt"), load $(cut -d' ' -f1-3 /proc/loadavg)"

common=(--benchmark_out_format=json --benchmark_counters_tabular=false)
if [[ $reps -gt 1 ]]; then
  common+=(--benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true
           --benchmark_display_aggregates_only=true)
fi
qflag=()
if [[ $quick -eq 1 ]]; then qflag=(--quick); fi

status=0
if run narrow; then
  step "bench_narrow: pair sets, verdict agreement (oracle on disagreements), then timing -> $out/narrow.json"
  rm -f "$out/narrow.json"
  "$build_dir/bench/bench_narrow" "${qflag[@]}" "${common[@]}" --benchmark_out="$out/narrow.json" \
    --agreement_out="$out/narrow_agreement.csv" --disagreements_out="$out/narrow_disagreements.jsonl" \
    "${extra[@]}" | tee "$out/narrow.txt" || status=1
fi
if run broad; then
  step "bench_broad: scenes, reference pair counts, then timing -> $out/broad.json"
  rm -f "$out/broad.json"
  "$build_dir/bench/bench_broad" "${qflag[@]}" "${common[@]}" --benchmark_out="$out/broad.json" \
    "${extra[@]}" | tee "$out/broad.txt" || status=1
fi
if run lights; then
  # The lighting sweep (testbed bench-lights): CSV, JSON, and through bench/report.py --lights the tables and
  # gnuplot PNGs, in lights/; progress on stderr.
  step "testbed bench-lights ${qflag[*]} $lights_args -> $out/lights"
  read -r -a largs <<< "$lights_args"
  if [[ $quick -eq 1 ]]; then largs=(--quick); fi
  "$build_dir/testbed/testbed" bench-lights "${largs[@]}" --out "$out/lights" | tee "$out/lights.txt" || status=1
fi
if [[ $status -ne 0 ]]; then
  echo "bench.sh: a benchmark program FAILED (a check above says which); no report written" >&2; exit 1
fi

expected=(machine.txt)
if run narrow || run broad; then
  step "tables and plots"
  python3 "$root/bench/report.py" "$out"
  for gp in "$out"/plots/*.gp; do gnuplot "$gp"; done
  expected+=(tables.md)
fi

# Everything the run promises must be there.
if run narrow; then
  expected+=(narrow.json narrow.csv narrow_agreement.csv narrow_obb-obb.png narrow_aabb-obb.png narrow_sphere-obb.png
            narrow_capsule-obb.png narrow_hull-hull.png)
fi
if run lights; then expected+=(lights/lights.csv lights/lights.json); fi
if run broad; then expected+=(broad.json broad.csv rays.csv broad_replace.png broad_small.png rays.png); fi
for f in "${expected[@]}"; do
  if [[ ! -s "$out/$f" ]]; then echo "bench.sh: $out/$f was not written" >&2; exit 1; fi
done
step "done: $out (tables.md, *.csv, *.png, *.json)"
