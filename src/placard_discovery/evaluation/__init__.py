"""Evaluation: the paper's metrics, trials, reports and plots."""
