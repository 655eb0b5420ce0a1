#!/usr/bin/env bash
# The main job from a clean clone: install what is missing, build, and run it.
# Today the main job renders every shipped scene headless on lavapipe into out/<scene>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target testbed
mkdir -p out
for scene in scenes/*.json; do
  name=$(basename "$scene" .json)
  echo "run: rendering $scene -> out/$name.png"
  ./build/release/testbed/testbed render "$scene" --out "out/$name.png"
done
echo "run: done; images are in out/"
