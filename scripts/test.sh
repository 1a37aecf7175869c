#!/usr/bin/env bash
# All tests: Rust unit, integration and FMI host tests (they load the release
# cdylib, so it is built first), then the Python tests through fmpy and ecospy.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Formatting as rustfmt.toml sets it (a diff here names the file to format).
cargo fmt --check
cargo test --release --locked
.venv/bin/python -m pytest -q tests/python
