"""The Monte Carlo of examples/monte_carlo.py on a Dask LocalCluster of worker processes gives
the serial loop's numbers (issue 31): the rotors travel by pickle and are solved on the
workers by the package's own function."""

import pathlib
import sys

import numpy as np
import pytest

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "examples"))


def test_the_monte_carlo_on_a_dask_cluster_of_processes_equals_the_serial_loop():
    distributed = pytest.importorskip("dask.distributed")
    import monte_carlo
    import monte_carlo_dask

    n = 1000
    _, rotors = monte_carlo.models(n)
    serial = np.array([r.modes(count=5) for r in rotors])
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            workers = client.scheduler_info()["workers"]
            assert len(workers) == 2
            # Processes, not threads: each worker has its own pid, none is this one.
            pids = set(client.run(lambda: __import__("os").getpid()).values())
            assert len(pids) == 2 and __import__("os").getpid() not in pids
            f = monte_carlo_dask.on_cluster(client, rotors, 8)
    assert f.shape == (n, 5)
    assert np.array_equal(f, serial), "bit for bit"
    assert np.array_equal(f, rotormodal.modes_many(rotors, count=5))
