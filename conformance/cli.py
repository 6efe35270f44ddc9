"""The ``python -m conformance`` command line."""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from conformance import defaults
from conformance.cache import ReferenceCache
from conformance.evaluate import Outcome, Suite
from conformance.manifest import ManifestError, Scene, load_manifest, parse_size, select_scenes
from conformance.render import PovrayMissing, Renderer, reference_renderer
from conformance.report import line, totals, write_report


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m conformance",
        description="Score povrs against POV-Ray 3.7 on the scene corpus.",
    )
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser(
        "run",
        help="render scenes with both renderers and compare them",
        description="Render each scene with POV-Ray (cached) and the candidate, print "
        "one line per scene, exit 1 if any scene misses its threshold.",
    )
    run.add_argument(
        "paths",
        nargs="*",
        metavar="PATH",
        help="manifest scene names, .pov files or folders (default: manifest)",
    )
    run.add_argument("--manifest", type=Path, default=defaults.MANIFEST)
    run.add_argument("--size", type=_size, help="WIDTHxHEIGHT for every scene")
    run.add_argument(
        "--aa",
        type=float,
        metavar="THRESHOLD",
        help="antialias both renders with +A<THRESHOLD> (default: off)",
    )
    run.add_argument(
        "--report", type=Path, metavar="DIR", help="write images, summary.tsv and index.html here"
    )
    run.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="scenes rendered at once (each render uses one thread)",
    )
    run.add_argument(
        "--candidate",
        metavar="CMD",
        help="candidate command line (default: $POVRS or target/release/povrs)",
    )
    run.add_argument(
        "--timeout",
        type=float,
        default=defaults.DEFAULT_TIMEOUT,
        metavar="SECONDS",
        help="per render",
    )
    run.add_argument(
        "--cache",
        type=Path,
        default=defaults.CACHE_DIR,
        metavar="DIR",
        help="reference render cache",
    )
    return parser


def _size(text: str) -> tuple[int, int]:
    try:
        return parse_size(text)
    except ManifestError as err:
        raise argparse.ArgumentTypeError(str(err)) from err


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        scenes = select_scenes(args.paths, load_manifest(args.manifest))
        reference, version = reference_renderer(args.timeout)
    except (ManifestError, PovrayMissing) as err:
        print(f"conformance: {err}", file=sys.stderr)
        return 2
    suite = Suite(
        references=ReferenceCache(args.cache, reference, version),
        candidate=Renderer(tuple(defaults.candidate_argv(args.candidate)), args.timeout),
        size=args.size,
        aa_threshold=args.aa,
    )
    print(f"reference: {version}; candidate: {' '.join(suite.candidate.argv)}")
    outcomes = run_scenes(suite, scenes, args.report, max(1, args.jobs))
    if args.report is not None:
        print(f"report: {write_report(args.report, outcomes)}")
    print(totals(outcomes))
    return 1 if any(o.verdict.is_failure for o in outcomes) else 0


def run_scenes(
    suite: Suite, scenes: Sequence[Scene], report: Path | None, jobs: int
) -> list[Outcome]:
    """Evaluate every scene, printing each line as soon as its scene is done."""
    width = max((len(s.name) for s in scenes), default=0)
    with tempfile.TemporaryDirectory(prefix="povrs-conformance-") as temp:
        work_dir = report if report is not None else Path(temp)
        work_dir.mkdir(parents=True, exist_ok=True)
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            futures = [pool.submit(suite.evaluate, scene, work_dir) for scene in scenes]
            outcomes = []
            for future in futures:
                outcomes.append(future.result())
                print(line(outcomes[-1], width), flush=True)
        return outcomes
