"""One executor interface for sweeps, multi-starts and Monte Carlo batches.

An executor maps a picklable function over argument tuples and returns the results
**in input order**, so results are identical whichever executor ran them:

* ``local``: in this process, one task after another (the default);
* ``processes[:N]``: a pool of N local worker processes (default: the CPU count);
* ``dask-local[:N]``: a Dask ``LocalCluster`` of N single-threaded worker processes
  started on loopback for this run (the workers keep glibc's own heap trimming: see
  :class:`DaskExecutor`);
* ``dask://HOST:PORT``: an existing Dask scheduler (``dask scheduler`` on a head node,
  ``dask worker tcp://HOST:PORT`` on every machine that joins; the workers need hsarm
  installed).

Executors are context managers; ``map`` has the signature of the builtin ``map``
(``fn, *iterables``) but returns a list, so it can be passed wherever the design
solvers accept ``map_fn``.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from hsarm_core.errors import StudyConfigError

__all__ = ["DaskExecutor", "Executor", "LocalExecutor", "ProcessExecutor", "make_executor"]


class Executor:
    """Base class: ``imap`` yields results in input order as they are ready; ``map`` lists them."""

    name = "executor"

    def imap(self, fn: Callable[..., Any], *iterables: Iterable[Any]) -> Iterator[Any]:
        raise NotImplementedError

    def map(self, fn: Callable[..., Any], *iterables: Iterable[Any]) -> list[Any]:
        return list(self.imap(fn, *iterables))

    def close(self) -> None:
        """Release workers (no-op for the local executor)."""

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def describe(self) -> str:
        return self.name


class LocalExecutor(Executor):
    """Run every task in this process, in order."""

    name = "local"

    def imap(self, fn: Callable[..., Any], *iterables: Iterable[Any]) -> Iterator[Any]:
        return (fn(*args) for args in zip(*iterables))


class ProcessExecutor(Executor):
    """A pool of local worker processes (``concurrent.futures``)."""

    def __init__(self, workers: int | None = None):
        self.workers = workers or os.cpu_count() or 1
        self.name = f"processes:{self.workers}"
        self._pool: ProcessPoolExecutor | None = None

    def _get_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(max_workers=self.workers)
        return self._pool

    def imap(self, fn: Callable[..., Any], *iterables: Iterable[Any]) -> Iterator[Any]:
        args = list(zip(*iterables))
        if not args:
            return iter(())
        return self._get_pool().map(fn, *zip(*args))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


#: The Dask setting that :class:`DaskExecutor`'s local workers leave at glibc's default.
_TRIM_KEY = "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_"


class DaskExecutor(Executor):
    """Tasks on a Dask cluster: a LocalCluster started here, or a scheduler address.

    A local cluster's workers are spawned without distributed's default
    ``MALLOC_TRIM_THRESHOLD_=65536`` (its nanny's ``pre-spawn-environ``), unless the
    variable is set in this process's environment: with it glibc hands freed heap back
    to the system after every large array, and the co-design engine (many short-lived
    arrays of the 1 ms traces) ran ~1.7x the CPU time of the same tasks in a process
    pool (``benchmarks/codesign.py --sweep``). Workers started by ``dask worker`` for a
    ``dask://`` scheduler take the variable from their shell (which overrides
    distributed's default): ``MALLOC_TRIM_THRESHOLD_=134217728 dask worker ...`` (or
    ``dask worker --no-nanny``) for the same speed.
    """

    def __init__(self, address: str | None = None, workers: int = 2, connect_timeout: str = "10s"):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError as exc:  # pragma: no cover - depends on the install
            raise StudyConfigError(
                "executor: Dask is not installed; pip install 'hsarm[dist]' (dask[distributed])"
            ) from exc
        self._cluster = None
        if address is None:
            import dask

            # None drops the variable from what the nanny sets (the user's own wins)
            with dask.config.set({_TRIM_KEY: os.environ.get("MALLOC_TRIM_THRESHOLD_")}):
                self._cluster = LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    host="127.0.0.1",
                    dashboard_address=None,
                    silence_logs=40,
                )
            self._client = Client(self._cluster)
            self.name = f"dask-local:{workers}"
        else:
            try:
                self._client = Client(address, timeout=connect_timeout)
            except OSError as exc:
                raise StudyConfigError(
                    f"executor: cannot reach the Dask scheduler at {address}: {exc}"
                ) from exc
            self.name = f"dask://{address.removeprefix('tcp://')}"

    def imap(self, fn: Callable[..., Any], *iterables: Iterable[Any]) -> Iterator[Any]:
        args = [list(it) for it in iterables]
        if not args or not args[0]:
            return iter(())
        futures = self._client.map(fn, *args, pure=False)
        return (f.result() for f in futures)

    def close(self) -> None:
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


def make_executor(spec: str | None) -> Executor:
    """Build an executor from its name: ``local``, ``processes[:N]``, ``dask-local[:N]``, ``dask://HOST:PORT``.

    Raises
    ------
    StudyConfigError
        For an unknown name or a bad worker count.
    """
    spec = (spec or "local").strip()
    if spec == "local":
        return LocalExecutor()
    if spec.startswith("dask://"):
        address = spec.removeprefix("dask://")
        if ":" not in address:
            raise StudyConfigError(f"executor: expected dask://HOST:PORT, got {spec!r}")
        return DaskExecutor(f"tcp://{address}")
    for prefix, cls in (("processes", ProcessExecutor), ("dask-local", DaskExecutor)):
        if spec == prefix or spec.startswith(prefix + ":"):
            count = spec.partition(":")[2]
            try:
                n = int(count) if count else (os.cpu_count() or 1)
            except ValueError:
                raise StudyConfigError(
                    f"executor: worker count must be an integer, got {count!r}"
                ) from None
            if n < 1:
                raise StudyConfigError(f"executor: worker count must be >= 1, got {n}")
            return cls(workers=n) if cls is ProcessExecutor else DaskExecutor(workers=n)
    raise StudyConfigError(
        f"executor: unknown executor {spec!r} (choose local, processes[:N], dask-local[:N] or dask://HOST:PORT)"
    )
