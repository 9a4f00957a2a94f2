"""The Monte Carlo of `monte_carlo.py` on a Dask cluster: the same rotors, solved in chunks by
the cluster's worker processes, the same numbers as the serial loop.

A `Rotor` pickles (its validated rotor file travels and is validated again on the worker), so
Dask ships the rotors themselves; each task solves one chunk with `rotormodal.modes_many`
(which uses the worker's cores), and the chunks come back in order. On one machine a
`LocalCluster` of processes; on a real cluster, give `main` a `Client` connected to its
scheduler (`Client("tcp://scheduler:8786")`) instead — nothing else changes.

    python python/examples/monte_carlo_dask.py [N] [WORKERS]   # default 2000 models, 2 workers
"""

import sys
from typing import List, Optional

import numpy as np

import rotormodal
from monte_carlo import models, summary


def on_cluster(client: "object", rotors: List[rotormodal.Rotor], chunks: int) -> np.ndarray:
    """The frequencies of `rotors` (rotors × 5) solved by the client's workers in `chunks` tasks."""
    parts = [list(c) for c in np.array_split(np.array(rotors, dtype=object), chunks)]
    # The task is the package's own function (importable on every worker): nothing of this
    # script needs to travel but the rotors.
    futures = client.map(rotormodal.modes_many, parts, count=5, pure=False)  # type: ignore[attr-defined]
    return np.vstack(client.gather(futures))  # type: ignore[attr-defined]


def main(n: int = 2000, workers: int = 2, client: Optional[object] = None) -> np.ndarray:
    from dask.distributed import Client, LocalCluster

    fit, rotors = models(n)
    if client is None:
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True) as cluster, Client(cluster) as c:
            f = on_cluster(c, rotors, 4 * workers)
    else:
        f = on_cluster(client, rotors, 32)
    summary(fit, f)
    return f


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2000, int(sys.argv[2]) if len(sys.argv) > 2 else 2)
