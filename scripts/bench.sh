#!/usr/bin/env bash
# Benchmarks (not part of the test command): builds the FMUs, the master and its fmu_steps
# example, then prints scripts/bench.py's table. Extra arguments go to bench.py
# (--no-criterion skips the criterion bench of the model, slow to build the first time).
set -euo pipefail
cd "$(dirname "$0")/.."
for a in "$@"; do
  case "$a" in
    -h|--help)
      # The options only: nothing is built.
      [ -x .venv/bin/python ] || { echo "bench.sh: .venv is missing: run scripts/setup.sh first" >&2; exit 2; }
      exec .venv/bin/python scripts/bench.py --help ;;
  esac
done
cargo run --release -p fmu-pack
cargo build --release -p cosim-master --bins --examples
cargo build --release -p fmu-loader --example me_calls
cargo build --release -p unicycle-model --example eval_cost
.venv/bin/python scripts/bench.py "$@"
