"""Verdicts for one scene, with fake renderers standing in for POV-Ray and povrs."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from conformance.evaluate import Verdict
from conformance.manifest import Scene
from conformance.metrics import save_rgb
from conformance.tests.conftest import fake_suite
from conformance.tests.fakes import pattern_image


def test_matching_candidate_passes(tmp_path: Path, tiny_scene: Scene, picture: Path) -> None:
    outcome = fake_suite(tmp_path, picture, picture).evaluate(tiny_scene, tmp_path)
    assert outcome.verdict is Verdict.PASS
    assert outcome.met_threshold
    assert outcome.metrics is not None and outcome.metrics.ssim == 1.0


def test_different_candidate_fails_with_metrics_in_message(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    other = tmp_path / "other.png"
    save_rgb(other, np.roll(pattern_image(), 3, axis=0))
    outcome = fake_suite(tmp_path, picture, other).evaluate(tiny_scene, tmp_path)
    assert outcome.verdict is Verdict.FAIL
    assert "ssim 0." in outcome.message and "threshold ssim 0.99" in outcome.message


def test_local_damage_fails_on_the_worst_block_alone(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    damaged = pattern_image()
    damaged[16:24, 16:24] = 1.0 - damaged[16:24, 16:24]
    other = tmp_path / "damaged.png"
    save_rgb(other, damaged)
    lenient = replace(tiny_scene, ssim=0.9)
    outcome = fake_suite(tmp_path, picture, other).evaluate(lenient, tmp_path)
    assert outcome.metrics is not None and outcome.metrics.ssim >= 0.9
    assert outcome.verdict is Verdict.FAIL and "worst8x8 0.9" in outcome.message


def test_pictures_of_the_pair_are_written(tmp_path: Path, tiny_scene: Scene, picture: Path) -> None:
    report = tmp_path / "report"
    report.mkdir()
    outcome = fake_suite(tmp_path, picture, picture).evaluate(tiny_scene, report, pictures=True)
    assert set(outcome.images) == {"reference", "candidate", "difference", "ssim", "flip"}
    assert all((report / name).is_file() for name in outcome.images.values())
    assert outcome.commands[1].startswith(f"cd {tiny_scene.path.parent} && ")


def test_crashing_candidate_is_reported_as_crash(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    outcome = fake_suite(tmp_path, picture, "segfault").evaluate(tiny_scene, tmp_path)
    assert outcome.verdict is Verdict.CRASH
    assert "povrs crashed (SIGSEGV)" in outcome.message
    panic = fake_suite(tmp_path / "p", picture, "panic").evaluate(tiny_scene, tmp_path)
    assert panic.verdict is Verdict.CRASH and "panicked" in panic.message


def test_wrong_size_candidate_is_an_error(tmp_path: Path, tiny_scene: Scene, picture: Path) -> None:
    small = tmp_path / "small.png"
    save_rgb(small, pattern_image(32, 24))
    outcome = fake_suite(tmp_path, picture, small).evaluate(tiny_scene, tmp_path)
    assert outcome.verdict is Verdict.ERROR and "sizes differ" in outcome.message


def test_failing_reference_is_its_own_verdict(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    outcome = fake_suite(tmp_path, "exit3", picture).evaluate(tiny_scene, tmp_path)
    assert outcome.verdict is Verdict.REFERR and outcome.verdict.is_failure


def test_expected_failure_turns_fail_into_xfail_and_pass_into_xpass(
    tmp_path: Path, tiny_scene: Scene, picture: Path
) -> None:
    known_gap = replace(tiny_scene, expect_fail=True, reason="not implemented yet")
    crash = fake_suite(tmp_path, picture, "segfault").evaluate(known_gap, tmp_path)
    assert crash.verdict is Verdict.XFAIL and not crash.verdict.is_failure
    assert "not implemented yet" in crash.message
    match = fake_suite(tmp_path / "m", picture, picture).evaluate(known_gap, tmp_path)
    assert match.verdict is Verdict.XPASS and match.verdict.is_failure
