"""Where things live by default: the repository, the manifest, the cache, povrs."""

from __future__ import annotations

import os
import shlex
from collections.abc import Mapping
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
REPO_ROOT = PACKAGE_DIR.parent
MANIFEST = REPO_ROOT / "scenes" / "manifest.toml"
CACHE_DIR = PACKAGE_DIR / ".cache" / "references"
POVRAY_INCLUDE_DIR = Path("/usr/share/povray-3.7/include")
DEFAULT_SIZE = (320, 240)
DEFAULT_SSIM = 0.99
DEFAULT_WORST_BLOCK = 0.9
DEFAULT_TIMEOUT = 120.0
REPORT_DIR = PACKAGE_DIR / ".cache" / "report"
CANDIDATE_HINT = "build povrs with `cargo build --release`, or name it with $POVRS or --candidate"


def candidate_argv(
    command: str | None = None, environ: Mapping[str, str] = os.environ
) -> list[str]:
    """The candidate renderer's command: ``command`` if given, else $POVRS, else the
    release build of povrs in this repository. A relative program path is made absolute,
    since renderers run in the scene's folder."""
    if command:
        argv = shlex.split(command)
    elif environ.get("POVRS"):
        argv = [environ["POVRS"]]
    else:
        argv = [str(REPO_ROOT / "target" / "release" / "povrs")]
    if argv and "/" in argv[0] and not os.path.isabs(argv[0]):
        argv[0] = os.path.abspath(argv[0])
    return argv
