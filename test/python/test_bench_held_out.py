"""bench held_out: the detectors it scores are named, and a bad name is a usage error."""

import argparse

import pytest

from placard_discovery.benchmark import available, _load


def test_held_out_bench_names_its_detectors():
    import argparse
    from placard_discovery.cli import UsageError
    bench = _load(available()["held_out"])
    args = argparse.Namespace(weights=["T2=results/t2.pt", "shipped=models/detector.pt"])
    assert bench._named(args) == {"T2": "results/t2.pt", "shipped": "models/detector.pt"}
    assert set(bench.models(args)) == {"detector.pt (T2)", "detector.pt (shipped)", "verifier.pt"}
    args.weights = None
    assert list(bench._named(args)) == ["shipped"]
    for bad in ("T2", "=f.pt", "T2="):
        args.weights = [bad]
        with pytest.raises(UsageError):
            bench._named(args)
