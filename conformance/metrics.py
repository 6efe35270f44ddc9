"""Image comparison: SSIM as scikit-image computes it, NVIDIA's FLIP, and statistics that
point at where and how badly two renders differ.

SSIM settings (fixed, so that every machine computes the same score): float64 RGB in
[0, 1], ``channel_axis=-1``, ``data_range=1.0``, ``gaussian_weights=True``, ``sigma=1.5``,
``use_sample_covariance=False`` — the settings of Wang et al. 2004. The worst-block score
is the lowest mean of that SSIM map over 8×8 tiles (the SPEC CPU2017 511.povray_r rule
passes a render when every block is above 0.996). FLIP is ``flip_evaluator.evaluate`` in
LDR mode with its default viewing conditions (67 pixels per degree).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

import flip_evaluator as flip
import numpy as np
import OpenImageIO as oiio
from numpy.typing import NDArray
from skimage.metrics import structural_similarity

Image = NDArray[np.float32]

BLOCK = 8
# A pixel counts as "off" when some channel differs by more than this many 8-bit steps;
# the half step absorbs float rounding of values that are exactly k/255.
OFF_STEPS = 2.5
# The report's difference image multiplies the absolute difference by this.
DIFF_GAIN = 8.0

SSIM_SETTINGS = {
    "channel_axis": -1,
    "data_range": 1.0,
    "gaussian_weights": True,
    "sigma": 1.5,
    "use_sample_covariance": False,
}


class ImageError(Exception):
    """An image could not be read."""


@dataclass(frozen=True)
class Metrics:
    ssim: float
    worst_block_ssim: float
    pct_off: float
    mae: float
    flip: float

    def summary(self) -> str:
        return (
            f"ssim {self.ssim:.4f}  worst8x8 {self.worst_block_ssim:.3f}  "
            f"off>2 {self.pct_off:5.2f}%  mae {self.mae:.4f}  flip {self.flip:.4f}"
        )

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class Comparison:
    """The scores plus the per-pixel maps they came from, for the report's pictures."""

    metrics: Metrics
    ssim_map: NDArray[np.float64]
    flip_map: Image


def load_rgb(path: Path) -> Image:
    """``path`` as an H×W×3 float array in [0, 1] (alpha dropped, grey spread to RGB)."""
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise ImageError(f"cannot read {path}: {oiio.geterror()}")
    try:
        pixels = inp.read_image("float")
    finally:
        inp.close()
    if pixels is None:
        raise ImageError(f"cannot decode {path}: {oiio.geterror()}")
    pixels = np.asarray(pixels, dtype=np.float32)
    if pixels.ndim == 2:
        pixels = pixels[:, :, np.newaxis]
    if pixels.shape[2] < 3:
        pixels = np.repeat(pixels[:, :, :1], 3, axis=2)
    return np.ascontiguousarray(pixels[:, :, :3])


def compare_full(reference: Image, candidate: Image) -> Comparison:
    """Score ``candidate`` against ``reference``; both H×W×3 in [0, 1], same size."""
    if reference.shape != candidate.shape:
        raise ValueError(f"image sizes differ: {reference.shape} vs {candidate.shape}")
    # float64 so that the score does not depend on float32 rounding in the filters.
    ref, cand = reference.astype(np.float64), candidate.astype(np.float64)
    mean, ssim_map = structural_similarity(ref, cand, full=True, **SSIM_SETTINGS)
    diff = np.abs(ref - cand)
    off = (diff * 255.0 > OFF_STEPS).any(axis=2)
    flip_map, flip_mean = flip_error(reference, candidate)
    grey_ssim = ssim_map.mean(axis=2)
    metrics = Metrics(
        ssim=float(mean),
        worst_block_ssim=worst_block(grey_ssim),
        pct_off=100.0 * float(off.mean()),
        mae=float(diff.mean()),
        flip=flip_mean,
    )
    return Comparison(metrics, grey_ssim, flip_map)


def compare(reference: Image, candidate: Image) -> Metrics:
    """Just the scores of :func:`compare_full`."""
    return compare_full(reference, candidate).metrics


def flip_error(reference: Image, candidate: Image) -> tuple[Image, float]:
    """FLIP's magma-coloured error map and its mean error (0 = identical)."""
    ref = np.ascontiguousarray(np.clip(reference, 0.0, 1.0), dtype=np.float32)
    cand = np.ascontiguousarray(np.clip(candidate, 0.0, 1.0), dtype=np.float32)
    error_map, mean, _ = flip.evaluate(ref, cand, "LDR", applyMagma=True)
    return np.asarray(error_map, dtype=np.float32), float(mean)


def worst_block(ssim_map: NDArray[np.float64], block: int = BLOCK) -> float:
    """The lowest mean SSIM over the ``block``×``block`` tiles of the map; partial
    tiles at the right and bottom edges count as tiles too."""
    height, width = ssim_map.shape
    worst = 1.0
    for y in range(0, height, block):
        for x in range(0, width, block):
            worst = min(worst, float(ssim_map[y : y + block, x : x + block].mean()))
    return worst


def difference_image(reference: Image, candidate: Image, gain: float = DIFF_GAIN) -> Image:
    """Absolute difference, amplified so small errors show up when viewed."""
    return np.clip(np.abs(reference - candidate) * gain, 0.0, 1.0).astype(np.float32)


def ssim_image(ssim_map: NDArray[np.float64]) -> Image:
    """The SSIM map as a grey picture: white where the images agree, black where SSIM ≤ 0."""
    grey = np.clip(ssim_map, 0.0, 1.0).astype(np.float32)
    return np.repeat(grey[:, :, np.newaxis], 3, axis=2)


def save_rgb(path: Path, pixels: Image) -> None:
    """Write an H×W×3 float image as 8-bit PNG (or whatever ``path``'s suffix says)."""
    height, width, channels = pixels.shape
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        raise ImageError(f"cannot write {path}: {oiio.geterror()}")
    try:
        if not out.open(str(path), oiio.ImageSpec(width, height, channels, oiio.UINT8)):
            raise ImageError(f"cannot write {path}: {out.geterror()}")
        out.write_image(np.ascontiguousarray(pixels, dtype=np.float32))
    finally:
        out.close()
