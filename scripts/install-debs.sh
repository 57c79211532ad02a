#!/usr/bin/env bash
# Installs the Debian packages given that are missing (as root, or through sudo when there is one).
# On a machine without dpkg (Fedora, Arch, macOS, ...) it installs nothing: it says so and leaves
# the rest to the caller's own check of what it needs.
#   scripts/install-debs.sh PACKAGE...
set -euo pipefail
if ! command -v dpkg >/dev/null; then
  echo "install-debs: not a Debian/Ubuntu machine (no dpkg): not installing $*" >&2
  exit 0
fi
missing=()
for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
((${#missing[@]})) || exit 0
echo "installing the Debian packages ${missing[*]}" >&2
as_root=()
if [[ $(id -u) != 0 ]]; then
  command -v sudo >/dev/null || { echo "need root (or sudo) to install ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq "${missing[@]}"
