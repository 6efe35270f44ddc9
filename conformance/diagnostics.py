"""What a renderer's console output says besides the picture: its warnings, and which of
them admit that a feature of the scene was left out.

povrs prints ``warning: MESSAGE`` (its default rustc-like format, followed by the source
location on separate lines) or, with ``--message-format pov``, POV-Ray's own
``File '…' line N: Parse Warning: MESSAGE`` and ``Possible Parse Error: MESSAGE``.
"""

from __future__ import annotations

import re

_WARNING = re.compile(
    r"^(?:warning: |(?:File '.*' line \d+: )?(?:Parse|Render|Photon) Warning: "
    r"|(?:File '.*' line \d+: )?Possible (?:Parse|Render) Error: )(?P<message>.*\S)"
)
# POV-Ray's console wraps at 80 columns; a continuation line starts with one space.
_CONTINUATION = re.compile(r"^ \S")
_UNSUPPORTED = re.compile(r"\bunsupported\b|\bnot supported\b|\bnot yet\b", re.IGNORECASE)


def warnings_in(console: str) -> tuple[str, ...]:
    """Every warning message in ``console``, in order, wrapped lines joined."""
    found: list[str] = []
    previous_was_warning = False
    for line in console.splitlines():
        match = _WARNING.match(line)
        if match:
            found.append(match.group("message"))
            previous_was_warning = True
        elif previous_was_warning and _CONTINUATION.match(line):
            found[-1] += line.rstrip()
        else:
            previous_was_warning = False
    return tuple(found)


def is_unsupported(message: str) -> bool:
    """Whether a warning says a feature is not implemented (rather than, say, that the
    scene itself is odd): povrs words those with "unsupported", "not supported" or
    "not yet"."""
    return _UNSUPPORTED.search(message) is not None


def unsupported(warnings: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(w for w in warnings if is_unsupported(w))
