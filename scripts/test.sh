#!/usr/bin/env bash
# The whole test suite from a clean clone: install what is missing, build (release preset, -j2),
# run every CTest test. Exits non-zero on any failure. `.ci/run` calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
ctest --preset release
