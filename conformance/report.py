"""Presenting outcomes: one console line per scene, and an optional report folder with
the reference, candidate and difference images, a TSV summary and an HTML page."""

from __future__ import annotations

import html
import shutil
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from conformance.evaluate import Outcome, Verdict, safe_name
from conformance.metrics import difference_image, load_rgb, save_rgb

_TSV_COLUMNS = ("scene", "verdict", "threshold", "ssim", "worst8x8", "pct_off", "mae", "message")
_STYLE = (
    "<style>body{font-family:sans-serif} img{image-rendering:pixelated;margin-right:6px}"
    " .bad{color:#b00}</style>"
)


def line(outcome: Outcome, name_width: int = 24) -> str:
    text = f"{outcome.verdict.value:<7} {outcome.scene.name:<{name_width}} {outcome.message}"
    times = [
        r.timing(who)
        for who, r in (("ref", outcome.reference), ("cand", outcome.candidate))
        if r is not None
    ]
    return f"{text}  [{', '.join(times)}]" if times else text


def totals(outcomes: Sequence[Outcome]) -> str:
    """``"2 passed, 1 failed"`` in the plain closing-line form, plus other counts."""
    counts = Counter(o.verdict for o in outcomes)
    failed = sum(n for v, n in counts.items() if v.is_failure)
    text = f"{counts[Verdict.PASS]} passed, {failed} failed"
    extra = [
        f"{counts[v]} {v.value.lower()}"
        for v in Verdict
        if v not in (Verdict.PASS, Verdict.FAIL) and counts[v]
    ]
    return text + (f" ({', '.join(extra)})" if extra else "")


def write_report(directory: Path, outcomes: Sequence[Outcome]) -> Path:
    """Fill ``directory`` with images and summaries; returns the HTML page's path."""
    directory.mkdir(parents=True, exist_ok=True)
    rows = [_write_images(directory, o) for o in outcomes]
    tsv = ["\t".join(_TSV_COLUMNS)] + ["\t".join(_tsv_row(o)) for o in outcomes]
    (directory / "summary.tsv").write_text("\n".join(tsv) + "\n", encoding="utf-8")
    page = directory / "index.html"
    page.write_text(_html_page(outcomes, rows), encoding="utf-8")
    return page


def _write_images(directory: Path, outcome: Outcome) -> dict[str, str]:
    stem = safe_name(outcome.scene.name)
    names: dict[str, str] = {}
    ref, cand = outcome.reference_image, outcome.candidate_image
    if ref is not None and ref.is_file():
        names["reference"] = f"{stem}.reference.png"
        shutil.copyfile(ref, directory / names["reference"])
    if cand is not None and cand.is_file():
        names["candidate"] = f"{stem}.candidate.png"
        if cand.resolve() != (directory / names["candidate"]).resolve():
            shutil.copyfile(cand, directory / names["candidate"])
    if outcome.metrics is not None and ref is not None and cand is not None:
        names["difference ×4"] = f"{stem}.diff.png"
        save_rgb(
            directory / names["difference ×4"], difference_image(load_rgb(ref), load_rgb(cand))
        )
    return names


def _tsv_row(outcome: Outcome) -> list[str]:
    m = outcome.metrics
    numbers = (
        ["", "", "", ""]
        if m is None
        else [f"{m.ssim:.5f}", f"{m.worst_block_ssim:.4f}", f"{m.pct_off:.3f}", f"{m.mae:.5f}"]
    )
    message = " ".join(outcome.message.split())
    return [outcome.scene.name, outcome.verdict.value, f"{outcome.scene.ssim:g}", *numbers, message]


def _html_page(outcomes: Sequence[Outcome], rows: Sequence[dict[str, str]]) -> str:
    parts = [
        "<!doctype html><meta charset='utf-8'><title>povrs conformance</title>",
        _STYLE,
        f"<h1>povrs conformance</h1><p>{html.escape(totals(outcomes))}</p>",
    ]
    for outcome, images in zip(outcomes, rows, strict=True):
        css = "bad" if outcome.verdict.is_failure else ""
        parts.append(
            f"<h2 class='{css}'>{html.escape(outcome.verdict.value)} "
            f"{html.escape(outcome.scene.name)}</h2>"
        )
        parts.append(
            f"<p>{html.escape(outcome.scene.description)}</p>"
            f"<pre>{html.escape(outcome.message)}</pre>"
        )
        parts.append(
            "".join(
                f"<figure style='display:inline-block'><img src='{html.escape(src)}'>"
                f"<figcaption>{html.escape(label)}</figcaption></figure>"
                for label, src in images.items()
            )
        )
    return "\n".join(parts) + "\n"
