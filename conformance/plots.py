"""The report's two figures, drawn with matplotlib's Agg backend into PNG files: how the
SSIM scores are spread, and how much slower or faster povrs is than POV-Ray per scene.
Each figure's numbers are returned too, so that the report's JSON carries them."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first

SSIM_BINS = (0.0, 0.5, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999, 1.0)


def ssim_distribution(path: Path, scores: Sequence[float]) -> dict[str, Any]:
    """A histogram of SSIM over fixed, uneven bins (most of the action is near 1)."""
    counts = [0] * (len(SSIM_BINS) - 1)
    for score in scores:
        for i in range(len(counts)):
            last = i == len(counts) - 1
            if SSIM_BINS[i] <= score < SSIM_BINS[i + 1] or (last and score >= SSIM_BINS[-1]):
                counts[i] += 1
                break
        else:
            counts[0] += 1  # negative SSIM: as bad as it gets
    labels = [f"{lo:g}–{hi:g}" for lo, hi in zip(SSIM_BINS, SSIM_BINS[1:], strict=False)]
    fig, ax = plt.subplots(figsize=(6.4, 3.2), dpi=100)
    ax.bar(range(len(counts)), counts, color="#3b6ea5")
    ax.set_xticks(range(len(counts)), labels, rotation=30, ha="right", fontsize=8)
    ax.set_xlabel("mean SSIM, povrs against POV-Ray")
    ax.set_ylabel("scenes")
    ax.set_title(f"SSIM distribution ({len(scores)} scenes compared)")
    _save(fig, path)
    return {"bins": list(SSIM_BINS), "labels": labels, "counts": counts}


def time_ratio(path: Path, ratios: Sequence[tuple[str, float]]) -> dict[str, Any]:
    """povrs time / POV-Ray time for each scene, sorted, on a log scale."""
    ordered = sorted(ratios, key=lambda item: item[1])
    fig, ax = plt.subplots(figsize=(6.4, 3.2), dpi=100)
    if ordered:
        ax.bar(range(len(ordered)), [r for _, r in ordered], color="#a5653b", width=0.8)
        ax.set_yscale("log")
        ax.set_xticks([])
        ax.axhline(1.0, color="black", linewidth=0.8)
    ax.set_xlabel("scene (sorted by ratio)")
    ax.set_ylabel("povrs time / POV-Ray time")
    ax.set_title(f"Render time ratio ({len(ordered)} scenes timed by both)")
    _save(fig, path)
    return {"scenes": [n for n, _ in ordered], "ratios": [r for _, r in ordered]}


def _save(fig: Any, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)
