"""evaluation.backends: local processes and Ray tasks give the same results."""

import math

import pytest

from placard_discovery.evaluation.backends import map_unordered


def test_processes_and_ray_return_every_result():
    jobs = [3, 5, 7, 9]
    want = sorted(math.factorial(j) for j in jobs)
    assert sorted(map_unordered(math.factorial, jobs, 2)) == want
    pytest.importorskip("ray")      # tools/setup.sh installs requirements-ray.txt
    assert sorted(map_unordered(math.factorial, jobs, 2, backend="ray")) == want


def test_an_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="backend"):
        list(map_unordered(math.factorial, [1], 1, backend="dask"))
