"""Reading the manifest and choosing scenes from command-line paths."""

from __future__ import annotations

from pathlib import Path

import pytest

from conformance import defaults
from conformance.manifest import ManifestError, load_manifest, parse_size, select_scenes


def write(tmp_path: Path, body: str) -> Path:
    (tmp_path / "a.pov").write_text("sphere { 0, 1 }\n")
    manifest = tmp_path / "manifest.toml"
    manifest.write_text(body)
    return manifest


def test_the_repository_manifest_loads() -> None:
    scenes = load_manifest(defaults.MANIFEST)
    assert {"shadows", "reflections", "four_balls"} <= {s.name for s in scenes}
    assert all(s.path.is_file() and s.in_manifest for s in scenes)


def test_fields_are_read(tmp_path: Path) -> None:
    manifest = write(
        tmp_path,
        '[scenes.a]\npath = "a.pov"\nsize = "32x24"\nssim = 0.95\nworst_block = 0.5\n'
        'switches = ["+A0.3"]\nexpect = "fail"\nreason = "gap"\n',
    )
    (scene,) = load_manifest(manifest)
    assert (scene.size, scene.ssim, scene.worst_block, scene.expect_fail, scene.reason) == (
        (32, 24),
        0.95,
        0.5,
        True,
        "gap",
    )
    assert scene.switches == ("+A0.3",)


@pytest.mark.parametrize(
    ("body", "complaint"),
    [
        ('[scenes.a]\nsize = "32x24"\n', "needs a path"),
        ('[scenes.a]\npath = "missing.pov"\n', "no such file"),
        ('[scenes.a]\npath = "a.pov"\nexpect = "fail"\n', "needs a reason"),
        ('[scenes.a]\npath = "a.pov"\nssim = 2\n', "ssim must be"),
        ('[scenes.a]\npath = "a.pov"\nworst_block = "high"\n', "worst_block must be"),
        ('[scenes.a]\npath = "a.pov"\nswitches = "+A"\n', "switches must be"),
        ('[scenes.a]\npath = "a.pov"\nsize = "32by24"\n', "bad size"),
        ('title = "no scenes"\n', "no [scenes."),
    ],
)
def test_bad_entries_are_explained(tmp_path: Path, body: str, complaint: str) -> None:
    with pytest.raises(ManifestError, match=complaint.replace("[", r"\[")):
        load_manifest(write(tmp_path, body))


def test_select_by_name_file_and_folder(tmp_path: Path) -> None:
    manifest = load_manifest(write(tmp_path, '[scenes.a]\npath = "a.pov"\nssim = 0.9\n'))
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "b.pov").write_text("")
    assert select_scenes([], manifest) == manifest
    assert select_scenes(["a"], manifest) == manifest
    (by_file,) = select_scenes([str(tmp_path / "a.pov")], manifest)
    assert by_file.ssim == 0.9
    names = [s.name for s in select_scenes([str(tmp_path)], manifest)]
    assert names == ["a", "sub/b"]


def test_parse_size() -> None:
    assert parse_size("320x240") == (320, 240)
    with pytest.raises(ManifestError):
        parse_size("0x240")
