"""Scoring one scene: reference from the cache, a fresh candidate render, the metrics,
and the verdict against the scene's threshold and expectation."""

from __future__ import annotations

import enum
import re
from dataclasses import dataclass, replace
from pathlib import Path

from conformance.cache import ReferenceCache
from conformance.defaults import CANDIDATE_HINT, POVRAY_INCLUDE_DIR
from conformance.manifest import Scene
from conformance.metrics import ImageError, Metrics, compare, load_rgb
from conformance.render import Renderer, RenderResult, RenderSettings, Status


class Verdict(enum.Enum):
    PASS = "PASS"
    FAIL = "FAIL"
    XFAIL = "XFAIL"
    XPASS = "XPASS"
    CRASH = "CRASH"
    TIMEOUT = "TIMEOUT"
    ERROR = "ERROR"
    REFERR = "REFERR"

    @property
    def is_failure(self) -> bool:
        return self not in (Verdict.PASS, Verdict.XFAIL)


_CANDIDATE_VERDICT = {Status.CRASH: Verdict.CRASH, Status.TIMEOUT: Verdict.TIMEOUT}


@dataclass(frozen=True)
class Outcome:
    scene: Scene
    verdict: Verdict
    met_threshold: bool
    message: str
    metrics: Metrics | None = None
    reference: RenderResult | None = None
    candidate: RenderResult | None = None
    reference_image: Path | None = None
    candidate_image: Path | None = None


@dataclass(frozen=True)
class Suite:
    """What every scene is scored with: the reference cache, the candidate, the switches."""

    references: ReferenceCache
    candidate: Renderer
    size: tuple[int, int] | None = None
    aa_threshold: float | None = None
    library_paths: tuple[Path, ...] = (POVRAY_INCLUDE_DIR,)

    def settings_for(self, scene: Scene) -> RenderSettings:
        width, height = self.size or scene.size
        return RenderSettings(width, height, self.aa_threshold, self.library_paths)

    def evaluate(self, scene: Scene, work_dir: Path) -> Outcome:
        """Render ``scene`` with both renderers (candidate image into ``work_dir``)."""
        settings = self.settings_for(scene)
        ref_image, ref = self.references.get(scene.path, settings)
        if not ref.ok:
            message = ref.describe("POV-Ray (reference)")
            return Outcome(scene, Verdict.REFERR, False, message, reference=ref)
        cand_image = work_dir / f"{safe_name(scene.name)}.candidate.png"
        cand = self.candidate.render(scene.path, cand_image, settings)
        base = Outcome(scene, Verdict.ERROR, False, "", None, ref, cand, ref_image)
        if not cand.ok:
            verdict = _CANDIDATE_VERDICT.get(cand.status, Verdict.ERROR)
            message = cand.describe(self.candidate.name)
            if cand.status is Status.MISSING:
                message += f"; {CANDIDATE_HINT}"
            return _expected(replace(base, verdict=verdict, message=message))
        base = replace(base, candidate_image=cand_image)
        try:
            metrics = compare(load_rgb(ref_image), load_rgb(cand_image))
        except (ImageError, ValueError) as err:
            return _expected(replace(base, message=str(err)))
        met = metrics.ssim >= scene.ssim
        return _expected(
            replace(
                base,
                verdict=Verdict.PASS if met else Verdict.FAIL,
                met_threshold=met,
                message=f"{metrics.summary()}  (threshold {scene.ssim:g})",
                metrics=metrics,
            )
        )


def _expected(outcome: Outcome) -> Outcome:
    """Apply the manifest's ``expect = "fail"`` to a raw outcome."""
    scene = outcome.scene
    if not scene.expect_fail:
        return outcome
    verdict = Verdict.XPASS if outcome.met_threshold else Verdict.XFAIL
    message = f"{outcome.message}  [expected to fail: {scene.reason}]"
    return replace(outcome, verdict=verdict, message=message)


def safe_name(name: str) -> str:
    """A file-name-safe form of a scene name."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "scene"
