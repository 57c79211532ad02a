#!/usr/bin/env bash
# The stability table (docs/stability.md) of the model before the twin issue's changes: commit
# 5025898, the main of 2026-12-15. That model has no stability analysis, so this script puts
# today's (model/src/stability/, sweep/src/basin.rs and sweep/src/stability.rs, which read only
# what both models have: the closed loop's state and the CPG) into a worktree of that commit and
# prints the table with sweep/examples/stability_table.rs.
#
#   scripts/stability-before.sh [COMMIT]     (about 3 minutes: a release build of model and sweep)
set -euo pipefail
cd "$(dirname "$0")/.."
commit=${1:-5025898}
here=$PWD
dir=${CARGO_TARGET_DIR:-$here/target}/stability-before
if [[ -d $dir ]]; then
  git worktree remove --force "$dir"
fi
git worktree add --quiet --detach "$dir" "$commit"
trap 'git -C "$here" worktree remove --force "$dir"' EXIT

cp -r model/src/stability "$dir/model/src/"
cp sweep/src/basin.rs sweep/src/stability.rs "$dir/sweep/src/"
mkdir -p "$dir/sweep/examples"
cp sweep/examples/stability_table.rs "$dir/sweep/examples/"
# The analysis reads the loop's latency queue, which the model keeps private to its module.
sed -i -e 's/^    ticks: u64,/    pub(crate) ticks: u64,/' -e 's/^    latency: usize,/    pub(crate) latency: usize,/' \
  -e 's/^    in_flight: /    pub(crate) in_flight: /' "$dir/model/src/simulate.rs"
grep -q 'pub(crate) in_flight' "$dir/model/src/simulate.rs" || { echo "stability-before: the loop's state differs at $commit" >&2; exit 1; }
echo 'pub mod stability;' >>"$dir/model/src/lib.rs"
printf 'pub mod basin;\npub mod stability;\n' >>"$dir/sweep/src/lib.rs"
echo "stability-before: building the model of $commit with today's analysis" >&2
(cd "$dir" && CARGO_TARGET_DIR="$here/target/stability-before-build" cargo run --quiet --release -p ecowalker-sweep --example stability_table)
