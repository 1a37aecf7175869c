#!/usr/bin/env bash
# Builds the FMU library for 64-bit Windows (x86_64-pc-windows-gnu) on Linux
# and prints the DLL's path as the last line of stdout:
#   target/x86_64-pc-windows-gnu/fmu/railfmu.dll
#
# Which compiler:
# - a rustup toolchain that has the target installed
#   (`rustup target list --installed` lists x86_64-pc-windows-gnu): used as is;
# - otherwise Debian's rustc-web with the standard library's sources
#   (rust-web-src), built for the target with -Zbuild-std
#   (RUSTC_BOOTSTRAP=1 lets the stable compiler take the unstable flag).
# Both link with mingw-w64's gcc (x86_64-w64-mingw32-gcc), libgcc statically:
# the DLL imports system DLLs only.
#
# Run as root it installs what is missing with apt-get (rustc-web cargo-web
# rust-web-src gcc-mingw-w64-x86-64); otherwise it names the packages and stops.
# Safe to run again: a second run is a no-op build.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
target=x86_64-pc-windows-gnu
linker=x86_64-w64-mingw32-gcc
dll=target/$target/fmu/railfmu.dll

say() { echo "build-win64: $*" >&2; }
# shellcheck source=scripts/apt.sh
. scripts/apt.sh

# The rustup route, when its toolchain has the target.
use_rustup=0
if command -v rustup >/dev/null 2>&1 && rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    use_rustup=1
fi

# Debian packages this route needs: command or file that shows it → package.
missing=()
command -v "$linker" >/dev/null 2>&1 || missing+=(gcc-mingw-w64-x86-64)
if [ "$use_rustup" = 0 ]; then
    [ -x /usr/bin/rustc ] || missing+=(rustc-web)
    [ -x /usr/bin/cargo ] || missing+=(cargo-web)
    [ -d /usr/lib/rustlib/src/rust/library/std ] || missing+=(rust-web-src)
fi
if [ ${#missing[@]} -gt 0 ]; then
    say "missing ${missing[*]}: installing them (as root with apt-get)"
    if ! apt_install "${missing[@]}"; then
        say "not installed: ${missing[*]}; install them (as root: apt-get install ${missing[*]})"
        say "or add the target to a rustup toolchain (rustup target add $target) and install gcc-mingw-w64-x86-64"
        exit 1
    fi
fi

# No path of this machine in the DLL (panic locations): remap the checkout,
# cargo's home and the standard library's sources to neutral names. These
# flags replace .cargo/config.toml's build.rustflags (written by
# scripts/setup.sh for the checkout it ran in; a worktree or a moved checkout
# would otherwise leave its own path in the DLL).
cargo_home=${CARGO_HOME:-$HOME/.cargo}
flags=("--remap-path-prefix=$root=railfmu" "--remap-path-prefix=$cargo_home=cargo-home")
if [ "$use_rustup" = 1 ]; then
    sysroot=$(rustc --print sysroot)
    flags+=("--remap-path-prefix=$sysroot/lib/rustlib/src/rust=rust")
else
    src=/usr/lib/rustlib/src/rust
    flags+=("--remap-path-prefix=$src=rust" "--remap-path-prefix=$(readlink -f "$src")=rust")
fi
# libgcc linked in statically (rustc links gcc_eh and libpthread.a
# statically already when every crate is; this keeps gcc's driver from
# adding libgcc_s to a -shared link).
flags+=("-Clink-arg=-static-libgcc")
# CARGO_ENCODED_RUSTFLAGS (flags separated by 0x1f, so a path may hold
# spaces) takes precedence over RUSTFLAGS and every rustflags of the config;
# with --target it reaches the target's crates and the standard library only,
# not build scripts.
unset RUSTFLAGS CARGO_BUILD_RUSTFLAGS
CARGO_ENCODED_RUSTFLAGS=$(IFS=$'\x1f'; printf '%s' "${flags[*]}")
export CARGO_ENCODED_RUSTFLAGS
export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=$linker

# The cdylib alone (not the rlib beside it), so that LTO sees only what
# the exported FMI functions reach.
args=(rustc --profile fmu --lib --crate-type cdylib --no-default-features --locked --target "$target")
start=$(date +%s)
if [ "$use_rustup" = 1 ]; then
    say "rustup toolchain $(rustc -V | cut -d' ' -f2) with its $target standard library"
    nice -n 10 cargo "${args[@]}" >&2
else
    say "Debian $(/usr/bin/rustc -V | cut -d' ' -f2) with -Zbuild-std (first build: also the standard library)"
    RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 nice -n 10 /usr/bin/cargo "${args[@]}" -Zbuild-std=std,panic_unwind >&2
fi
say "done in $(($(date +%s) - start)) s"
[ -f "$dll" ] || { say "the build ended without $dll"; exit 1; }
# cargo has just found the DLL current with the source: say so by its time
# (export warns about a build older than the release library).
touch "$dll"
echo "$dll"
