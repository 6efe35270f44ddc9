"""``python -m conformance corpus``: buckets, the sandbox and the scoreboard, with fake
renderers; plus a smoke test on a few of POV-Ray's own sample scenes."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from conformance import corpus, defaults
from conformance.cli import main
from conformance.evaluate import Outcome, Verdict
from conformance.manifest import Scene
from conformance.metrics import Metrics, save_rgb
from conformance.render import RenderResult, Status
from conformance.tests.conftest import TINY_SCENE
from conformance.tests.fakes import fake_renderer, pattern_image

SAMPLES = Path("/usr/share/doc/povray/examples")
# Small, quick sample scenes for the smoke test (read from the povray-examples package).
SMOKE_SCENES = ("objects/polygon.pov", "objects/torus1.pov", "objectmods/no_reflection.pov")


def outcome(cand: RenderResult | None, ssim: float | None = None, **kw: object) -> Outcome:
    metrics = None if ssim is None else Metrics(ssim, ssim, 0.0, 0.0, 0.0)
    verdict = kw.pop("verdict", Verdict.FAIL)
    scene = Scene("s", Path("s.pov"))
    return Outcome(scene, verdict, False, "", metrics, RenderResult(Status.OK), cand)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("made", "expected"),
    [
        (outcome(None, verdict=Verdict.REFERR), corpus.REFERENCE_FAILED),
        (outcome(RenderResult(Status.FAILED, "exit status 1")), corpus.PARSE_ERROR),
        (outcome(RenderResult(Status.CRASH, "SIGSEGV")), corpus.CRASHED),
        (outcome(RenderResult(Status.TIMEOUT)), corpus.CRASHED),
        (
            outcome(RenderResult(Status.OK, warnings=("'blob' is not supported yet",)), 1.0),
            corpus.UNSUPPORTED,
        ),
        (outcome(RenderResult(Status.OK, warnings=("Divide by zero.",)), 0.995), corpus.SSIM_99),
        (outcome(RenderResult(Status.OK), 0.97), corpus.SSIM_95),
        (outcome(RenderResult(Status.OK), 0.5), corpus.BELOW),
        (outcome(RenderResult(Status.OK)), corpus.BELOW),
    ],
)
def test_every_outcome_has_one_bucket(made: Outcome, expected: str) -> None:
    assert corpus.bucket(made) == expected


def make_tree(tmp_path: Path) -> Path:
    root = tmp_path / "samples"
    for name in ("a/one", "a/two", "b/three"):
        path = root / f"{name}.pov"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(TINY_SCENE)
    return root


def corpus_main(tmp_path: Path, root: Path, povray: Path, candidate: Path) -> int:
    manifest = tmp_path / "manifest.toml"
    manifest.write_text("[scenes]\n")
    return main(
        [
            "corpus",
            str(root),
            "--manifest",
            str(defaults.MANIFEST),
            "--cache",
            str(tmp_path / "cache"),
            "--report",
            str(tmp_path / "board"),
            "--candidate",
            str(candidate),
            "--size",
            "64x48",
            "--jobs",
            "2",
        ]
    )


def test_corpus_writes_the_scoreboard_and_leaves_the_tree_alone(
    tmp_path: Path,
    picture: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    root = make_tree(tmp_path)
    povray = fake_renderer(tmp_path / "bin", "povray", f"scribble:{picture}")
    monkeypatch.setenv("PATH", str(povray.parent))
    other = tmp_path / "other.png"
    save_rgb(other, np.roll(pattern_image(), 5, axis=1))
    candidate = fake_renderer(tmp_path / "cand", "povrs", f"unsupported:{other}")
    assert corpus_main(tmp_path, root, povray, candidate) == 0  # no manifest scene in it
    out = capsys.readouterr().out
    assert "    3  rendered with unsupported-feature warnings" in out
    assert not list(root.rglob("scribble.txt")), "a scene wrote into the source tree"
    board = tmp_path / "board"
    data = json.loads((board / "report.json").read_text())
    assert [s["name"] for s in data["scenes"]] == ["a/one", "a/two", "b/three"]
    assert {s["bucket"] for s in data["scenes"]} == {corpus.UNSUPPORTED}
    assert data["summary"]["folders"]["a"][corpus.UNSUPPORTED] == 2
    assert data["scenes"][0]["unsupported"] == [
        "The 'blob' object is not supported yet; it is left out."
    ]
    markdown = (board / "summary.md").read_text()
    assert f"| {corpus.UNSUPPORTED} | 3 |" in markdown
    assert "| b | 0 | 0 | 0 | 1 | 0 | 0 | 0 |" in markdown
    assert (board / "index.html").is_file()
    assert "+K0" in data["scenes"][0]["commands"]["reference"]


@pytest.mark.skipif(not SAMPLES.is_dir(), reason="povray-examples is not installed")
def test_corpus_smoke_on_sample_scenes(tmp_path: Path) -> None:
    """Real POV-Ray and the real candidate on a few sample scenes: the command completes
    and every scene lands in a bucket (the scores themselves are povrs's business)."""
    root = tmp_path / "samples"
    for name in SMOKE_SCENES:
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(SAMPLES / name, root / name)
    code = main(
        [
            "corpus",
            str(root),
            "--report",
            str(tmp_path / "board"),
            "--size",
            "80x60",
            "--jobs",
            "2",
            "--timeout",
            "60",
        ]
    )
    assert code == 0
    data = json.loads((tmp_path / "board" / "report.json").read_text())
    assert len(data["scenes"]) == len(SMOKE_SCENES)
    assert all(s["bucket"] in corpus.BUCKETS for s in data["scenes"])
    assert sum(data["summary"]["counts"].values()) == len(SMOKE_SCENES)
