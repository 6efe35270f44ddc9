"""Presenting outcomes: one console line per scene, and a report folder holding the
pictures of every pair, ``report.json`` (every number, including those behind each
figure), ``summary.md``, ``summary.tsv``, the figures and the one-page ``index.html``."""

from __future__ import annotations

import json
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from conformance import page, plots
from conformance.evaluate import Outcome, Verdict
from conformance.metrics import SSIM_SETTINGS

_TSV_COLUMNS = (
    "scene",
    "verdict",
    "ssim",
    "worst8x8",
    "pct_off",
    "mae",
    "flip",
    "ref_s",
    "cand_s",
    "unsupported",
    "message",
)


def line(outcome: Outcome, name_width: int = 24) -> str:
    text = f"{outcome.verdict.value:<7} {outcome.scene.name:<{name_width}} {outcome.message}"
    times = [
        r.timing(who)
        for who, r in (("ref", outcome.reference), ("cand", outcome.candidate))
        if r is not None
    ]
    if outcome.candidate is not None and outcome.candidate.warnings:
        count = len(outcome.candidate.warnings)
        times.append(f"{count} warning{'s' * (count != 1)}")
        if outcome.unsupported_warnings:
            times[-1] += f", {len(outcome.unsupported_warnings)} unsupported"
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


@dataclass(frozen=True)
class ReportSpec:
    """What a report is about, beyond the outcomes themselves."""

    title: str
    settings: dict[str, Any] = field(default_factory=dict)
    # For the corpus scoreboard: each outcome's bucket, and the buckets in display order.
    bucket_of: Callable[[Outcome], str] | None = None
    buckets: tuple[str, ...] = ()
    elapsed: float | None = None


def record(outcome: Outcome, spec: ReportSpec) -> dict[str, Any]:
    """Everything known about one scene, as JSON-ready data."""
    ref, cand, scene = outcome.reference, outcome.candidate, outcome.scene
    ref_s = ref.seconds if ref is not None and ref.seconds > 0 else None
    cand_s = cand.seconds if cand is not None and cand.ok else None
    return {
        "name": scene.name,
        "path": str(scene.path),
        "folder": scene.name.split("/")[0] if "/" in scene.name else "",
        "description": scene.description,
        "in_manifest": scene.in_manifest,
        "verdict": outcome.verdict.value,
        "bucket": spec.bucket_of(outcome) if spec.bucket_of else None,
        "passed": not outcome.verdict.is_failure,
        "thresholds": {"ssim": scene.ssim, "worst_block": scene.worst_block},
        "metrics": outcome.metrics.to_dict() if outcome.metrics else None,
        "reference_seconds": ref_s,
        "reference_cached": bool(ref and ref.cache_hit),
        "candidate_seconds": cand_s,
        "time_ratio": cand_s / ref_s if cand_s and ref_s else None,
        "warnings": list(cand.warnings) if cand else [],
        "unsupported": list(outcome.unsupported_warnings),
        "message": outcome.message,
        "images": dict(outcome.images),
        "commands": {"reference": outcome.commands[0], "candidate": outcome.commands[1]},
    }


def write_report(directory: Path, outcomes: Sequence[Outcome], spec: ReportSpec) -> Path:
    """Fill ``directory`` (where the pictures already are) with the summaries, the
    figures and the HTML page; returns the page's path."""
    directory.mkdir(parents=True, exist_ok=True)
    records = [record(o, spec) for o in outcomes]
    figures = {
        "ssim_distribution": plots.ssim_distribution(
            directory / "ssim_distribution.png",
            [r["metrics"]["ssim"] for r in records if r["metrics"]],
        ),
        "time_ratio": plots.time_ratio(
            directory / "time_ratio.png",
            [(r["name"], r["time_ratio"]) for r in records if r["time_ratio"]],
        ),
    }
    summary = _summary(records, spec)
    data = {
        "title": spec.title,
        "generated": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "settings": spec.settings,
        "ssim_settings": SSIM_SETTINGS,
        "elapsed_seconds": spec.elapsed,
        "totals": totals(outcomes),
        "summary": summary,
        "figures": {
            name: {"image": f"{name}.png", "data": values} for name, values in figures.items()
        },
        "scenes": records,
    }
    (directory / "report.json").write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    (directory / "summary.md").write_text(_markdown(data), encoding="utf-8")
    (directory / "summary.tsv").write_text(_tsv(records), encoding="utf-8")
    index = directory / "index.html"
    index.write_text(page.html(data), encoding="utf-8")
    return index


def _summary(records: Sequence[dict[str, Any]], spec: ReportSpec) -> dict[str, Any]:
    """Counts per group (bucket, else verdict), overall and per sample folder."""
    key = "bucket" if spec.bucket_of else "verdict"
    order = list(spec.buckets) or [v.value for v in Verdict]
    overall = Counter(r[key] for r in records)
    folders: dict[str, Counter[str]] = {}
    for r in records:
        folders.setdefault(r["folder"] or ".", Counter())[r[key]] += 1
    groups = [g for g in order if overall[g] or spec.bucket_of]
    return {
        "group_by": key,
        "groups": groups,
        "counts": {g: overall[g] for g in groups},
        "folders": {f: {g: c[g] for g in groups} for f, c in sorted(folders.items())},
        "scenes": len(records),
    }


def _markdown(data: dict[str, Any]) -> str:
    summary = data["summary"]
    groups = summary["groups"]
    lines = [f"# {data['title']}", "", f"{summary['scenes']} scenes; {data['totals']}."]
    if data["elapsed_seconds"] is not None:
        lines[-1] += f" Wall time {data['elapsed_seconds']:.0f} s."
    lines += ["", f"| {summary['group_by']} | scenes |", "| --- | ---: |"]
    lines += [f"| {g} | {summary['counts'][g]} |" for g in groups]
    lines += ["", "Per folder:", "", "| folder | " + " | ".join(groups) + " |"]
    lines.append("| --- |" + " ---: |" * len(groups))
    for folder, counts in summary["folders"].items():
        lines.append(f"| {folder} | " + " | ".join(str(counts[g]) for g in groups) + " |")
    lines += ["", "SSIM: skimage `structural_similarity` with " + _ssim_text(data), ""]
    return "\n".join(lines)


def _ssim_text(data: dict[str, Any]) -> str:
    return ", ".join(f"{k}={v}" for k, v in data["ssim_settings"].items())


def _tsv(records: Sequence[dict[str, Any]]) -> str:
    rows = ["\t".join(_TSV_COLUMNS)]
    for r in records:
        m = r["metrics"] or {}
        numbers = [
            _fmt(m.get("ssim"), 5),
            _fmt(m.get("worst_block_ssim"), 4),
            _fmt(m.get("pct_off"), 3),
            _fmt(m.get("mae"), 5),
            _fmt(m.get("flip"), 5),
            _fmt(r["reference_seconds"], 2),
            _fmt(r["candidate_seconds"], 2),
        ]
        message = " ".join(r["message"].split())
        rows.append(
            "\t".join([r["name"], r["verdict"], *numbers, str(len(r["unsupported"])), message])
        )
    return "\n".join(rows) + "\n"


def _fmt(value: float | None, digits: int) -> str:
    return "" if value is None else f"{value:.{digits}f}"
