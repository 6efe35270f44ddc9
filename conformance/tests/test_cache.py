"""The reference cache key and the cache itself."""

from __future__ import annotations

from pathlib import Path

from conformance.cache import ReferenceCache, cache_key
from conformance.includes import include_closure, included_names
from conformance.render import Renderer, RenderSettings
from conformance.tests.fakes import calls, fake_renderer

SETTINGS = RenderSettings(64, 48, library_paths=())


def write_scene(folder: Path) -> Path:
    """A scene including a.inc (beside it), which includes b (in lib/, no suffix)."""
    (folder / "lib").mkdir(parents=True)
    scene = folder / "s.pov"
    scene.write_text('#include "a.inc"\n// #include "commented.inc"\nsphere { 0, 1 }\n')
    (folder / "a.inc").write_text('#include "b"\n#include "s.pov"\n')
    (folder / "lib" / "b.inc").write_text("#declare B = 1;\n")
    return scene


def lib_settings(folder: Path) -> RenderSettings:
    return RenderSettings(64, 48, library_paths=(folder / "lib",))


def test_closure_follows_includes_through_library_paths(tmp_path: Path) -> None:
    scene = write_scene(tmp_path)
    closure = include_closure(scene, [tmp_path / "lib"])
    assert closure.files == [scene, tmp_path / "a.inc", tmp_path / "lib" / "b.inc"]
    assert closure.unresolved == []


def test_commented_includes_are_ignored() -> None:
    source = b'/* #include "x.inc" */ #include "y.inc" // #include "z.inc"\n'
    assert included_names(source) == ["y.inc"]


def test_unknown_include_is_kept_as_unresolved(tmp_path: Path) -> None:
    scene = tmp_path / "s.pov"
    scene.write_text('#include "nowhere.inc"\n')
    assert include_closure(scene, []).unresolved == ["nowhere.inc"]


def test_key_changes_when_an_included_file_changes(tmp_path: Path) -> None:
    scene = write_scene(tmp_path)
    settings = lib_settings(tmp_path)
    before = cache_key(scene, settings, "POV-Ray 3.7")
    assert cache_key(scene, settings, "POV-Ray 3.7") == before
    (tmp_path / "lib" / "b.inc").write_text("#declare B = 2;\n")
    assert cache_key(scene, settings, "POV-Ray 3.7") != before


def test_key_changes_with_switches_and_version(tmp_path: Path) -> None:
    scene = write_scene(tmp_path)
    settings = lib_settings(tmp_path)
    key = cache_key(scene, settings, "POV-Ray 3.7")
    assert cache_key(scene, settings, "POV-Ray 3.8") != key
    bigger = RenderSettings(65, 48, library_paths=settings.library_paths)
    assert cache_key(scene, bigger, "POV-Ray 3.7") != key


def test_key_does_not_depend_on_checkout_location(tmp_path: Path) -> None:
    one, two = write_scene(tmp_path / "one"), write_scene(tmp_path / "two")
    assert cache_key(one, SETTINGS, "v") == cache_key(two, SETTINGS, "v")


def test_key_survives_a_copy_of_the_tree_with_includes_outside_the_scene_folder(
    tmp_path: Path,
) -> None:
    keys = []
    for copy in ("one", "two"):
        tree = tmp_path / copy
        (tree / "scenes").mkdir(parents=True)
        (tree / "common.inc").write_text("#declare C = 1;\n")
        scene = tree / "scenes" / "s.pov"
        scene.write_text('#include "../common.inc"\n')
        keys.append(cache_key(scene, SETTINGS, "v"))
    assert keys[0] == keys[1]


def test_cache_renders_once(tmp_path: Path, picture: Path) -> None:
    scene = write_scene(tmp_path / "scene")
    fake = fake_renderer(tmp_path / "bin", "povray", picture)
    cache = ReferenceCache(tmp_path / "cache", Renderer((str(fake),), 10), "v")
    first, result = cache.get(scene, SETTINGS)
    assert result.ok and not result.cache_hit
    second, result = cache.get(scene, SETTINGS)
    assert result.cache_hit and second == first
    assert first.read_bytes() == picture.read_bytes()
    assert len(calls(fake)) == 1
    timing = first.with_suffix(".json").name
    assert sorted(p.name for p in (tmp_path / "cache").iterdir()) == sorted([first.name, timing])
    assert second_result_time(cache, scene) > 0


def test_failed_reference_is_not_cached(tmp_path: Path) -> None:
    scene = write_scene(tmp_path / "scene")
    fake = fake_renderer(tmp_path / "bin", "povray", "exit3")
    cache = ReferenceCache(tmp_path / "cache", Renderer((str(fake),), 10), "v")
    _, result = cache.get(scene, SETTINGS)
    assert not result.ok
    assert list((tmp_path / "cache").iterdir()) == []


def second_result_time(cache: ReferenceCache, scene: Path) -> float:
    """The render time a cache hit reports (kept from the render that filled it)."""
    _, result = cache.get(scene, SETTINGS)
    assert result.cache_hit
    return result.seconds
