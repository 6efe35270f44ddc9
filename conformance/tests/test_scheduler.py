"""``run --scheduler ADDRESS`` on a separately started Dask scheduler with one worker
gives the same results as the default LocalCluster run.

The scheduler and the worker are real processes on 127.0.0.1, each in its own session so
that teardown can end them and anything they started; every wait is bounded.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import psutil
import pytest

from conformance import defaults
from conformance.metrics import save_rgb
from conformance.tests.conftest import TINY_SCENE
from conformance.tests.fakes import fake_renderer, pattern_image

START_TIMEOUT = 90.0
RUN_TIMEOUT = 300.0


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def start(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    env = {**os.environ, "PYTHONPATH": str(defaults.REPO_ROOT)}
    with log.open("wb") as out:
        return subprocess.Popen(
            [sys.executable, "-m", *args],
            cwd=defaults.REPO_ROOT,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )


def stop(proc: subprocess.Popen[bytes]) -> None:
    """End the process group, politely first; every wait is bounded."""
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGTERM)
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=10)
    # Whatever is left of the group (the worker's nanny and its child) goes for good.
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)


def wait_for_worker(address: str, logs: list[Path]) -> None:
    from dask.distributed import Client

    deadline = time.monotonic() + START_TIMEOUT
    while True:
        try:
            with Client(address, timeout="5s") as client:
                client.wait_for_workers(1, timeout=max(1.0, deadline - time.monotonic()))
                return
        except (OSError, TimeoutError) as err:
            if time.monotonic() > deadline:
                text = "\n".join(p.read_text(errors="replace")[-2000:] for p in logs)
                pytest.fail(f"Dask cluster did not come up: {err}\n{text}", pytrace=False)
            time.sleep(1.0)


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[str]:
    address = f"tcp://127.0.0.1:{free_port()}"
    logs = [tmp_path / "scheduler.log", tmp_path / "worker.log"]
    port = address.rsplit(":", 1)[1]
    scheduler = start(
        ["distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", port, "--no-dashboard"],
        logs[0],
    )
    procs = [scheduler]
    try:
        worker = start(
            [
                "distributed.cli.dask_worker",
                address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--no-dashboard",
                "--host",
                "127.0.0.1",
            ],
            logs[1],
        )
        procs.append(worker)
        wait_for_worker(address, logs)
        yield address
    finally:
        # The worker's nanny starts the real worker as a child: end those too.
        family = [c for p in procs for c in _descendants(p.pid)]
        for proc in reversed(procs):
            stop(proc)
    assert all(p.poll() is not None for p in procs), "a Dask process outlived the test"
    _, alive = psutil.wait_procs(family, timeout=10)
    assert not alive, f"Dask processes outlived the test: {alive}"


def _descendants(pid: int) -> list[psutil.Process]:
    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def run_cli(tmp_path: Path, label: str, *extra: str) -> dict[str, object]:
    """``python -m conformance run`` in a subprocess (so a hang cannot hang pytest)."""
    report = tmp_path / label
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "conformance",
            "run",
            *common_args(tmp_path),
            "--report",
            str(report),
            *extra,
        ],
        cwd=defaults.REPO_ROOT,
        env={**os.environ, "PATH": str(tmp_path / "bin")},
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT,
        check=False,
    )
    assert proc.returncode == 1, proc.stdout + proc.stderr  # one scene fails on purpose
    return json.loads((report / "report.json").read_text())


def common_args(tmp_path: Path) -> list[str]:
    return [
        "--manifest",
        str(tmp_path / "corpus" / "manifest.toml"),
        "--cache",
        str(tmp_path / "cache"),
        "--candidate",
        str(tmp_path / "cand" / "povrs"),
    ]


def make_corpus(tmp_path: Path) -> None:
    """Three scenes; the candidate draws a shifted picture, so all fail the same way."""
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    entries = []
    for name in ("one", "two", "three"):
        (corpus / f"{name}.pov").write_text(TINY_SCENE)
        entries.append(f'[scenes.{name}]\npath = "{name}.pov"\nsize = "64x48"\n')
    (corpus / "manifest.toml").write_text("\n".join(entries))
    picture, shifted = tmp_path / "picture.png", tmp_path / "shifted.png"
    save_rgb(picture, pattern_image())
    save_rgb(shifted, pattern_image()[:, ::-1].copy())
    fake_renderer(tmp_path / "bin", "povray", picture)
    fake_renderer(tmp_path / "cand", "povrs", shifted)


def scores(report: dict[str, object]) -> list[tuple[object, ...]]:
    scenes = report["scenes"]
    assert isinstance(scenes, list)
    return [(s["name"], s["verdict"], s["metrics"], s["bucket"]) for s in scenes]


def test_existing_scheduler_gives_the_same_results(tmp_path: Path, cluster: str) -> None:
    make_corpus(tmp_path)
    local = run_cli(tmp_path, "local", "--jobs", "2")
    remote = run_cli(tmp_path, "remote", "--scheduler", cluster)
    assert scores(remote) == scores(local)
    assert [s[1] for s in scores(local)] == ["FAIL"] * 3
    assert remote["settings"]["parallelism"] == cluster  # type: ignore[index]
