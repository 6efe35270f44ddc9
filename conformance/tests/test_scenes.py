"""The corpus: one test per manifest scene, povrs against POV-Ray 3.7.

The candidate is $POVRS or target/release/povrs (tools/test builds it first). A scene
marked ``expect = "fail"`` must fail: if it passes, the manifest entry is out of date.
"""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from conformance import defaults
from conformance.cache import ReferenceCache
from conformance.evaluate import Suite, Verdict, safe_name
from conformance.manifest import Scene, load_manifest
from conformance.metrics import save_rgb
from conformance.render import PovrayMissing, Renderer, reference_renderer
from conformance.report import ReportSpec, write_report
from conformance.tests.conftest import fake_suite
from conformance.tests.fakes import pattern_image

SCENES = load_manifest(defaults.MANIFEST)


def _param(scene: Scene) -> Any:  # pytest.param's ParameterSet is not public
    marks = [pytest.mark.xfail(strict=True, reason=scene.reason)] if scene.expect_fail else []
    return pytest.param(scene, id=scene.name, marks=marks)


@pytest.fixture(scope="session")
def references() -> ReferenceCache:
    try:
        povray, version = reference_renderer(defaults.DEFAULT_TIMEOUT)
    except PovrayMissing as err:
        pytest.fail(str(err), pytrace=False)
    return ReferenceCache(defaults.CACHE_DIR, povray, version)


def miss(suite: Suite, scene: Scene, report_root: Path) -> str | None:
    """None when ``scene`` reaches its thresholds; else the failure message: the
    metrics and the path of the scene's report, kept in ``report_root/<scene>/``."""
    report = report_root / safe_name(scene.name)
    shutil.rmtree(report, ignore_errors=True)
    report.mkdir(parents=True)
    outcome = suite.evaluate(scene, report, pictures=True)
    if outcome.met_threshold:
        return None
    page = write_report(report, [outcome], ReportSpec(title=f"povrs: {scene.name}"))
    return f"{scene.name}: {outcome.message}\nreport: {page}"


@pytest.mark.parametrize("scene", [_param(s) for s in SCENES])
def test_scene_matches_povray(scene: Scene, references: ReferenceCache) -> None:
    candidate = Renderer(tuple(defaults.candidate_argv()), defaults.DEFAULT_TIMEOUT)
    message = miss(Suite(references, candidate), scene, defaults.REPORT_DIR)
    if message is not None:
        pytest.fail(message, pytrace=False)


def test_a_miss_names_the_metrics_and_the_report(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    other = tmp_path / "other.png"
    save_rgb(other, np.roll(pattern_image(), 4, axis=1))
    message = miss(fake_suite(tmp_path, picture, other), tiny_scene, tmp_path / "reports")
    assert message is not None
    page = tmp_path / "reports" / "tiny" / "index.html"
    assert "tiny: ssim 0." in message and "worst8x8" in message
    assert message.endswith(f"report: {page}") and page.is_file()
    assert miss(fake_suite(tmp_path / "same", picture, picture), tiny_scene, tmp_path) is None


def test_manifest_is_not_empty() -> None:
    assert SCENES, f"{defaults.MANIFEST} lists no scenes"


def test_povray_against_itself_scores_one(references: ReferenceCache, tmp_path: Path) -> None:
    """The whole pipeline with real POV-Ray on both sides: anything below 1 means the
    harness, not the renderer, is wrong."""
    scene = replace(SCENES[0], size=(80, 60))
    itself = Renderer(references.renderer.argv, references.renderer.timeout)
    outcome = Suite(references, itself).evaluate(scene, tmp_path)
    assert outcome.verdict is Verdict.PASS, outcome.message
    assert outcome.metrics is not None and outcome.metrics.ssim == 1.0


def test_known_gaps_become_strict_xfails() -> None:
    gap = replace(SCENES[0], expect_fail=True, reason="not yet")
    (mark,) = _param(gap).marks
    assert mark.name == "xfail"
    assert mark.kwargs == {"strict": True, "reason": "not yet"}
    assert not _param(SCENES[0]).marks
