"""Checking the expression evaluator (``python -m conformance expr FILE``).

FILE holds one SDL expression per line. Blank lines and lines starting with ``//`` are
skipped; a line starting with ``#`` is a directive (``#declare A = array[2] {1, 2};``)
kept in front of every expression after it.

Each expression is evaluated by POV-Ray in a scene of its own, printed with ``#debug``
at full precision. Its type is not written in the file: POV-Ray decides it, by trying
the expression as a float (``str(E, 0, 15)``), then as a vector (``vstr(5, E, …, 0,
15)``, one line per component, shorter vectors padded with 0), then as a string; the
first form POV-Ray accepts is the type. The candidate (povrs) then evaluates the same
form, and every disagreement is reported with both values. Floats agree when they are
equal within a relative tolerance (``--tolerance``, 1e-9 by default; printing has 15
decimals); strings must be identical. POV-Ray's answers are cached (per POV-Ray version,
directives and expression), since each POV-Ray run takes about half a second.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import subprocess
import tempfile
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from conformance import defaults
from conformance.render import PovrayMissing, find_povray, povray_version

KINDS = ("float", "vector", "string")
_BEGIN, _END = "@@BEGIN", "@@END"
# Each value is printed as @@K:VALUE@@ (K the kind) on a line of its own.
_FORMS = {
    "float": 'concat("@@F:", str({e}, 0, 15), "@@")',
    "vector": 'concat("@@V:", vstr(5, {e}, "@@\\n@@V:", 0, 15), "@@")',
    "string": 'concat("@@S:", {e}, "@@")',
}
# POV-Ray spends most of its half second per run waiting, so many can run at once.
THREADS = 8
RUN_TIMEOUT = 30.0
CACHE_DIR = defaults.PACKAGE_DIR / ".cache" / "expressions"


@dataclass(frozen=True)
class Expression:
    line: int
    text: str
    setup: tuple[str, ...]


@dataclass(frozen=True)
class Evaluation:
    """What one renderer made of one expression: its values, or why it gave none."""

    kind: str | None
    values: tuple[str, ...] = ()
    error: str = ""


def read_expressions(path: Path) -> list[Expression]:
    setup: list[str] = []
    found = []
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        text = raw.strip()
        if not text or text.startswith("//"):
            continue
        if text.startswith("#"):
            setup.append(text)
        else:
            found.append(Expression(number, text, tuple(setup)))
    return found


def scene_text(expr: Expression, kind: str) -> str:
    form = _FORMS[kind].format(e=expr.text)
    return "\n".join(
        [
            "#version 3.7;",
            *expr.setup,
            f'#debug "{_BEGIN}\\n"',
            f'#debug concat({form}, "\\n")',
            f'#debug "{_END}\\n"',
            "",
        ]
    )


def run_scene(argv: Sequence[str], text: str, timeout: float = RUN_TIMEOUT) -> Evaluation:
    """Run a one-expression scene and read back the values it printed."""
    with tempfile.TemporaryDirectory(prefix="povrs-expr-") as folder:
        scene = Path(folder) / "expr.pov"
        scene.write_text(text, encoding="utf-8")
        command = [*argv, f"+I{scene.name}", "-F", "+W1", "+H1", "-D", "-V"]
        command.append(f"+L{defaults.POVRAY_INCLUDE_DIR}")
        try:
            proc = subprocess.run(
                command,
                cwd=folder,
                stdin=subprocess.DEVNULL,
                capture_output=True,
                timeout=timeout,
                check=False,
            )
        except FileNotFoundError:
            return Evaluation(None, error=f"{argv[0]} not found")
        except subprocess.TimeoutExpired:
            return Evaluation(None, error=f"timed out after {timeout:g} s")
    console = (proc.stderr + proc.stdout).decode("utf-8", "replace")
    return _parse(console)


def _parse(console: str) -> Evaluation:
    lines = console.splitlines()
    if _BEGIN not in lines or _END not in lines[lines.index(_BEGIN) :]:
        return Evaluation(None, error=_error_gist(lines))
    body = lines[lines.index(_BEGIN) + 1 : lines.index(_END, lines.index(_BEGIN))]
    values: list[str] = []
    open_value = False
    for text in body:
        # Warnings may come between values; a value is only cut into lines by POV-Ray's
        # 80-column console wrap (or a newline inside a string), so the lines after its
        # start belong to it until its closing @@.
        if open_value:
            values[-1] += text
        elif text.startswith(("@@F:", "@@V:", "@@S:")):
            values.append(text)
        else:
            continue
        open_value = not values[-1].endswith("@@")
    kinds = {v[:4] for v in values}
    if len(kinds) != 1 or open_value:
        return Evaluation(None, error=f"unreadable output: {body!r}"[:300])
    kind = {"@@F:": "float", "@@V:": "vector", "@@S:": "string"}[kinds.pop()]
    return Evaluation(kind, tuple(v[4:-2] for v in values))


def _error_gist(lines: list[str]) -> str:
    for index, text in enumerate(lines):
        if "Error" in text or text.startswith("error"):
            return " ".join(t.strip() for t in lines[index : index + 3] if t.strip())[:300]
    return " | ".join(t.strip() for t in lines[-3:])


def agree(a: Evaluation, b: Evaluation, tolerance: float) -> bool:
    if a.kind != b.kind or len(a.values) != len(b.values):
        return False
    if a.kind == "string":
        return a.values == b.values
    return all(_close(x, y, tolerance) for x, y in zip(a.values, b.values, strict=True))


def _close(x: str, y: str, tolerance: float) -> bool:
    if x == y:
        return True
    try:
        fx, fy = float(x), float(y)
    except ValueError:
        return False
    if math.isnan(fx) or math.isnan(fy):
        return math.isnan(fx) and math.isnan(fy)  # "nan", "-nan" and "NaN" alike
    if math.isinf(fx) or math.isinf(fy):
        return fx == fy
    return abs(fx - fy) <= tolerance * max(1.0, abs(fx))


@dataclass(frozen=True)
class ReferenceEvaluator:
    """POV-Ray, deciding each expression's type, with its answers cached on disk."""

    argv: tuple[str, ...]
    version: str
    cache: Path

    def evaluate(self, expr: Expression) -> Evaluation:
        key = hashlib.sha256(
            json.dumps([self.version, expr.setup, expr.text]).encode()
        ).hexdigest()[:32]
        stored = self.cache / f"{key}.json"
        if stored.is_file():
            data = json.loads(stored.read_text(encoding="utf-8"))
            return Evaluation(data["kind"], tuple(data["values"]), data["error"])
        result = self._detect(expr)
        self.cache.mkdir(parents=True, exist_ok=True)
        data = {"kind": result.kind, "values": list(result.values), "error": result.error}
        stored.write_text(json.dumps(data), encoding="utf-8")
        return result

    def _detect(self, expr: Expression) -> Evaluation:
        first_error = ""
        for kind in KINDS:
            result = run_scene(self.argv, scene_text(expr, kind))
            if result.kind is not None:
                return result
            first_error = first_error or result.error
        if expr.setup:
            # Tell a broken directive (which breaks every line after it) from a bad line.
            bare = run_scene(self.argv, scene_text(Expression(expr.line, "0", expr.setup), "float"))
            if bare.kind is None:
                return Evaluation(None, error=f"a directive before this line fails: {bare.error}")
        return Evaluation(None, error=first_error)


