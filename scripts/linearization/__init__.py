"""The linearization command, scripts/linearize.py (package beside it: cli, analysis, fmu)."""
