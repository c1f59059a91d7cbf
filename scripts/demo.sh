#!/usr/bin/env bash
# The README's demo: simulate a short city drive with ground truth, run the odometry on it and
# print its errors against the ground truth.
#   scripts/demo.sh [config] [frames]     (defaults: configs/frame_to_map.yaml, 100 frames)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
config="${1:-$here/configs/frame_to_map.yaml}"
frames="${2:-100}"
bin="$here/build/pipelines/lidarmesh"
out="$here/results/demo"

if [ ! -x "$bin" ]; then
  "$here/scripts/install_deps.sh"
  cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$here/build" -j "$(nproc)" --target lidarmesh
fi
"$bin" simulate --world city --sensor hdl64 --frames "$frames" --seed 1 --no-ground-truth --out "$out/data"
"$bin" run --config "$config" --data "$out/data" --sequence 00 --out "$out/run"
