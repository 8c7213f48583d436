# SPDX-License-Identifier: BSD-2-Clause
"""Where the points run: a local process pool, or a Dask cluster (a LocalCluster or a scheduler).

Both hand each point to sweep_point.run_point in a process of its own and return the rows in
the order of the points, so a sweep's CSV does not depend on where or in which order the points
ran, nor on the number of workers.
"""
import concurrent.futures
import multiprocessing
import os

import sweep_point

HERE = os.path.dirname(os.path.abspath(__file__))


class BackendError(Exception):
    """The backend could not start: the message is the whole one-line error."""


_worker_cfg = None


def _init_local(cfg):
    global _worker_cfg
    _worker_cfg = cfg


def _run_local(index, point):
    return sweep_point.run_point(_worker_cfg, index, point)


def run_local(cfg, points, workers, progress):
    rows = [None] * len(points)
    # spawn: a fresh interpreter per worker, as a Dask worker has; fork would copy this process.
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=ctx,
                                                initializer=_init_local, initargs=(cfg,)) as pool:
        futures = {pool.submit(_run_local, i, p): i for i, p in enumerate(points)}
        try:
            for fut in concurrent.futures.as_completed(futures):
                rows[futures[fut]] = fut.result()
                progress(rows[futures[fut]])
        except concurrent.futures.process.BrokenProcessPool:
            # Only an FMU crashing inside the worker does this (the fmpy engine); drumsim runs
            # each point in a process of its own and reports a crash in the point's row.
            raise BackendError("a worker process died (a crash of the FMU under --engine fmpy?): "
                               "rerun with --engine drumsim to find the point")
    return rows


def _dask_client(address, workers, timeout):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise BackendError("--dask needs dask.distributed: install tools/requirements.txt (tools/setup.sh)")
    import logging
    if address == "local":
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        return Client(cluster), cluster
    try:
        client = Client(address, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise BackendError("cannot reach the Dask scheduler %s within %g s: %s" % (address, timeout, first))
    try:
        # A scheduler without workers would hold the points forever.
        client.wait_for_workers(1, timeout=timeout)
    except (TimeoutError, OSError):
        client.close()
        raise BackendError("the Dask scheduler %s has no workers (waited %g s)" % (address, timeout))
    return client, None


def run_dask(cfg, points, address, workers, progress, timeout=10.0, timing=None):
    """timing, when given, receives "start": the seconds to start or reach the cluster."""
    import time
    from distributed import as_completed
    started = time.perf_counter()
    client, cluster = _dask_client(address, workers, timeout)
    if timing is not None:
        timing["start"] = time.perf_counter() - started
    try:
        # The workers import the point's code from these files, so that a cluster needs only
        # numpy and fmpy (and drumsim for that engine), not this repository.
        for name in ("sweep_stats.py", "sweep_point.py"):
            client.upload_file(os.path.join(HERE, name))
        # The configuration (the FMU's bytes among it) goes to every worker once, not per point.
        cfg_future = client.scatter(cfg, broadcast=True)
        futures = client.map(sweep_point.run_point, [cfg_future] * len(points), range(len(points)),
                             points, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        rows = [None] * len(points)
        for fut in as_completed(futures):
            i = index[fut.key]
            try:
                rows[i] = fut.result()
            except Exception as e:  # the worker died (KilledWorker) or lost the point
                rows[i] = dict(points[i], index=i, status="failed", _wall=0.0,
                               reason="Dask: %s: %s" % (type(e).__name__, str(e).splitlines()[0] if str(e) else ""))
            progress(rows[i])
        return rows
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
