#!/usr/bin/env python3
"""Linearize the plant FMU at an operating point (see scripts/linearization/cli.py or --help).

Run with the project venv: .venv/bin/python scripts/linearize.py --set equations=2
"""

import sys
from pathlib import Path

# The package beside this file.
sys.path.insert(0, str(Path(__file__).resolve().parent))

from linearization.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
