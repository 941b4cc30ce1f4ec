"""Running a plan's cases on Dask: an embedded LocalCluster by default, or any running cluster.

Cases go out in batches. The first batches hold one case each; from then on a batch holds as
many cases as make the overhead of a batch (a no-op task's round trip, measured at the start,
plus the client's measured time to put a batch on disk) at most 5 % of its compute time (the
measured mean time of a case), but never so many
that fewer than two batches a worker remain: the last batches stay small so that no worker
idles while another finishes a long one. Each finished batch reaches disk (store.py) before
the next result is read.
"""

from __future__ import annotations

import math
import os
import statistics
import sys
import threading
import time
from typing import Any, Callable, Dict, List, Optional, Union

import pandas as pd

from . import design, summary
from .evaluate import ENGINES, run_batch
from .plan import Plan, PlanError, load_plan
from .store import Store, fingerprint, write_atomically
from .table import to_arrow

#: Dask overhead a batch may cost, as a share of the batch's compute time.
OVERHEAD_SHARE = 0.05
MAX_BATCH = 2000
#: The embedded LocalCluster's worker settings (the same as DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False).
WORKER_CONFIG = {"distributed.worker.profile.enabled": False}


class SweepInterrupted(RuntimeError):
    """Ctrl-C: the finished batches are on disk; the same command resumes."""


#: Set by the command line's SIGINT handler: the sweep stops after the batch that finishes
#: next, with that batch on disk. (A KeyboardInterrupt raised at an arbitrary point can be
#: swallowed inside Dask's client; a flag read between batches cannot.)
STOP = threading.Event()


def _noop() -> None:
    return None


def _stderr(message: str) -> None:
    print(f"kingpin-sweep: {message}", file=sys.stderr, flush=True)


class _Batcher:
    """The size of the next batch, from the measured overhead and case times."""

    def __init__(self, fixed: Optional[int], overhead_s: float, workers: int) -> None:
        self.fixed = fixed
        self.round_trip_s = overhead_s
        self.overhead_s = overhead_s
        self.workers = max(1, workers)
        self.case_s: List[float] = []
        self.client_s: List[float] = []

    def observe(self, rows: List[Dict[str, Any]], client_s: float = 0.0) -> None:
        """A finished batch: its cases' times, and the client's time for it (its part on disk)."""
        self.case_s.extend(r["wall_s"] for r in rows)
        self.client_s.append(client_s)
        # The overhead of a batch: the scheduler's round trip and the client's own work.
        self.overhead_s = self.round_trip_s + statistics.median(self.client_s[-50:])

    def next_size(self, remaining: int) -> int:
        if self.fixed is not None:
            return min(self.fixed, remaining)
        if not self.case_s:
            return 1
        mean = statistics.fmean(self.case_s[-200:])
        want = math.ceil(self.overhead_s / (OVERHEAD_SHARE * max(mean, 1e-6)))
        fair = math.ceil(remaining / (2 * self.workers))
        return max(1, min(want, fair, MAX_BATCH, remaining))


def _client(client, scheduler: Optional[str], workers: Optional[int], log):
    """(client, owned): the given client, one on the scheduler's address, or a LocalCluster."""
    if client is not None:
        return client, False
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), True
        except (OSError, TimeoutError) as e:
            raise PlanError(f"--scheduler {scheduler}: no Dask scheduler answers there ({e})") from None
    import dask

    n = workers or os.cpu_count() or 1
    # The workers' statistical profiler takes the GIL every 10 ms to walk the stacks: a case
    # costs measurably more with it (docs/benchmarks.md#sweeps). A cluster of one's own keeps
    # Dask's defaults.
    with dask.config.set(WORKER_CONFIG):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=40)
    log(f"LocalCluster with {n} worker process{'es' if n != 1 else ''}")
    return Client(cluster), True


