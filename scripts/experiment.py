#!/usr/bin/env python3
"""Run the paper's experiments 5-1 and 5-2 (see scripts/unicycle_experiment/cli.py or --help).

Run with the project venv: .venv/bin/python scripts/experiment.py --experiment 5-1
"""

import sys
from pathlib import Path

# The package beside this file, and the repository root for the experiments' data package.
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(1, str(Path(__file__).resolve().parent.parent))

from unicycle_experiment.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
