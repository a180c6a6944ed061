#!/usr/bin/env bash
# Monte Carlo robustness study of the controllers over model uncertainty, on Dask:
# builds the FMUs when missing, then runs `python -m study` (options: --help, docs/study.md).
#   scripts/run-study.sh --runs 100 --levels 10,20,30 --out out/study
#   scripts/run-study.sh --scheduler tcp://HOST:8786 ...   an existing cluster
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
for f in UnicyclePlant FeedbackLinearization AdaptiveFuzzy; do
  if [ ! -f "target/fmu/$f.fmu" ]; then
    cargo run --release -p fmu-pack
    break
  fi
done
PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" exec .venv/bin/python -m study "$@"
