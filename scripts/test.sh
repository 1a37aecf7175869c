#!/usr/bin/env bash
# All tests: Rust unit, integration and FMI host tests (they load the release
# cdylib, so it is built first), the shipped binaries (the linux64 one needs
# no glibc newer than 2.17; the win64 one runs under wine with the results of
# linux64), then the Python tests through fmpy, ecospy and
# fmu-manipulation-toolbox's checker.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Formatting as rustfmt.toml sets it (a diff here names the file to format).
cargo fmt --check
cargo test --release --locked
# The binaries setup.sh built for the FMUs.
bash scripts/check-glibc.sh
if [ -f scripts/test-win64.sh ]; then
    bash scripts/test-win64.sh
else
    echo "test: scripts/test-win64.sh is not in this checkout: the win64 binary is not run under wine" >&2
fi
.venv/bin/python -m pytest -q tests/python
