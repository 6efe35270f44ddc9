"""``python -m conformance run`` end to end, with fake renderers on PATH."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conformance.cli import main
from conformance.tests.conftest import TINY_SCENE
from conformance.tests.fakes import fake_renderer

MANIFEST = """
[scenes.tiny]
path = "tiny.pov"
size = "64x48"
ssim = 0.99
description = "a red ball"
{extra}
"""


def make_corpus(tmp_path: Path, extra: str = "") -> Path:
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    (corpus / "tiny.pov").write_text(TINY_SCENE)
    manifest = corpus / "manifest.toml"
    manifest.write_text(MANIFEST.format(extra=extra))
    return manifest


def run(tmp_path: Path, manifest: Path, candidate: Path, *more: str) -> int:
    return main(
        [
            "run",
            "--manifest",
            str(manifest),
            "--cache",
            str(tmp_path / "cache"),
            "--candidate",
            str(candidate),
            *more,
        ]
    )


@pytest.fixture
def fake_povray(tmp_path: Path, picture: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    fake = fake_renderer(tmp_path / "bin", "povray", picture)
    monkeypatch.setenv("PATH", str(fake.parent))
    return fake


def test_matching_candidate_exits_zero_and_writes_report(
    tmp_path: Path, picture: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    manifest = make_corpus(tmp_path)
    report = tmp_path / "report"
    assert run(tmp_path, manifest, fake_povray, "--report", str(report)) == 0
    out = capsys.readouterr().out
    assert "PASS    tiny ssim 1.0000" in out
    assert "1 passed, 0 failed" in out
    assert {
        "index.html",
        "report.json",
        "summary.md",
        "summary.tsv",
        "ssim_distribution.png",
        "time_ratio.png",
        "tiny.reference.png",
        "tiny.candidate.png",
        "tiny.difference.png",
        "tiny.ssim.png",
        "tiny.flip.png",
    } <= {p.name for p in report.iterdir()}
    data = json.loads((report / "report.json").read_text())
    (scene,) = data["scenes"]
    assert scene["metrics"]["ssim"] == 1.0 and scene["passed"]
    assert set(data["figures"]) == {"ssim_distribution", "time_ratio"}
    assert "+Itiny.pov" in scene["commands"]["candidate"]


def test_crashing_candidate_exits_one(
    tmp_path: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    crash = fake_renderer(tmp_path / "cand", "povrs", "segfault")
    assert run(tmp_path, make_corpus(tmp_path), crash) == 1
    out = capsys.readouterr().out
    assert "CRASH   tiny povrs crashed (SIGSEGV)" in out
    assert "Traceback" not in out


def test_only_manifest_scenes_decide_the_exit_status(
    tmp_path: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "loose"
    folder.mkdir()
    (folder / "ball.pov").write_text(TINY_SCENE)
    crash = fake_renderer(tmp_path / "cand", "povrs", "segfault")
    assert run(tmp_path, make_corpus(tmp_path), crash, "--size", "64x48", str(folder)) == 0
    assert "CRASH   loose/ball" in capsys.readouterr().out


def test_expected_failure_exits_zero(
    tmp_path: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    manifest = make_corpus(tmp_path, 'expect = "fail"\nreason = "a known gap"')
    crash = fake_renderer(tmp_path / "cand", "povrs", "segfault")
    assert run(tmp_path, manifest, crash) == 0
    assert "XFAIL" in capsys.readouterr().out


def test_loose_pov_files_are_scored_in_parallel(
    tmp_path: Path, picture: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "loose"
    folder.mkdir()
    for name in ("ball", "cube"):
        (folder / f"{name}.pov").write_text(TINY_SCENE)
    manifest = make_corpus(tmp_path)
    args = ("--size", "64x48", "--jobs", "2", str(folder))
    assert run(tmp_path, manifest, fake_povray, *args) == 0
    out = capsys.readouterr().out
    assert "PASS    loose/ball" in out and "PASS    loose/cube" in out
    assert "2 passed, 0 failed" in out


def test_missing_povray_gives_install_hint(
    tmp_path: Path,
    picture: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))
    assert run(tmp_path, make_corpus(tmp_path), picture) == 2
    assert "apt-get install povray povray-includes" in capsys.readouterr().err


def test_unknown_scene_is_a_usage_error(
    tmp_path: Path, fake_povray: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(tmp_path, make_corpus(tmp_path), fake_povray, "no-such-scene") == 2
    assert "not a manifest scene name" in capsys.readouterr().err


def test_unreachable_scheduler_is_a_clear_error(
    tmp_path: Path,
    fake_povray: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import socket

    from conformance import parallel

    monkeypatch.setattr(parallel, "CONNECT_TIMEOUT", "2s")
    with socket.socket() as sock:  # a port that nothing listens on
        sock.bind(("127.0.0.1", 0))
        address = f"tcp://127.0.0.1:{sock.getsockname()[1]}"
    code = run(tmp_path, make_corpus(tmp_path), fake_povray, "--scheduler", address)
    assert code == 2
    assert f"cannot run on {address}" in capsys.readouterr().err
