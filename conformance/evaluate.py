"""Scoring one scene: reference from the cache, a fresh candidate render, the metrics,
the verdict against the scene's thresholds and expectation, and (for a report) the
pictures that show where the two renders differ."""

from __future__ import annotations

import enum
import re
import shlex
import shutil
from dataclasses import dataclass, field, replace
from pathlib import Path

from conformance.cache import ReferenceCache
from conformance.defaults import CANDIDATE_HINT, POVRAY_INCLUDE_DIR
from conformance.diagnostics import unsupported
from conformance.manifest import Scene
from conformance.metrics import (
    Comparison,
    Image,
    ImageError,
    Metrics,
    compare_full,
    difference_image,
    load_rgb,
    save_rgb,
    ssim_image,
)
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

# The report's pictures of one scene, in the order they are shown.
IMAGE_KINDS = ("reference", "candidate", "difference", "ssim", "flip")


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
    # IMAGE_KINDS → file name in the report folder, for those that exist.
    images: dict[str, str] = field(default_factory=dict)
    # Shell command lines that reproduce the reference and the candidate render.
    commands: tuple[str, str] = ("", "")

    @property
    def counts_for_exit(self) -> bool:
        """Only manifest scenes decide the exit status; loose scenes are informative."""
        return self.scene.in_manifest and self.verdict.is_failure

    @property
    def unsupported_warnings(self) -> tuple[str, ...]:
        return unsupported(self.candidate.warnings) if self.candidate else ()


@dataclass(frozen=True)
class Sandbox:
    """Scratch copies of a scene tree, one per renderer, so that scenes which write files
    change nothing in ``source`` and cannot see each other's output."""

    source: Path
    reference_root: Path
    candidate_root: Path

    def for_reference(self, scene: Path) -> Path:
        return self.reference_root / scene.relative_to(self.source)

    def for_candidate(self, scene: Path) -> Path:
        return self.candidate_root / scene.relative_to(self.source)


@dataclass(frozen=True)
class Suite:
    """What every scene is scored with: the reference cache, the candidate, the switches."""

    references: ReferenceCache
    candidate: Renderer
    size: tuple[int, int] | None = None
    aa_threshold: float | None = None
    library_paths: tuple[Path, ...] = (POVRAY_INCLUDE_DIR,)
    clock: float | None = None
    sandbox: Sandbox | None = None

    def settings_for(self, scene: Scene) -> RenderSettings:
        width, height = self.size or scene.size
        return RenderSettings(
            width, height, self.aa_threshold, self.library_paths, self.clock, scene.switches
        )

    def evaluate(self, scene: Scene, work_dir: Path, pictures: bool = False) -> Outcome:
        """Render ``scene`` with both renderers (candidate image into ``work_dir``); with
        ``pictures``, also leave the report's pictures of the pair in ``work_dir``."""
        settings = self.settings_for(scene)
        ref_scene, cand_scene = self._placed(scene.path)
        stem = safe_name(scene.name)
        cand_image = work_dir / f"{stem}.candidate.png"
        ref_image, ref = self.references.get(ref_scene, settings)
        commands = (
            _shell(self.references.renderer, scene.path, f"/tmp/{stem}.povray.png", settings),
            _shell(self.candidate, scene.path, f"/tmp/{stem}.candidate.png", settings),
        )
        base = Outcome(scene, Verdict.REFERR, False, "", reference=ref, commands=commands)
        if not ref.ok:
            return replace(base, message=ref.describe("POV-Ray (reference)"))
        cand = self.candidate.render(cand_scene, cand_image, settings)
        base = replace(base, verdict=Verdict.ERROR, candidate=cand, reference_image=ref_image)
        if pictures:
            base = _copy_reference(base, work_dir / f"{stem}.reference.png")
        if not cand.ok:
            verdict = _CANDIDATE_VERDICT.get(cand.status, Verdict.ERROR)
            message = cand.describe(self.candidate.name)
            if cand.status is Status.MISSING:
                message += f"; {CANDIDATE_HINT}"
            return _expected(replace(base, verdict=verdict, message=message))
        base = replace(base, candidate_image=cand_image)
        base = replace(base, images={**base.images, "candidate": cand_image.name})
        try:
            reference, candidate = load_rgb(ref_image), load_rgb(cand_image)
            comparison = compare_full(reference, candidate)
        except (ImageError, ValueError) as err:
            return _expected(replace(base, message=str(err)))
        if pictures:
            base = _save_pictures(base, work_dir, stem, reference, candidate, comparison)
        return _expected(_judged(base, comparison.metrics))

    def _placed(self, scene: Path) -> tuple[Path, Path]:
        if self.sandbox is None:
            return scene, scene
        return self.sandbox.for_reference(scene), self.sandbox.for_candidate(scene)


def _judged(base: Outcome, metrics: Metrics) -> Outcome:
    scene = base.scene
    met = metrics.ssim >= scene.ssim and metrics.worst_block_ssim >= scene.worst_block
    return replace(
        base,
        verdict=Verdict.PASS if met else Verdict.FAIL,
        met_threshold=met,
        message=f"{metrics.summary()}  ({scene.threshold_text()})",
        metrics=metrics,
    )


def _shell(renderer: Renderer, scene: Path, output: str, settings: RenderSettings) -> str:
    """A command line that renders ``scene`` again in its own folder."""
    command = renderer.command(scene, Path(output), settings)
    return f"cd {shlex.quote(str(scene.parent))} && {shlex.join(command)}"


def _copy_reference(outcome: Outcome, target: Path) -> Outcome:
    if outcome.reference_image is None:
        return outcome
    shutil.copyfile(outcome.reference_image, target)
    return replace(outcome, images={**outcome.images, "reference": target.name})


def _save_pictures(
    outcome: Outcome,
    work_dir: Path,
    stem: str,
    reference: Image,
    candidate: Image,
    comparison: Comparison,
) -> Outcome:
    pictures = {
        "difference": difference_image(reference, candidate),
        "ssim": ssim_image(comparison.ssim_map),
        "flip": comparison.flip_map,
    }
    names = dict(outcome.images)
    for kind, pixels in pictures.items():
        names[kind] = f"{stem}.{kind}.png"
        save_rgb(work_dir / names[kind], pixels)
    return replace(outcome, images=names)


def _expected(outcome: Outcome) -> Outcome:
    """Apply the manifest's ``expect = "fail"`` to a raw outcome."""
    scene = outcome.scene
    if not scene.expect_fail:
        return outcome
    verdict = Verdict.XPASS if outcome.met_threshold else Verdict.XFAIL
    message = f"{outcome.message}  [expected to fail: {scene.reason}]"
    return replace(outcome, verdict=verdict, message=message)


def safe_name(name: str) -> str:
    """A file-name-safe form of a scene name (folders become ``__``)."""
    name = name.replace("/", "__")
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "scene"
