"""The paper's experiments 5-1 and 5-2 through cosim-master: definitions, running the master,
metrics and figures. The entry point is scripts/experiment.py."""
