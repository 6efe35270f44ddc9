"""Which files a scene reads: the scene itself plus every ``#include "…"`` it names,
followed recursively, so that the reference cache notices when any of them changes.

Only literal strings are followed (``#include Name`` with a string variable cannot be
resolved without running the scene); a name that no search directory holds is kept
as unresolved so that the key still changes if such a file appears later.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

_INCLUDE = re.compile(rb'#[ \t]*include[ \t\r\n]*"([^"\r\n]+)"')
_BLOCK_COMMENT = re.compile(rb"/\*.*?\*/", re.DOTALL)
_LINE_COMMENT = re.compile(rb"//[^\n]*")


@dataclass
class IncludeClosure:
    """Files found (scene first, then in discovery order) and names not found."""

    files: list[Path] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)


def included_names(source: bytes) -> list[str]:
    """The literal include names in ``source``, ignoring commented-out ones.

    Comments are removed before strings are searched, which is exact for the
    usual layouts; a ``//`` inside a string literal on the same line as an
    include is the one case that would be misread, and it only costs a cache miss.
    """
    stripped = _LINE_COMMENT.sub(b"", _BLOCK_COMMENT.sub(b" ", source))
    return [m.group(1).decode("utf-8", "replace") for m in _INCLUDE.finditer(stripped)]


def resolve(name: str, search: Sequence[Path]) -> Path | None:
    """POV-Ray's lookup order: the name as given (absolute, or relative to the scene
    folder, then to each library path in turn), then the same with ``.inc`` appended
    when the name has no suffix."""
    candidates = [name] if Path(name).suffix else [name, name + ".inc"]
    for candidate in candidates:
        for directory in search:
            path = directory / candidate
            if path.is_file():
                return path.resolve()
    return None


def include_closure(scene: Path, library_paths: Sequence[Path]) -> IncludeClosure:
    """Every file ``scene`` pulls in, searched in its folder then ``library_paths``."""
    search = [scene.parent, *library_paths]
    closure = IncludeClosure()
    seen: set[Path] = set()
    pending = [scene.resolve()]
    while pending:
        path = pending.pop(0)
        if path in seen:
            continue
        seen.add(path)
        closure.files.append(path)
        for name in included_names(path.read_bytes()):
            found = resolve(name, search)
            if found is None:
                if name not in closure.unresolved:
                    closure.unresolved.append(name)
            else:
                pending.append(found)
    return closure
