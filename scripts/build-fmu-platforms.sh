#!/usr/bin/env bash
# Builds the FMU shared library for the platforms other than this machine's (Linux x86-64), so that
# `ecowalker fmu build --platform-lib ...` can put them into the FMUs beside the Linux one:
#   x86_64-windows  target x86_64-win7-windows-gnu   -> ecowalker_fmu.dll   (MinGW-w64 linker)
#   aarch64-linux   target aarch64-unknown-linux-gnu -> libecowalker_fmu.so (aarch64 GNU linker)
# Prints one `PLATFORM=PATH` line per library on stdout (the form --platform-lib takes).
#
# The rustup toolchain here has the standard library for Linux x86-64 only and cannot fetch others
# (no network but the package registries), so std is built from source with Debian's Rust
# (rustc-web, cargo-web and rust-web-src: one version) and -Zbuild-std; RUSTC_BOOTSTRAP=1 lets a
# stable compiler take that flag. See docs/fmu.md, "Platforms".
#
#   scripts/build-fmu-platforms.sh [--install]   (--install: the Debian packages first, as root)
set -euo pipefail
cd "$(dirname "$0")/.."

debs=(rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-dev-arm64-cross libclang-dev)
if [[ ${1:-} == --install ]]; then
  scripts/install-debs.sh "${debs[@]}" >&2
fi
for tool in /usr/bin/cargo /usr/bin/rustc x86_64-w64-mingw32-gcc aarch64-linux-gnu-gcc; do
  command -v "$tool" >/dev/null || {
    echo "build-fmu-platforms: $tool is missing: run scripts/build-fmu-platforms.sh --install (Debian: ${debs[*]})" >&2
    exit 1
  }
done

# bindgen (the fmi-sys crate's build script) parses the FMI headers for the target; for MinGW it
# needs clang's own headers (mm_malloc.h) on its search path.
clang_include=$(ls -d /usr/lib/llvm-*/lib/clang/*/include 2>/dev/null | sort -V | tail -1)
[[ -n $clang_include ]] || { echo "build-fmu-platforms: no clang include directory (install libclang-dev)" >&2; exit 1; }

target_dir=${CROSS_TARGET_DIR:-target/cross}
export RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1
# The shipped libraries carry no debug information (the release profile's line tables would make
# each one 14-17 MB); the code generated is the same.
export CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=debuginfo
# rustup's environment would make Debian's cargo call rustup's compiler.
unset RUSTUP_TOOLCHAIN CARGO_BUILD_TARGET
# test-all.sh's clippy-driver is rustup's and cannot drive Debian's compiler.
unset RUSTC_WORKSPACE_WRAPPER CLIPPY_ARGS

export CARGO_TARGET_X86_64_WIN7_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc
export CC_x86_64_win7_windows_gnu=x86_64-w64-mingw32-gcc AR_x86_64_win7_windows_gnu=x86_64-w64-mingw32-ar
export BINDGEN_EXTRA_CLANG_ARGS_x86_64_win7_windows_gnu="-isystem $clang_include --target=x86_64-w64-mingw32"
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
export CC_aarch64_unknown_linux_gnu=aarch64-linux-gnu-gcc AR_aarch64_unknown_linux_gnu=aarch64-linux-gnu-ar
# Both targets in one cargo call: the build scripts and proc macros (bindgen above all) are compiled
# once for both, and the two standard libraries and crate graphs keep both cores busy.
echo "build-fmu-platforms: x86_64-win7-windows-gnu and aarch64-unknown-linux-gnu" >&2
/usr/bin/cargo build --quiet --release --locked -p ecowalker-fmu --lib \
  --target x86_64-win7-windows-gnu --target aarch64-unknown-linux-gnu \
  -Zbuild-std=std,panic_abort --target-dir "$target_dir" >&2

echo "x86_64-windows=$target_dir/x86_64-win7-windows-gnu/release/ecowalker_fmu.dll"
echo "aarch64-linux=$target_dir/aarch64-unknown-linux-gnu/release/libecowalker_fmu.so"
