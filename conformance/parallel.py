"""Evaluating many scenes at once through Dask distributed.

By default a :class:`~dask.distributed.LocalCluster` of ``jobs`` worker processes with one
thread each runs the scenes on this machine; given a scheduler address, the same tasks go
to an existing Dask cluster instead. Workers of such a cluster must be able to import this
package and see the same file system paths (scenes, cache, report folder), e.g. workers
started on this machine from the repository's root.
"""

from __future__ import annotations

import contextlib
import logging
import sys
import traceback
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

from tqdm import tqdm

from conformance.evaluate import Outcome, Suite, Verdict
from conformance.manifest import Scene

# How long to wait for an existing scheduler to answer before giving up.
CONNECT_TIMEOUT = "20s"


def evaluate_all(
    suite: Suite,
    scenes: Sequence[Scene],
    work_dir: Path,
    *,
    pictures: bool,
    jobs: int,
    scheduler: str | None = None,
    on_done: Callable[[Outcome], str] | None = None,
) -> list[Outcome]:
    """Every scene's outcome, in the order of ``scenes``; ``on_done`` turns each outcome
    into the line printed as soon as that scene is done."""
    from dask.distributed import as_completed

    outcomes: dict[int, Outcome] = {}
    bar = tqdm(total=len(scenes), unit="scene", file=sys.stderr, disable=not sys.stderr.isatty())
    with bar, _client(jobs, scheduler) as client:
        futures = {
            client.submit(suite.evaluate, scene, work_dir, pictures, pure=False): index
            for index, scene in enumerate(scenes)
        }
        for future in as_completed(futures):
            index = futures[future]
            outcomes[index] = _result(future, scenes[index])
            if on_done is not None:
                bar.write(on_done(outcomes[index]), file=sys.stdout)
            bar.update()
    return [outcomes[i] for i in range(len(scenes))]


def _result(future: object, scene: Scene) -> Outcome:
    """The task's outcome; a task that raised (a bug or a lost worker, never a renderer's
    failure, which ``evaluate`` reports itself) becomes an ERROR outcome, not a crash
    of the whole run."""
    try:
        return future.result()  # type: ignore[attr-defined, no-any-return]
    except Exception as err:  # any task failure is reported per scene, the run goes on
        last = traceback.format_exception_only(type(err), err)[-1].strip()
        return Outcome(scene, Verdict.ERROR, False, f"evaluation failed: {last}")


@contextlib.contextmanager
def _client(jobs: int, scheduler: str | None) -> Iterator[object]:
    from dask.distributed import Client, LocalCluster

    if scheduler is not None:
        with Client(scheduler, timeout=CONNECT_TIMEOUT) as client:
            yield client
        return
    cluster = LocalCluster(
        n_workers=max(1, jobs),
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )
    with cluster, Client(cluster) as client:
        yield client