def _overhead(client) -> float:
    """The median round trip of a no-op task [s]."""
    times = []
    for _ in range(5):
        t = time.perf_counter()
        client.submit(_noop, pure=False).result()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _progress(total: int, enabled: Optional[bool]):
    from tqdm import tqdm

    # disable=None: a bar only when stderr is a terminal.
    disable = None if enabled is None else not enabled
    return tqdm(total=total, unit="case", desc="kingpin-sweep", file=sys.stderr, disable=disable,
                dynamic_ncols=True, smoothing=0.1)


def run(plan: Union[str, "os.PathLike[str]", Dict[str, Any], Plan], client=None, *, output: Optional[str] = None,
        workers: Optional[int] = None, scheduler: Optional[str] = None, engine: str = "native",
        fmu: Optional[str] = None, batch_size: Optional[int] = None, progress: Optional[bool] = None,
        log: Callable[[str], None] = _stderr) -> pd.DataFrame:
    """Runs a plan (a TOML file, its dict or a Plan) and returns its table, one row per case.

    client: a ``distributed.Client`` to run on (default: a LocalCluster of ``workers`` processes,
    one per core, or the cluster at ``scheduler``). output: the Parquet file (default the plan's
    ``output``). engine: ``native`` (the Rust core) or ``fmu`` (time-domain cases through the
    packaged FMU with fmpy; ``fmu`` or the plan's ``fmu`` is its path). batch_size: a fixed
    number of cases a batch (default adaptive). progress: a progress bar on stderr (default:
    when stderr is a terminal).

    The table's ``attrs["summary"]`` is the summary of OUT.summary.csv (min, P10 .. P99, max of
    every result column). Raises PlanError before anything runs for a bad plan,
    SweepInterrupted on Ctrl-C.
    """
    plan = load_plan(plan)
    if engine not in ENGINES:
        raise PlanError(f"--engine: {engine!r} is none of {', '.join(ENGINES)}")
    if fmu is not None:
        plan = _with_fmu(plan, fmu)
    if engine == "fmu":
        _check_fmu(plan)
    if batch_size is not None and (isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1):
        raise PlanError(f"--batch-size: {batch_size!r} is not a number of cases >= 1")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise PlanError(f"--workers: {workers!r} is not a number of workers >= 1")
    cases = design.cases(plan)
    if not cases:
        raise PlanError(f"{plan.path}: the design has no case")
    output = os.path.abspath(output or plan.output)
    store = Store(output, fingerprint(plan, cases, engine), len(cases))
    done = {r["case"]: r for r in store.open()}
    if done:
        log(f"resuming: {len(done)} of {len(cases)} cases are on disk in {store.parts}")
    todo = [c for c in cases if c["case"] not in done]
    lost: Dict[int, str] = {}
    if todo:
        rows, lost = _compute(plan, todo, store, client, scheduler, workers, engine, batch_size, progress, log)
        done.update({r["case"]: r for r in rows})
    all_rows = [done[c["case"]] for c in cases if c["case"] in done]
    for c in cases:
        if c["case"] in lost:
            all_rows.append(_lost_row(plan, c, lost[c["case"]]))
    table = to_arrow(plan, all_rows)
    store.finish(table, keep_parts=bool(lost))
    df = table.to_pandas()
    df.attrs["summary"] = _summaries(plan, df, output, log)
    return df


def _with_fmu(plan: Plan, fmu: str) -> Plan:
    import dataclasses

    return dataclasses.replace(plan, fmu=os.path.abspath(fmu))


def _check_fmu(plan: Plan) -> None:
    if plan.analysis != "time-domain":
        raise PlanError("--engine fmu: the FMU runs time-domain cases; the plan's analysis is spectral")
    if plan.fmu is None:
        raise PlanError("--engine fmu: give the FMU's path (--fmu PATH or [sweep] fmu)")
    if not os.path.isfile(plan.fmu):
        raise PlanError(f"--engine fmu: {plan.fmu}: no such FMU file")
    if any(f.name == "road" and any(r.profile for r in (f.levels or ())) for f in plan.factors):
        raise PlanError("--engine fmu: the FMU's generator runs road classes and PSDs, not profile files")


