#!/usr/bin/env bash
# The downloadable FMU set, all three platforms, in one command: builds the program and the Windows
# x86-64 and Linux aarch64 FMU libraries (scripts/build-fmu-platforms.sh; --install first installs
# its Debian packages, as root), then writes DIR with `ecowalker fmu build --dist`: both FMUs for
# FMI 2.0 and 3.0, the SSP, a README for FMU users, the fmpy closed loop and SHA256SUMS.
#   scripts/dist.sh [DIR=dist] [--install]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-dist}
[[ $dir == --install ]] && dir=dist
install=()
[[ " $* " == *" --install "* ]] && install=(--install)
cargo build --release -p ecowalker >&2
platform_libs=()
while IFS= read -r line; do
  platform_libs+=(--platform-lib "$line")
done < <(scripts/build-fmu-platforms.sh "${install[@]}")
exec target/release/ecowalker fmu build --require-all-platforms --dist "$dir" "${platform_libs[@]}"
