"""What a written figure holds, for the tests: its pixels and the data it was drawn from.

A file size says only that something was written. These checks fail on a figure of the
wrong size, a blank one, one missing a colour the code draws with, or (kept_figures)
one whose axes do not carry the data the plotting function was given.
"""
import contextlib

import numpy as np

# matplotlib's default cycle, as the plotting code names them ("C0", "tab:blue", ...)
TAB_BLUE = (31, 119, 180)
TAB_RED = (214, 39, 40)


def png_pixels(path) -> np.ndarray:
    """The PNG as an (height, width, 3) array of 0-255 RGB values."""
    from PIL import Image
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def assert_figure_png(path, figsize_in, dpi, colours=(), min_colours=32) -> np.ndarray:
    """The PNG at `path` is figsize_in (inches) at dpi, not blank, and holds every RGB
    colour of `colours` (within 12 per channel, at least 20 pixels of each)."""
    px = png_pixels(path)
    want = (round(figsize_in[1] * dpi), round(figsize_in[0] * dpi))
    assert px.shape[:2] == want, f"{path}: {px.shape[1]}x{px.shape[0]} px, asked for " \
                                 f"{want[1]}x{want[0]}"
    distinct = len(np.unique(px.reshape(-1, 3), axis=0))
    assert distinct > min_colours, f"{path}: only {distinct} distinct colours"
    ink = float((px.min(axis=2) < 200).mean())
    assert 0.005 < ink < 0.95, f"{path}: {ink:.3%} of the pixels are not white"
    for rgb in colours:
        n = int((np.abs(px.astype(int) - rgb).max(axis=2) <= 12).sum())
        assert n >= 20, f"{path}: {n} pixels of the colour {rgb}"
    return px


@contextlib.contextmanager
def kept_figures():
    """The figures the code under test closes with pyplot.close, kept open for the
    test to read inside the block (and closed after it)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure
    real_close, kept = plt.close, []

    def keep(fig=None):   # close("all") (matplotlib.use calls it) closes nothing here
        if isinstance(fig, Figure):
            kept.append(fig)
    plt.close = keep
    try:
        yield kept
    finally:
        plt.close = real_close
        for fig in kept:
            real_close(fig)
