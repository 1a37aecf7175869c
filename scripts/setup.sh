#!/usr/bin/env bash
# Builds railfmu in release (the CLI and the FMU library), makes the
# Python environment in .venv (fmpy, ecospy, pytest, numpy, matplotlib,
# dask with distributed, tqdm, fmu-manipulation-toolbox) if it is not there
# yet, then the binaries that `railfmu export` ships in an FMU:
#   linux64  scripts/build-linux64.sh  (glibc 2.17 symbols, stripped)
#   win64    scripts/build-win64.sh    (cross-built DLL, stripped)
# so that `railfmu export` writes both platforms. RAILFMU_SKIP_WIN64=1 skips
# the Windows build (its cross tool chain comes from Debian's packages).
# Safe to run again: it only does what is missing or changed.
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cargo >/dev/null || { echo "setup: cargo not found; install Rust (rustup) first" >&2; exit 1; }
# No path of this machine may end up in the FMU's binary (panic locations,
# debug info): remap the checkout and cargo's home to neutral names in a
# machine-local cargo config (git-ignored; rewritten only when it changes).
cargo_home=${CARGO_HOME:-$HOME/.cargo}
want="# written by scripts/setup.sh for this machine
[build]
rustflags = [\"--remap-path-prefix=$cargo_home=cargo-home\", \"--remap-path-prefix=$PWD=railfmu\"]"
mkdir -p .cargo
if [ "$(cat .cargo/config.toml 2>/dev/null)" != "$want" ]; then
    printf '%s\n' "$want" > .cargo/config.toml
fi
cargo build --release --locked

PY=${PYTHON:-python3}
# What the tests and examples import; an existing .venv that lacks any of
# them (an older checkout's) gets them added, nothing else is touched.
modules=(fmpy ecospy pytest numpy matplotlib dask distributed tqdm fmu_manipulation_toolbox)
packages=("fmpy==0.3.32" "ecospy==0.7.2" "pytest>=8" numpy matplotlib "dask[distributed]==2026.11.0" "tqdm>=4.66"
    "fmu-manipulation-toolbox==2.0")
have_all='import importlib.util, sys; sys.exit(any(importlib.util.find_spec(m) is None for m in sys.argv[1:]))'
if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv" >&2
    "$PY" -m venv .venv
fi
if ! .venv/bin/python -c "$have_all" "${modules[@]}" 2>/dev/null; then
    echo "setup: installing into .venv: ${packages[*]}" >&2
    .venv/bin/pip install --quiet --disable-pip-version-check "${packages[@]}"
fi

if [ ! -e /usr/lib/x86_64-linux-gnu/libtbb.so.12 ] && ! ldconfig -p 2>/dev/null | grep -q libtbb.so.12; then
    echo "setup: warning: libtbb.so.12 not found; ecospy needs it (apt-get install libtbb12)" >&2
fi

# The shipped binaries (each script prints the path of its binary last).
bash scripts/build-linux64.sh >/dev/null
if [ "${RAILFMU_SKIP_WIN64:-0}" = 1 ]; then
    echo "setup: RAILFMU_SKIP_WIN64=1: no win64 binary built; exported FMUs hold linux64 only" >&2
else
    bash scripts/build-win64.sh >/dev/null
fi
