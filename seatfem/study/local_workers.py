"""Local worker processes for a sweep: a process pool started fresh, one BLAS thread each.

The workers are the parallelism of a study; BLAS or OpenMP threads inside each of them would
only compete for the same cores (and a threaded BLAS on a loaded machine makes small products
many times slower), so workers start with :data:`THREAD_VARIABLES` set to 1.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager

from seatfem.errors import check_range

#: Local worker processes when neither an executor nor a number of workers is given.
DEFAULT_WORKERS = 2
#: Environment variables that keep each worker's BLAS and OpenMP to one thread.
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def default_executor(workers: int = DEFAULT_WORKERS) -> ProcessPoolExecutor:
    """``workers`` local processes, started fresh (``spawn``: no copy of this process's gmsh or
    BLAS state). Submit inside :func:`single_threaded_workers` so that they start with one BLAS
    thread each."""
    check_range("workers", workers, 1)
    return ProcessPoolExecutor(max_workers=int(workers),
                               mp_context=multiprocessing.get_context("spawn"))


@contextmanager
def single_threaded_workers():
    """Set :data:`THREAD_VARIABLES` to 1 (where unset) while the block runs, so that worker
    processes started in it inherit them; restored afterwards."""
    unset = [name for name in THREAD_VARIABLES if name not in os.environ]
    os.environ.update({name: "1" for name in unset})
    try:
        yield
    finally:
        for name in unset:
            os.environ.pop(name, None)


def interrupt_workers(executor: ProcessPoolExecutor) -> None:
    """Send SIGINT to our worker processes, so that each running case writes its rows and stops
    at its last checkpoint (a terminal's Ctrl-C reaches them anyway; a SIGTERM to the study
    does not). The pool keeps its processes in a private mapping; nothing happens without it."""
    for process in list(getattr(executor, "_processes", {}).values()):
        if process.is_alive():
            try:
                os.kill(process.pid, signal.SIGINT)
            except OSError:
                pass
