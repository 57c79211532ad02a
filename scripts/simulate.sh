#!/usr/bin/env bash
# The main job on a fresh machine: installs what the build needs (Debian's libclang-dev: the `fmi`
# crate generates its FMI bindings with bindgen), builds in the release profile and runs
# `ecowalker simulate` with the arguments given (default: the paper's protocol for GAS+SOL).
#   scripts/simulate.sh [SIMULATE ARGUMENTS...]       e.g. scripts/simulate.sh --rrd run.rrd
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-debs.sh libclang-dev
exec cargo run --release -p ecowalker -- simulate "$@"
