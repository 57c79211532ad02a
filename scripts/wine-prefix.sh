#!/usr/bin/env bash
# Makes the Wine prefix that tests/tests/e2e/platforms.rs runs the Windows FMUs in, and checks it.
#
#   scripts/wine-prefix.sh PREFIX WINE_TMPDIR
#
# A no-op when PREFIX is complete and current. Otherwise `wineboot --init` makes it, and the script
# waits for Wine's server to exit and checks that kernel32.dll is there. Why a step of its own: when
# the first Windows program of a run also makes the prefix, Wine boots it and starts the program
# with a time limit; on a loaded machine (the suite runs two tests at a time on two cores) the boot
# can miss it, and the program then fails with "could not load kernel32.dll, status c0000135"
# (a clean-clone CI run did). Made here, before the suite, with the machine otherwise idle, and
# with Wine's errors shown, that cannot happen mid-test.
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: scripts/wine-prefix.sh PREFIX WINE_TMPDIR" >&2
  exit 2
fi
prefix=$1
wine_tmp=$2
wine=/usr/lib/wine/wine64
if [[ ! -x $wine ]]; then
  echo "wine-prefix: $wine is missing (Debian package wine64; scripts/test-all.sh installs it)" >&2
  exit 1
fi
mkdir -p "$prefix" "$wine_tmp"
prefix=$(cd "$prefix" && pwd)
wine_tmp=$(cd "$wine_tmp" && pwd)
# The same environment as the tests' Wine programs (platforms.rs, wine_env).
export WINEPREFIX=$prefix TMPDIR=$wine_tmp WINEDLLOVERRIDES="mscoree,mshtml="
unset DISPLAY

kernel32=$prefix/drive_c/windows/system32/kernel32.dll
# Wine updates a prefix whose .update-timestamp is not its setup file's (wine.inf's) time.
inf=/usr/share/wine/wine.inf
current=yes
if [[ ! -f $kernel32 || ! -f $prefix/.update-timestamp ]]; then
  current=no
elif [[ -f $inf && $(tr -dc 0-9 <"$prefix/.update-timestamp") != $(stat -c %Y "$inf") ]]; then
  current=no
fi
if [[ $current == yes ]]; then
  exit 0
fi

# Wine's errors go to a log, shown if the prefix cannot be made (a new prefix without a display
# always prints some: no window driver, no tray).
log=$wine_tmp/wineboot.log
if ! WINEDEBUG=-all,err+all "$wine" wineboot --init >"$log" 2>&1 || ! wineserver --wait || [[ ! -f $kernel32 ]]; then
  cat "$log" >&2
  echo "wine-prefix: wineboot --init did not make $prefix (no $kernel32); remove the folder and run again" >&2
  exit 1
fi
rm -f "$log"
