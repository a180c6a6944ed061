#!/usr/bin/env bash
# The inner loop (about 2 minutes on a warm build): formatting, the FMUs for this machine only
# (no cross builds), every Rust test optimised but the valgrind ones, and the Python tests that
# check the exported interface and the trajectories. scripts/test.sh runs everything.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x .venv/bin/python ] || scripts/setup.sh

cargo fmt --all -- --check
cargo run --release -q -p fmu-pack
cargo build --release -q -p cosim-master
# The three valgrind tests (leak.rs, handles_valgrind.rs) take most of the Rust suite's time.
cargo test --release -q --workspace -- --skip leak
.venv/bin/python -m pytest -q tests/test_validate.py tests/test_committed_xml.py \
  tests/test_model_structure.py tests/test_trajectories_unchanged.py tests/test_named_refusals.py \
  tests/test_repo_links.py
