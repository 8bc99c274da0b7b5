"""Where the trials of ``evaluate`` and ``test-table`` run: local worker processes (the
default) or Ray tasks (``--backend ray [--address A]``).

Both take the same jobs and the same worker function and yield each result as it comes
(unordered); a trial's result depends only on its config and seed, so both give the
same metrics. Ray is an optional dependency (requirements-ray.txt): imported only here
and only for ``ray``.

- ``process``: a ``spawn`` multiprocessing pool of ``jobs`` processes (MuJoCo's GL context
  is per process).
- ``ray``: each job one Ray task of one CPU. Without ``address`` a local Ray of ``jobs``
  CPUs is started for the call and shut down after it; with one (``auto``, or
  ``ray://head:10001``), the running cluster decides how many run at once. Workers get
  ``MUJOCO_GL`` from this process and run at its niceness (a local Ray; start a cluster's
  nodes with ``RAY_worker_niceness=0``); every machine must have the repository set up at
  the same path and the output folder on a shared file system (docs/cli.md).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
from typing import Callable, Iterator, Optional, Sequence

BACKENDS = ("process", "ray")


def map_unordered(fn: Callable, jobs: Sequence, workers: int, backend: str = "process",
                  address: Optional[str] = None) -> Iterator:
    """``fn(job)`` of every job, yielded as each ends."""
    if backend == "process":
        with mp.get_context("spawn").Pool(processes=max(1, workers)) as pool:
            yield from pool.imap_unordered(fn, list(jobs))
    elif backend == "ray":
        yield from _ray_map(fn, list(jobs), workers, address)
    else:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")


def _call(fn: Callable, job, argv):
    """A Ray task: fn(job) (ray.remote takes Python functions only, not builtins), with the
    driver's command line as sys.argv (a trial's provenance names the command)."""
    sys.argv = list(argv)
    return fn(job)


def _ray_map(fn: Callable, jobs: list, workers: int, address: Optional[str]) -> Iterator:
    try:
        import ray
    except ImportError:
        raise RuntimeError("--backend ray needs Ray: pip install -r requirements-ray.txt") from None
    env = {k: os.environ[k] for k in ("MUJOCO_GL", "PLACARD_DISCOVERY_BENCH") if k in os.environ}
    started = not ray.is_initialized()
    if started:
        kwargs = dict(include_dashboard=False, log_to_driver=False, runtime_env={"env_vars": env})
        if address:
            ray.init(address=address, **kwargs)
        else:
            # Ray starts its workers at niceness 15 (its default worker_niceness): beside any
            # other job they would get a fraction of a core. A trial runs at ours, as the
            # process pool's do.
            os.environ.setdefault("RAY_worker_niceness", "0")
            ray.init(num_cpus=max(1, workers), **kwargs)
    try:
        task = ray.remote(num_cpus=1)(_call)
        pending = [task.remote(fn, j, sys.argv) for j in jobs]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        if started:
            ray.shutdown()
