"""Shared fixtures: a tiny scene on disk and suites built from fake renderers."""

from __future__ import annotations

from pathlib import Path

import pytest

from conformance.cache import ReferenceCache
from conformance.evaluate import Suite
from conformance.manifest import Scene
from conformance.metrics import save_rgb
from conformance.render import Renderer
from conformance.tests.fakes import fake_renderer, pattern_image

TINY_SCENE = """#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <3, 5, -4> color White }
plane { y, 0 pigment { checker color White color rgb 0.3 } }
sphere { <0, 0.6, 0>, 0.6 pigment { color Red } finish { phong 0.5 } }
"""


@pytest.fixture
def tiny_scene(tmp_path: Path) -> Scene:
    path = tmp_path / "scenes" / "tiny.pov"
    path.parent.mkdir()
    path.write_text(TINY_SCENE, encoding="utf-8")
    return Scene(name="tiny", path=path, size=(64, 48), in_manifest=True)


@pytest.fixture
def picture(tmp_path: Path) -> Path:
    """A 64×48 PNG that the fake renderers hand out as their render."""
    path = tmp_path / "picture.png"
    save_rgb(path, pattern_image())
    return path


def fake_suite(tmp_path: Path, reference: str | Path, candidate: str | Path) -> Suite:
    """A suite whose reference and candidate are fakes acting out the given behaviours."""
    bin_dir = tmp_path / "bin"
    ref = Renderer((str(fake_renderer(bin_dir, "povray", reference)),), timeout=10)
    cand = Renderer((str(fake_renderer(bin_dir, "povrs", candidate)),), timeout=10)
    return Suite(ReferenceCache(tmp_path / "cache", ref, "POV-Ray fake"), cand)
