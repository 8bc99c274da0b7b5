"""bench held_out: the detectors it scores are named, and a bad name is a usage error."""

import argparse

import pytest

from placard_discovery.benchmark import available, _load


def test_held_out_bench_names_its_detectors():
    from placard_discovery.cli import UsageError
    bench = _load(available()["held_out"])
    args = argparse.Namespace(weights=["T3=results/t2.pt,results/v3.pt", "shipped=models/detector.pt",
                                       "net=models/detector.pt,none"])
    assert bench._named(args) == {"T3": ("results/t2.pt", "results/v3.pt"),
                                  "shipped": ("models/detector.pt", "default"),
                                  "net": ("models/detector.pt", "none")}
    files = bench.models(args)
    assert set(files) == {"detector.pt (T3)", "verifier.pt (T3)", "detector.pt (shipped)",
                          "verifier.pt (shipped)", "detector.pt (net)"}
    assert files["verifier.pt (T3)"].name == "v3.pt" and files["verifier.pt (shipped)"].name == "verifier.pt"
    args.weights = None
    assert list(bench._named(args)) == ["shipped"]
    for bad in ("T2", "=f.pt", "T2="):
        args.weights = [bad]
        with pytest.raises(UsageError):
            bench._named(args)
