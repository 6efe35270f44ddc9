"""The scene list: reading ``scenes/manifest.toml`` and turning command-line paths
into scenes."""

from __future__ import annotations

import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from conformance.defaults import DEFAULT_SIZE, DEFAULT_SSIM, DEFAULT_WORST_BLOCK


class ManifestError(Exception):
    """The manifest or a requested path is unusable; the message says why."""


@dataclass(frozen=True)
class Scene:
    name: str
    path: Path
    size: tuple[int, int] = DEFAULT_SIZE
    ssim: float = DEFAULT_SSIM
    worst_block: float = DEFAULT_WORST_BLOCK
    switches: tuple[str, ...] = ()
    description: str = ""
    expect_fail: bool = False
    reason: str = ""
    in_manifest: bool = False

    def threshold_text(self) -> str:
        return f"threshold ssim {self.ssim:g}, worst8x8 {self.worst_block:g}"


def parse_size(text: str) -> tuple[int, int]:
    """``"320x240"`` → ``(320, 240)``."""
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() and int(p) > 0 for p in parts):
        raise ManifestError(f"bad size {text!r}: expected WIDTHxHEIGHT, e.g. 320x240")
    return int(parts[0]), int(parts[1])


def load_manifest(manifest: Path) -> list[Scene]:
    try:
        data = tomllib.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise ManifestError(f"cannot read manifest {manifest}: {err}") from err
    tables = data.get("scenes")
    if not isinstance(tables, dict):
        raise ManifestError(f"{manifest}: no [scenes.<name>] tables")
    return [_scene_from_table(manifest.parent, name, t) for name, t in tables.items()]


def _scene_from_table(base: Path, name: str, table: object) -> Scene:
    where = f"manifest scene {name!r}"
    if not isinstance(table, dict) or not isinstance(table.get("path"), str):
        raise ManifestError(f'{where}: needs a path = "..." entry')
    path = (base / table["path"]).resolve()
    if not path.is_file():
        raise ManifestError(f"{where}: no such file {path}")
    expect = table.get("expect", "pass")
    if expect not in ("pass", "fail"):
        raise ManifestError(f'{where}: expect must be "pass" or "fail", not {expect!r}')
    reason = str(table.get("reason", ""))
    if expect == "fail" and not reason:
        raise ManifestError(f'{where}: expect = "fail" needs a reason')
    switches = table.get("switches", [])
    if not isinstance(switches, list) or not all(isinstance(s, str) for s in switches):
        raise ManifestError(f'{where}: switches must be a list of strings, e.g. ["+A0.3"]')
    return Scene(
        name=name,
        path=path,
        size=parse_size(str(table.get("size", "{}x{}".format(*DEFAULT_SIZE)))),
        ssim=_fraction(table, "ssim", DEFAULT_SSIM, where),
        worst_block=_fraction(table, "worst_block", DEFAULT_WORST_BLOCK, where),
        switches=tuple(switches),
        description=str(table.get("description", "")),
        expect_fail=expect == "fail",
        reason=reason,
        in_manifest=True,
    )


def _fraction(table: dict, key: str, default: float, where: str) -> float:
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1:
        raise ManifestError(f"{where}: {key} must be a number in [0, 1]")
    return float(value)


def select_scenes(requests: Iterable[str], manifest: list[Scene]) -> list[Scene]:
    """Scenes for the given names, .pov files or folders; all manifest scenes if none.

    A file that the manifest lists keeps its manifest settings; any other .pov file
    is scored against the default threshold.
    """
    requests = list(requests)
    if not requests:
        return list(manifest)
    by_name = {s.name: s for s in manifest}
    by_path = {s.path: s for s in manifest}
    chosen: dict[Path, Scene] = {}
    for request in requests:
        for scene in _expand(request, by_name, by_path):
            chosen.setdefault(scene.path, scene)
    return list(chosen.values())


def _expand(request: str, by_name: dict[str, Scene], by_path: dict[Path, Scene]) -> list[Scene]:
    if request in by_name:
        return [by_name[request]]
    path = Path(request).resolve()
    if path.is_dir():
        files = sorted(path.rglob("*.pov"))
        if not files:
            raise ManifestError(f"no .pov files under {request}")
    elif path.is_file():
        files = [path]
    else:
        raise ManifestError(f"{request}: not a manifest scene name, .pov file or folder")
    return [by_path.get(f) or Scene(name=_loose_name(f), path=f) for f in files]


def _loose_name(path: Path) -> str:
    return f"{path.parent.name}/{path.stem}"
