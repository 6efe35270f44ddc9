"""Reading warnings out of a renderer's console, and telling the unsupported ones."""

from __future__ import annotations

from conformance.diagnostics import is_unsupported, unsupported, warnings_in

RUSTC_STYLE = """\
warning: The 'blob' object is not supported yet; it is left out.
  ┌─ scene.pov:12:1
  │
12 │ blob { threshold 0.5 }
warning: Camera vectors are not perpendicular. Making look_at the last statement may help.
error: Expected 'numeric expression', ; found instead
"""

POV_STYLE = """\
File 'scene.pov' line 4: Parse Warning: 'area_illumination' is not supported yet;
 ignored.
Possible Parse Error: Cannot find file 'x.inc', even after trying to append file type
 extension.
Render Warning: turbulence is not supported by the renderer; ignored
"""


def test_rustc_style_warnings_are_found() -> None:
    assert warnings_in(RUSTC_STYLE) == (
        "The 'blob' object is not supported yet; it is left out.",
        "Camera vectors are not perpendicular. Making look_at the last statement may help.",
    )


def test_pov_style_warnings_are_found_and_unwrapped() -> None:
    assert warnings_in(POV_STYLE) == (
        "'area_illumination' is not supported yet; ignored.",
        "Cannot find file 'x.inc', even after trying to append file type extension.",
        "turbulence is not supported by the renderer; ignored",
    )


def test_unsupported_feature_warnings_are_told_apart() -> None:
    assert is_unsupported("The 'blob' object is not supported yet; it is left out.")
    assert is_unsupported("FEATURE is not supported by povrs; ignored.")
    assert is_unsupported("Interpolated mesh2 textures are not supported yet; the first is used.")
    assert is_unsupported("unsupported camera type")
    assert not is_unsupported("Camera vectors are not perpendicular.")
    assert not is_unsupported("Divide by zero.")
    assert unsupported(warnings_in(RUSTC_STYLE)) == (
        "The 'blob' object is not supported yet; it is left out.",
    )
