#!/usr/bin/env bash
# The main job on a fresh machine: installs what the build needs (Debian's libclang-dev: the `fmi`
# crate generates its FMI bindings with bindgen; elsewhere the build says what to install), builds
# in the release profile and runs
# `ecowalker simulate` with the arguments given (default: the paper's protocol for GAS+SOL).
#   scripts/simulate.sh [SIMULATE ARGUMENTS...]       e.g. scripts/simulate.sh --rrd run.rrd
set -euo pipefail
cd "$(dirname "$0")/.."
# LIBCLANG_PATH set: libclang is there some other way, and nothing needs root.
[[ -n ${LIBCLANG_PATH:-} ]] || scripts/install-debs.sh libclang-dev
exec cargo run --release -p ecowalker -- simulate "$@"
