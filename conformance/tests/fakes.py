"""Stand-in renderers for the unit tests: small executables that take POV-Ray switches
and behave in one chosen way, so the suite can be tested without POV-Ray or povrs."""

from __future__ import annotations

import stat
import sys
from pathlib import Path

import numpy as np

from conformance.metrics import Image

# The fake reads +O<file>, writes the image stored beside it (or a named behaviour),
# and answers --version the way POV-Ray does, on stderr.
_SCRIPT = """#!{python}
import os, shutil, signal, sys, time
behaviour = {behaviour!r}
if "--version" in sys.argv:
    sys.stderr.write("POV-Ray 3.7.0.10.fake\\n")
    sys.exit(0)
with open({log!r}, "a") as log:
    log.write(" ".join(sys.argv[1:]) + "\\n")
out = next(a[2:] for a in sys.argv if a.startswith("+O"))
if behaviour == "segfault":
    os.kill(os.getpid(), signal.SIGSEGV)
elif behaviour == "panic":
    sys.stderr.write("thread 'main' panicked at render/src/lib.rs:1:1\\n")
    sys.exit(101)
elif behaviour == "exit3":
    sys.stderr.write("Parse Error: something\\n")
    sys.exit(3)
elif behaviour == "parse-error":
    sys.stderr.write("Possible Parse Error: assumed_gamma not specified\\n"
                     "File 'tiny.pov' line 4: Parse Error: No matching }} in 'sphere'\\n"
                     "Fatal error in parser: Cannot parse input.\\nRender failed\\n")
    sys.exit(1)
elif behaviour == "hang":
    time.sleep(60)
elif behaviour == "no-image":
    sys.exit(0)
elif behaviour.startswith("scribble:"):
    with open("scribble.txt", "w") as note:
        note.write("a scene that writes files\\n")
    shutil.copyfile(behaviour[len("scribble:"):], out)
elif behaviour.startswith("unsupported:"):
    sys.stderr.write("warning: The 'blob' object is not supported yet; it is left out.\\n"
                     "  --> tiny.pov:3:1\\nwarning: No objects in scene.\\n")
    shutil.copyfile(behaviour[len("unsupported:"):], out)
else:
    shutil.copyfile(behaviour, out)
"""


def pattern_image(width: int = 64, height: int = 48) -> Image:
    """A deterministic test picture: a checker over colour gradients, values k/255."""
    y, x = np.mgrid[0:height, 0:width]
    checker = ((x // 8 + y // 8) % 2).astype(np.float32)
    image = np.stack([x / width, y / height, 0.3 + 0.5 * checker], axis=2)
    return (np.round(image * 255.0) / 255.0).astype(np.float32)


def fake_renderer(directory: Path, name: str, behaviour: str | Path) -> Path:
    """An executable ``directory/name`` that acts out ``behaviour``: a path to an image
    to copy to the output, ``unsupported:<path>`` (the same, with povrs warnings about
    a left-out feature), ``scribble:<path>`` (the same, after writing a file into its
    working folder), or one of segfault, panic, exit3, parse-error, hang, no-image.
    Every call's arguments are appended to ``directory/name.log``."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / name
    text = _SCRIPT.format(
        python=sys.executable, behaviour=str(behaviour), log=str(directory / f"{name}.log")
    )
    path.write_text(text, encoding="utf-8")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return path


def calls(fake: Path) -> list[str]:
    """The argument lines ``fake`` was run with so far."""
    log = fake.with_name(f"{fake.name}.log")
    return log.read_text(encoding="utf-8").splitlines() if log.exists() else []
