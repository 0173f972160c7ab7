#!/bin/bash
# Frame time of the presets on the default scene, build against build, as issue 27
# measured it: (wall time of `render --frames N+1` − that of `--frames 1`) / N, so that
# start-up (context, shader compilation, the first captures) is left out, at 320×180 in
# the report's `final` mode. Each revision is built in a git worktree under WORK; the
# rounds run the builds interleaved (this machine's speed drifts within an hour) and the
# table gives each cell's median over the rounds, with its range.
#
#   docs/bench/compare-builds.sh WORK REV...        e.g. /tmp/cmp HEAD e6898de 69ad4ef
#
# "without bubbles" is each revision's own default scene with its [[bubble]] tables
# removed, under `--reflections off`. Environment: ROUNDS (3), FRAMES (40).
set -euo pipefail
work=${1:?usage: compare-builds.sh WORK REV...}
shift
(($# > 0)) || { echo "usage: compare-builds.sh WORK REV..." >&2; exit 2; }
rounds=${ROUNDS:-3}
frames=${FRAMES:-40}
repo=$(git rev-parse --show-toplevel)
mkdir -p "$work"
work=$(cd "$work" && pwd)

revs=()
for rev in "$@"; do
  sha=$(git -C "$repo" rev-parse --short "$rev")
  revs+=("$sha")
  tree="$work/$sha"
  [ -d "$tree" ] || git -C "$repo" worktree add --detach "$tree" "$sha" > /dev/null
  echo "building $rev ($sha)" >&2
  (cd "$tree" && CARGO_TARGET_DIR="$work/target-$sha" cargo build --release -q -p bubbles)
  awk '/^\[\[bubble\]\]/ { skip = 1; next } /^\[/ { skip = 0 } !skip' \
    "$tree/assets/scenes/default.toml" > "$work/no-bubbles-$sha.toml"
done

seconds() {
  local start end
  start=$(date +%s.%N)
  # A failed render must stop the run, not time an error (set -e does not reach
  # into the command substitution this runs in).
  "$@" > /dev/null || { echo "failed: $*" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

presets=(without-bubbles off every-frame adaptive)
results="$work/results.txt"
: > "$results"
for round in $(seq "$rounds"); do
  for sha in "${revs[@]}"; do
    bin="$work/target-$sha/release/bubbles"
    for preset in "${presets[@]}"; do
      if [ "$preset" = without-bubbles ]; then
        args=(--scene "$work/no-bubbles-$sha.toml" --reflections off)
      else
        args=(--reflections "$preset")
      fi
      common=(render "${args[@]}" --width 320 --height 180 --mode final --out "$work/last.png")
      one=$(cd "$work/$sha" && seconds "$bin" "${common[@]}" --frames 1) || exit 1
      many=$(cd "$work/$sha" && seconds "$bin" "${common[@]}" --frames $((frames + 1))) || exit 1
      ms=$(echo "($many - $one) * 1000 / $frames" | bc -l)
      printf '%s %s %s %.1f\n' "$round" "$sha" "$preset" "$ms" | tee -a "$results" >&2
    done
  done
done

python3 - "$results" "${revs[@]}" <<'EOF'
import statistics, sys
path, revs = sys.argv[1], sys.argv[2:]
cells = {}
for line in open(path):
    _, rev, preset, ms = line.split()
    cells.setdefault((rev, preset), []).append(float(ms))
print("| ms a frame, 320x180 | " + " | ".join(revs) + " |")
print("|---" * (len(revs) + 1) + "|")
for preset in ["without-bubbles", "off", "every-frame", "adaptive"]:
    row = []
    for rev in revs:
        v = cells[(rev, preset)]
        row.append(f"{statistics.median(v):.1f} ({min(v):.1f}–{max(v):.1f})")
    print(f"| {preset} | " + " | ".join(row) + " |")
EOF
