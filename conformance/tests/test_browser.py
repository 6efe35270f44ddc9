"""The HTML report in a real browser: headless Chromium (Debian's ``chromium`` package,
which tools/test installs) loads the page offline, the script builds the scene view,
every picture loads, and a screenshot is kept in conformance/.cache/browser/."""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from conformance import defaults
from conformance.cli import main
from conformance.metrics import save_rgb
from conformance.tests.conftest import TINY_SCENE
from conformance.tests.fakes import fake_renderer, pattern_image

SCREENSHOT = defaults.PACKAGE_DIR / ".cache" / "browser" / "report.png"
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--virtual-time-budget=10000",
]


class Images(HTMLParser):
    """Collects each <img>'s attributes and the scene rows of the live DOM."""

    def __init__(self) -> None:
        super().__init__()
        self.images: list[dict[str, str | None]] = []
        self.rows = 0

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        attributes = dict(attrs)
        if tag == "img":
            self.images.append(attributes)
        elif tag == "tr" and "scene" in (attributes.get("class") or "").split():
            self.rows += 1


def chromium(*args: str) -> subprocess.CompletedProcess[str]:
    exe = shutil.which("chromium")
    if exe is None:
        pytest.fail("Chromium is missing: apt-get install chromium (tools/test does)")
    with tempfile.TemporaryDirectory(prefix="povrs-chromium-") as profile:
        return subprocess.run(
            [exe, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", *args],
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )


@pytest.fixture
def report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A report of two scenes from fake renderers: the candidate draws a damaged picture
    and warns about an unsupported feature."""
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    entries = []
    for name in ("ball", "box"):
        (corpus / f"{name}.pov").write_text(TINY_SCENE)
        entries.append(f'[scenes.{name}]\npath = "{name}.pov"\nsize = "64x48"\n')
    (corpus / "manifest.toml").write_text("\n".join(entries))
    picture, damaged = tmp_path / "picture.png", tmp_path / "damaged.png"
    save_rgb(picture, pattern_image())
    broken = pattern_image()
    broken[8:24, 8:40] = np.float32(1.0)
    save_rgb(damaged, broken)
    povray = fake_renderer(tmp_path / "bin", "povray", picture)
    candidate = fake_renderer(tmp_path / "cand", "povrs", f"unsupported:{damaged}")
    monkeypatch.setenv("PATH", f"{povray.parent}:/usr/bin:/bin")
    out = tmp_path / "report"
    args = ["run", "--manifest", str(corpus / "manifest.toml"), "--cache", str(tmp_path / "c")]
    assert main([*args, "--candidate", str(candidate), "--report", str(out)]) == 1
    return out / "index.html"


def test_report_loads_in_headless_chromium(report: Path) -> None:
    url = f"{report.as_uri()}#scene=ball"
    dom = chromium("--dump-dom", url)
    assert dom.returncode == 0, dom.stderr[-2000:]
    parsed = Images()
    parsed.feed(dom.stdout)
    assert parsed.rows == 2, "the table should have one row per scene"
    view = [i for i in parsed.images if i.get("data-kind")]
    assert [i["data-kind"] for i in view] == [
        "reference",
        "candidate",
        "difference",
        "ssim",
        "flip",
    ], "opening #scene=ball shows the five pictures"
    figures = [
        i for i in parsed.images if i.get("src", "").endswith(("_distribution.png", "_ratio.png"))
    ]
    assert len(figures) == 2
    states = {i.get("src"): i.get("data-state") for i in [*view, *figures]}
    assert set(states.values()) == {"loaded"}, states
    assert re.search(r"swap POV-Ray", dom.stdout)
    assert "povrs warnings" in dom.stdout and "not supported yet" in dom.stdout

    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    SCREENSHOT.unlink(missing_ok=True)
    shot = chromium(f"--screenshot={SCREENSHOT}", "--window-size=1280,1100", url)
    assert shot.returncode == 0, shot.stderr[-2000:]
    assert SCREENSHOT.is_file() and SCREENSHOT.stat().st_size > 10_000
    print(f"screenshot: {SCREENSHOT}")