def check(
    expressions: Sequence[Expression],
    reference: ReferenceEvaluator,
    candidate: Sequence[str],
    tolerance: float,
) -> list[tuple[Expression, Evaluation, Evaluation | None]]:
    """(expression, POV-Ray's answer, the candidate's or None when POV-Ray had none)."""

    def one(expr: Expression) -> tuple[Expression, Evaluation, Evaluation | None]:
        ref = reference.evaluate(expr)
        if ref.kind is None:
            return expr, ref, None
        return expr, ref, run_scene(candidate, scene_text(expr, ref.kind))

    with ThreadPoolExecutor(max_workers=THREADS) as pool:
        return list(pool.map(one, expressions))


def _show(evaluation: Evaluation) -> str:
    if evaluation.kind is None:
        return f"no value; {evaluation.error}"
    if evaluation.kind == "vector":
        return "<" + ", ".join(evaluation.values) + ">"
    if evaluation.kind == "string":
        return json.dumps(evaluation.values[0] if evaluation.values else "")
    return evaluation.values[0]


def add_parser(commands: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    sub = commands.add_parser(
        "expr",
        help="compare the candidate's expression evaluator with POV-Ray's",
        description="Evaluate each expression of FILE with POV-Ray and the candidate; "
        "report every mismatch with both values; exit 1 if there is any.",
    )
    sub.add_argument("file", type=Path, metavar="FILE")
    sub.add_argument("--candidate", metavar="CMD", help="default: $POVRS or target/release/povrs")
    sub.add_argument("--tolerance", type=float, default=1e-9, help="relative, for floats")
    sub.add_argument("--cache", type=Path, default=CACHE_DIR, metavar="DIR")


def main(args: argparse.Namespace) -> int:
    try:
        expressions = read_expressions(args.file)
        exe = find_povray()
    except OSError as err:
        print(f"conformance: cannot read {args.file}: {err}")
        return 2
    except PovrayMissing as err:
        print(f"conformance: {err}")
        return 2
    reference = ReferenceEvaluator((exe,), povray_version(exe), args.cache)
    candidate = defaults.candidate_argv(args.candidate)
    results = check(expressions, reference, candidate, args.tolerance)
    invalid = mismatched = 0
    for expr, ref, cand in results:
        if cand is None:
            invalid += 1
            print(f"INVALID  line {expr.line}: {expr.text}\n  POV-Ray: {_show(ref)}")
        elif not agree(ref, cand, args.tolerance):
            mismatched += 1
            print(
                f"MISMATCH line {expr.line}: {expr.text}\n"
                f"  POV-Ray: {_show(ref)}\n  {Path(candidate[0]).name}: {_show(cand)}"
            )
    matched = len(results) - invalid - mismatched
    print(
        f"{len(results)} expressions: {matched} match, {mismatched} mismatch, "
        f"{invalid} invalid for POV-Ray"
    )
    return 1 if mismatched or invalid else 0
