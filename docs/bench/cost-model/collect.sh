#!/bin/bash
# The capture logs the cost model (bubbles/src/reflections/capture_cost.rs) is fitted to:
# ROUNDS (default five) rounds of ten runs — the default scene (the window's look at
# 640x360), the bench's seeded and busy scenes, and the default and seeded scenes with 16 lights, at 640x360
# and 320x180, 40 frames each, under the adaptive preset — the rounds in alternating
# order, since this machine's speed drifts within an hour. Run from the repository root
# after `cargo build --release`; then
#   python3 docs/bench/fit-capture-cost.py OUT/*.csv
set -euo pipefail
out=${1:?usage: collect.sh OUT-DIR}
mkdir -p "$out"
bin=target/release/bubbles
here=docs/bench/cost-model
runs=(
  "$here/lamps.toml final 320 180 lamps-320"
  "assets/scenes/bench-busy.toml final 640 360 busy-640"
  "$here/seeded-lamps.toml final 320 180 seeded-lamps-320"
  "$here/seeded.toml final 640 360 seeded-640"
  "assets/scenes/default.toml final 320 180 default-320"
  "$here/lamps.toml physical 640 360 lamps-640"
  "assets/scenes/bench-busy.toml final 320 180 busy-320"
  "$here/seeded-lamps.toml final 640 360 seeded-lamps-640"
  "$here/seeded.toml final 320 180 seeded-320"
  "assets/scenes/default.toml physical 640 360 default-640"
)
for round in $(seq "${ROUNDS:-5}"); do
  order=("${runs[@]}")
  if (( round % 2 == 0 )); then
    mapfile -t order < <(printf '%s\n' "${runs[@]}" | tac)
  fi
  for run in "${order[@]}"; do
    read -r scene mode w h name <<< "$run"
    aa=none
    [ "$mode" = physical ] && aa=fxaa
    "$bin" render --scene "$scene" --mode "$mode" --antialias "$aa" --reflections adaptive \
      --width "$w" --height "$h" --frames 40 --out "$out/last.png" \
      --capture-log "$out/r$round-$name.csv" > /dev/null
  done
done
