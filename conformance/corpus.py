"""Scoring a whole folder of sample scenes (``python -m conformance corpus DIR``).

Every ``.pov`` under DIR is rendered from its own folder in a scratch copy of DIR (one
copy per renderer, so scenes that write files change nothing and cannot read each
other's output), with +L to that folder and to POV-Ray's include folder, at clock 0.
Each scene lands in exactly one bucket of :data:`BUCKETS`.
"""

from __future__ import annotations

import shutil
from collections.abc import Sequence
from pathlib import Path

from conformance.evaluate import Outcome, Sandbox, Verdict
from conformance.manifest import ManifestError, Scene
from conformance.render import Status

REFERENCE_FAILED = "POV-Ray failed or timed out"
PARSE_ERROR = "povrs parse error"
CRASHED = "povrs crash or timeout"
UNSUPPORTED = "rendered with unsupported-feature warnings"
SSIM_99 = "SSIM ≥ 0.99"
SSIM_95 = "SSIM ≥ 0.95"
BELOW = "SSIM < 0.95"
BUCKETS = (REFERENCE_FAILED, PARSE_ERROR, CRASHED, UNSUPPORTED, SSIM_99, SSIM_95, BELOW)

_CRASH_STATUSES = (Status.CRASH, Status.TIMEOUT, Status.MISSING)


def bucket(outcome: Outcome) -> str:
    """The one bucket an outcome belongs to (the first of :data:`BUCKETS` that fits)."""
    cand = outcome.candidate
    if outcome.verdict is Verdict.REFERR or cand is None:
        return REFERENCE_FAILED
    if cand.status in _CRASH_STATUSES:
        return CRASHED
    if not cand.ok:
        return PARSE_ERROR
    if outcome.unsupported_warnings:
        return UNSUPPORTED
    ssim = outcome.metrics.ssim if outcome.metrics else 0.0  # no metrics: wrong image size
    if ssim >= 0.99:
        return SSIM_99
    return SSIM_95 if ssim >= 0.95 else BELOW


def corpus_scenes(root: Path, manifest: Sequence[Scene]) -> list[Scene]:
    """Every .pov under ``root``, named by its path below it; a scene that the manifest
    lists keeps its manifest thresholds and expectation."""
    files = sorted(root.rglob("*.pov"))
    if not files:
        raise ManifestError(f"no .pov files under {root}")
    by_path = {s.path: s for s in manifest}
    scenes = []
    for path in files:
        name = str(path.relative_to(root).with_suffix(""))
        scenes.append(by_path.get(path.resolve()) or Scene(name=name, path=path))
    return scenes


def make_sandbox(root: Path, scratch: Path) -> Sandbox:
    """Two fresh copies of ``root`` under ``scratch``, one per renderer."""
    copies = []
    for label in ("reference", "candidate"):
        target = scratch / label
        shutil.copytree(root, target, symlinks=True)
        copies.append(target)
    return Sandbox(root, copies[0], copies[1])
