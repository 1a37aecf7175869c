#!/usr/bin/env bash
# All tests: formatting and lints, Rust unit, integration and FMI host tests (they load the release
# cdylib, so it is built first), the shipped binaries (the linux64 one needs
# no glibc newer than 2.17; the win64 one runs under wine with the results of
# linux64), then the Python tests through fmpy, ecospy and
# fmu-manipulation-toolbox's checker.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Formatting as rustfmt.toml sets it (a diff here names the file to format).
cargo fmt --check
# Lints: every clippy warning is an error (Cargo.toml's [lints] says which are allowed and why).
cargo clippy --release --locked --all-targets -- -D warnings
cargo test --release --locked
# The binaries setup.sh built for the FMUs.
bash scripts/check-glibc.sh
bash scripts/test-win64.sh
.venv/bin/python -m pytest -q tests/python
