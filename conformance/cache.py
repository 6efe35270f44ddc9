"""The reference-render cache: POV-Ray is slow and deterministic, so each reference
image is kept under a key that covers everything that could change it."""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

from conformance.includes import include_closure
from conformance.render import Renderer, RenderResult, RenderSettings


def cache_key(scene: Path, settings: RenderSettings, povray_version: str) -> str:
    """A hash of the scene, every file it includes, the switches and the POV-Ray version."""
    digest = hashlib.sha256()

    def feed(label: str, data: bytes) -> None:
        # Length-prefixed so that no two different inputs hash the same stream.
        digest.update(f"{label}:{len(data)}:".encode())
        digest.update(data)

    base = scene.parent
    feed("version", povray_version.encode())
    switches = [s.replace(str(base), "<scene dir>") for s in settings.switches(scene)]
    feed("switches", "\0".join(switches).encode())
    closure = include_closure(scene, settings.library_paths)
    for path in closure.files:
        feed("file", _portable(path, base, settings.library_paths).encode())
        feed("content", path.read_bytes())
    for name in closure.unresolved:
        feed("unresolved", name.encode())
    return digest.hexdigest()[:32]


def _portable(path: Path, base: Path, library_paths: tuple[Path, ...]) -> str:
    """``path`` as the key names it: relative to the scene folder (``../x.inc`` too),
    so that a checkout or a scratch copy of the tree can move, but absolute inside a
    library folder such as POV-Ray's include folder, which stays put."""
    if path.is_relative_to(base):
        return str(path.relative_to(base))
    if any(path.is_relative_to(lib) for lib in library_paths):
        return str(path)
    return os.path.relpath(path, base)


@dataclass(frozen=True)
class ReferenceCache:
    """Reference images under ``directory``, rendered by ``renderer`` on a miss."""

    directory: Path
    renderer: Renderer
    povray_version: str

    def path_for(self, scene: Path, settings: RenderSettings) -> Path:
        key = cache_key(scene, settings, self.povray_version)
        return self.directory / f"{scene.stem}-{key}.png"

    def get(self, scene: Path, settings: RenderSettings) -> tuple[Path, RenderResult]:
        """The cached reference for ``scene``, rendering it first when absent. The render
        time is kept beside the image, so that a cached reference still has one."""
        target = self.path_for(scene, settings)
        timing = target.with_suffix(".json")
        if target.is_file():
            return target, RenderResult.cached(_seconds(timing))
        self.directory.mkdir(parents=True, exist_ok=True)
        # Render beside the target and rename, so a parallel run never sees half a file.
        fd, temp_name = tempfile.mkstemp(suffix=".png", dir=self.directory)
        os.close(fd)
        temp = Path(temp_name)
        try:
            result = self.renderer.render(scene, temp, settings)
            if result.ok:
                timing.write_text(json.dumps({"seconds": result.seconds}), encoding="utf-8")
                temp.replace(target)
        finally:
            temp.unlink(missing_ok=True)
        return target, result


def _seconds(timing: Path) -> float:
    try:
        return float(json.loads(timing.read_text(encoding="utf-8"))["seconds"])
    except (OSError, ValueError, KeyError, TypeError):
        return 0.0
