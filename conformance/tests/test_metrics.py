"""The image scores: identical images are perfect, visible damage is caught."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conformance.defaults import DEFAULT_SSIM, DEFAULT_WORST_BLOCK
from conformance.metrics import compare, compare_full, load_rgb, save_rgb, worst_block
from conformance.tests.fakes import pattern_image


def test_identical_images_score_one() -> None:
    image = pattern_image()
    m = compare(image, image.copy())
    assert m.ssim == pytest.approx(1.0, abs=1e-12)
    assert m.worst_block_ssim == pytest.approx(1.0, abs=1e-12)
    assert m.pct_off == 0.0
    assert m.mae == 0.0
    assert m.flip == 0.0


def test_noise_falls_below_both_thresholds() -> None:
    image = pattern_image(160, 120)
    noise = np.random.default_rng(7).normal(0.0, 0.05, image.shape).astype(np.float32)
    m = compare(image, np.clip(image + noise, 0.0, 1.0))
    assert m.ssim < DEFAULT_SSIM
    assert m.worst_block_ssim < DEFAULT_WORST_BLOCK
    assert m.flip > 0.01


def test_maps_have_the_image_shape() -> None:
    image = pattern_image()
    full = compare_full(image, np.roll(image, 2, axis=0))
    assert full.ssim_map.shape == image.shape[:2]
    assert full.flip_map.shape == image.shape
    assert full.ssim_map.min() < 0.9 and full.metrics.flip > 0.0


def test_shifted_image_falls_below_threshold() -> None:
    image = pattern_image()
    shifted = np.roll(image, 1, axis=1)
    m = compare(image, shifted)
    assert m.ssim < DEFAULT_SSIM
    assert m.pct_off > 5.0
    assert m.mae > 0.0


def test_local_damage_shows_in_worst_block_even_when_mean_is_high() -> None:
    image = pattern_image(320, 240)
    damaged = image.copy()
    damaged[40:48, 80:88] = 1.0 - damaged[40:48, 80:88]
    m = compare(image, damaged)
    assert m.ssim > 0.99
    assert m.worst_block_ssim < 0.5
    assert m.pct_off == pytest.approx(100.0 * 64 / (320 * 240))


def test_two_step_differences_are_not_counted_as_off() -> None:
    image = pattern_image()
    nudged = np.clip(image + np.float32(2.0 / 255.0), 0.0, 1.0)
    assert compare(image, nudged).pct_off == 0.0
    nudged = np.clip(image + np.float32(3.0 / 255.0), 0.0, 1.0)
    assert compare(image, nudged).pct_off > 50.0


def test_size_mismatch_is_an_error() -> None:
    with pytest.raises(ValueError, match="sizes differ"):
        compare(pattern_image(64, 48), pattern_image(48, 64))


def test_worst_block_counts_partial_edge_tiles() -> None:
    ssim_map = np.ones((10, 10))
    ssim_map[9, 9] = 0.0
    assert worst_block(ssim_map) == pytest.approx(0.75)


def test_png_round_trip_keeps_8_bit_values(tmp_path: Path) -> None:
    image = pattern_image()
    save_rgb(tmp_path / "p.png", image)
    loaded = load_rgb(tmp_path / "p.png")
    assert loaded.shape == image.shape
    assert np.allclose(loaded, image, atol=1e-6)
