"""The corpus: one test per manifest scene, povrs against POV-Ray 3.7.

The candidate is $POVRS or target/release/povrs (tools/test builds it first). A scene
marked ``expect = "fail"`` must fail: if it passes, the manifest entry is out of date.
"""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from conformance import defaults
from conformance.cache import ReferenceCache
from conformance.evaluate import Suite, Verdict, safe_name
from conformance.manifest import Scene, load_manifest
from conformance.render import PovrayMissing, Renderer, reference_renderer
from conformance.report import ReportSpec, write_report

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


@pytest.mark.parametrize("scene", [_param(s) for s in SCENES])
def test_scene_matches_povray(scene: Scene, references: ReferenceCache) -> None:
    """On a miss, the scene's report (pictures, metrics, command lines) is kept in
    conformance/.cache/report/<scene>/ and the failure names it."""
    candidate = Renderer(tuple(defaults.candidate_argv()), defaults.DEFAULT_TIMEOUT)
    report = defaults.REPORT_DIR / safe_name(scene.name)
    shutil.rmtree(report, ignore_errors=True)
    report.mkdir(parents=True)
    outcome = Suite(references, candidate).evaluate(scene, report, pictures=True)
    if not outcome.met_threshold:
        page = write_report(report, [outcome], ReportSpec(title=f"povrs: {scene.name}"))
        pytest.fail(f"{scene.name}: {outcome.message}\nreport: {page}", pytrace=False)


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
