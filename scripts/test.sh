#!/usr/bin/env bash
# The test command: formatting, lints, Rust tests, the FMUs built and validated, the Python
# suite that drives them through fmpy and libcosim.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
# The FMUs first, for every platform (tests/test_platforms.py checks the cross binaries): the Rust
# conformance tests and the Python suite load the built libraries.
pack_start=$SECONDS
cargo run --release -p fmu-pack -- --all-platforms
echo "test: fmu-pack --all-platforms took $((SECONDS - pack_start)) s"
.venv/bin/python tools/unicycle-fmu/build_wheel.py
cargo build --release -p cosim-master
cargo test --workspace
# Again optimised, as the FMUs ship: what the optimiser changes (a dropped check, a miscompile such
# as rust-lang/rust#155241, which broke a release-only test) shows only here.
cargo test --workspace --release
for f in target/fmu/*.fmu target/fmu/aarch64-linux-fmi2/*.fmu target/fmu/fmi3/*.fmu; do
  [ -e "$f" ] || continue
  echo "fmpy validate $f"
  .venv/bin/python -m fmpy validate "$f"
done
.venv/bin/python -m pytest tests -q
