"""What a written figure must be, from how it was drawn: a PNG of figsize x dpi pixels with the colours
of the lines drawn on it (a blank, cropped or wrongly scaled figure fails), instead of a file size."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import to_rgb

SAVE_DPI = 110  # experiments.analysis.outputs.save_figure's default


def assert_png_figure(path, figsize_in, colours, dpi: int = SAVE_DPI, min_pixels: int = 40) -> None:
    """`path` is a PNG of round(figsize x dpi) pixels holding at least `min_pixels` pixels of each of
    `colours` (matplotlib colour names, drawn opaque) within 8 of 255 in every channel. 40 pixels is
    2-3 cm of a 1 pt line at 110 dpi, against the hundreds each line of these plots leaves."""
    from PIL import Image

    with Image.open(path) as im:
        assert im.format == "PNG", path
        w, h = (round(x * dpi) for x in figsize_in)
        assert im.size == (w, h), (path, im.size, (w, h))
        rgb = np.asarray(im.convert("RGB"), dtype=int)
    assert np.mean(np.all(rgb > 250, axis=2)) > 0.3, path  # a figure on a white ground, not all ink
    for c in colours:
        target = np.array([round(255 * v) for v in to_rgb(c)])
        n = int(np.sum(np.all(np.abs(rgb - target) <= 8, axis=2)))
        assert n >= min_pixels, (path, c, n)