def _lost_row(plan: Plan, case: Dict[str, Any], why: str) -> Dict[str, Any]:
    from .evaluate import result_columns

    row = dict(case)
    for name in ("road", "mission"):
        if name in case:
            row[name] = case[name].label
    row.update({n: None for n in result_columns(plan)})
    row.update({"error": why, "wall_s": None})
    return row


def _compute(plan, todo, store, client, scheduler, workers, engine, batch_size, progress, log):
    from distributed import as_completed

    client, owned = _client(client, scheduler, workers, log)
    rows: List[Dict[str, Any]] = []
    lost: Dict[int, str] = {}
    bar = _progress(len(todo), progress)
    failed = 0
    try:
        n_workers = sum(client.nthreads().values()) or 1
        overhead = _overhead(client)
        batcher = _Batcher(batch_size, overhead, n_workers)
        pending = list(todo)
        futures = {}
        sizes: List[int] = []
        queue = as_completed()

        def submit() -> None:
            size = batcher.next_size(len(pending))
            batch = pending[:size]
            del pending[:size]
            sizes.append(size)
            f = client.submit(run_batch, plan, batch, engine, pure=False)
            futures[f] = batch
            queue.add(f)

        while pending and len(futures) < 2 * n_workers:
            submit()
        for f in queue:
            batch = futures.pop(f)
            if f.status == "finished":
                t_client = time.perf_counter()
                result = f.result()
                store.write_part(to_arrow(plan, result))
                rows.extend(result)
                batcher.observe(result, time.perf_counter() - t_client)
                failed += sum(r["error"] is not None for r in result)
            else:
                why = f"worker lost: {type(f.exception()).__name__}: {f.exception()}"
                lost.update({c["case"]: why for c in batch})
                failed += len(batch)
            bar.update(len(batch))
            bar.set_postfix(failed=failed, refresh=False)
            if STOP.is_set():
                raise KeyboardInterrupt
            while pending and len(futures) < 2 * n_workers:
                submit()
        bar.close()
        mean = statistics.fmean(batcher.case_s) if batcher.case_s else float("nan")
        log(f"{len(todo)} cases in {len(sizes)} batches of {min(sizes)}..{max(sizes)} on {n_workers} workers; "
            f"overhead {1e3 * batcher.overhead_s:.1f} ms a batch (Dask round trip {1e3 * overhead:.1f} ms), "
            f"a case {1e3 * mean:.1f} ms")
    except KeyboardInterrupt:
        bar.close()
        for f in list(futures):
            f.cancel()
        raise SweepInterrupted(f"interrupted: {len(rows)} new cases are on disk in {store.parts}; "
                               "the same command resumes") from None
    finally:
        if owned:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None:
                cluster.close()
    return rows, lost


def _summaries(plan: Plan, df: pd.DataFrame, output: str, log) -> pd.DataFrame:
    """Writes OUT.summary.csv (and the Sobol files); returns the summary table."""
    failed = int(df["error"].notna().sum())
    log(f"{len(df)} cases, {failed} failed; wrote {output}")
    dist = summary.distribution(plan, df)
    path = summary.side_path(output, ".summary.csv")
    _atomic_csv(dist, path)
    log(f"wrote {path}")
    if plan.design == "sobol":
        indices = summary.sobol_indices(plan, df, log)
        if indices is not None and len(indices):
            csv_path = summary.side_path(output, ".sobol.csv")
            png_path = summary.side_path(output, ".sobol.png")
            _atomic_csv(indices, csv_path)
            summary.sobol_chart(indices, png_path)
            log(f"wrote {csv_path} and {png_path}")
    return dist


def _atomic_csv(df: pd.DataFrame, path: str) -> None:
    write_atomically(path, lambda tmp: df.to_csv(tmp, index=False, float_format="%.17g"))
