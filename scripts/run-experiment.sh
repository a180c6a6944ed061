#!/usr/bin/env bash
# The main command: builds every FMU, then runs a paper experiment through the Rust
# co-simulation master and writes the CSV, the figures and a summary to out/.
#   scripts/run-experiment.sh                      experiment 5-1 on the printed model
#   scripts/run-experiment.sh --experiment 5-2     experiment 5-2
#   scripts/run-experiment.sh --model consistent   either experiment on the consistent model
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --release -p fmu-pack
cargo build --release -p cosim-master
.venv/bin/python scripts/experiment.py "$@"
