#!/usr/bin/env bash
# Builds the linux64 binary that railfmu ships in its FMUs: the FMU library
# alone (--lib --no-default-features), profile `fmu` (release without debug
# information, stripped), linked with cargo-zigbuild against the symbols of
# glibc 2.17, so that it loads on RHEL 7/8/9, Ubuntu 18.04/20.04, Debian 10/11
# and newer. Leaves target/x86_64-unknown-linux-gnu/fmu/librailfmu.so and
# prints that path as the last line of its standard output; then checks it
# with scripts/check-glibc.sh (no symbol newer than GLIBC_2.17, no path of
# this machine). `railfmu export` packages it as binaries/linux64/railfmu.so.
#
# Needs cargo (rustup's or Debian's, for the host target) and python3 with
# venv: zig and cargo-zigbuild come from the Python registry into .venv
# (the versions pinned below). Safe to run again: a second run installs
# nothing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

ZIGLANG_VERSION=0.17.1
ZIGBUILD_VERSION=0.24.1
TRIPLE=x86_64-unknown-linux-gnu
GLIBC=2.17
OUT=target/$TRIPLE/fmu/librailfmu.so

command -v cargo >/dev/null || { echo "build-linux64: cargo not found; install Rust (rustup) first" >&2; exit 1; }
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    echo "build-linux64: creating .venv" >&2
    "$PY" -m venv .venv || { echo "build-linux64: cannot create .venv (on Debian: apt-get install python3-venv)" >&2; exit 1; }
fi

# The pinned tools, installed only when another version (or none) is there.
have_zig=$(.venv/bin/python -m ziglang version 2>/dev/null || true)
have_zigbuild=$(.venv/bin/cargo-zigbuild --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have_zig" != "$ZIGLANG_VERSION" ] || [ "$have_zigbuild" != "$ZIGBUILD_VERSION" ]; then
    echo "build-linux64: installing into .venv: ziglang==$ZIGLANG_VERSION cargo-zigbuild==$ZIGBUILD_VERSION" >&2
    .venv/bin/pip install --quiet --disable-pip-version-check "ziglang==$ZIGLANG_VERSION" "cargo-zigbuild==$ZIGBUILD_VERSION"
fi

# cargo-zigbuild runs zig as `python3 -m ziglang`: the venv's python first.
export PATH="$PWD/.venv/bin:$PATH"
# zig's cache under target/ (not in $HOME), kept between runs.
export ZIG_GLOBAL_CACHE_DIR="$PWD/target/zig-cache"
export ZIG_LOCAL_CACHE_DIR="$PWD/target/zig-cache"

# No path of this machine in the binary (panic locations of our code and of
# the crates): the same remapping as scripts/setup.sh writes for the host
# build, given here for this target so that the script stands alone.
cargo_home=${CARGO_HOME:-$HOME/.cargo}
flags="[\"--remap-path-prefix=$cargo_home=cargo-home\", \"--remap-path-prefix=$PWD=railfmu\"]"

start=$(date +%s)
nice -n 10 cargo zigbuild --locked --profile fmu --lib --no-default-features \
    --target "$TRIPLE.$GLIBC" --config "target.$TRIPLE.rustflags=$flags" >&2
echo "build-linux64: built in $(($(date +%s) - start)) s" >&2

[ -f "$OUT" ] || { echo "build-linux64: $OUT is missing after the build" >&2; exit 1; }
bash scripts/check-glibc.sh "$OUT" "$GLIBC" >&2
# cargo has just found the binary current with the source: say so by its
# time, so that export's "older than the release build" warning (which a
# mere relink of the release library would otherwise trigger) stays true.
touch "$OUT"
echo "$OUT"
