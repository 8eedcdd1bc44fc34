"""Tests for repro.plotting's axis policy: printed ranges never flatten or clip our data."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.plotting import FILL, MARGIN, _apply_limits


def limits(values: np.ndarray, printed: tuple[float, float]) -> tuple[tuple[float, float], list[str]]:
    """The x limits _apply_limits sets for ``values`` against the printed range, and its notes."""
    fig, ax = plt.subplots()
    ax.plot(values, values)
    notes: list[str] = []
    _apply_limits(ax, "x", printed, values, notes, "panel 1")
    lim = ax.get_xlim()
    plt.close(fig)
    return (float(lim[0]), float(lim[1])), notes


def test_data_inside_keep_the_printed_range() -> None:
    """Data that fill the printed range and stay inside it get exactly the printed axis."""
    lim, notes = limits(np.linspace(-0.1, 0.05, 50), (-0.2, 0.1))
    assert_allclose(lim, (-0.2, 0.1), rtol=0, atol=1e-15)
    assert notes == []


def test_data_on_a_printed_bound_keep_a_margin() -> None:
    """fig7's circle reaches the printed x = 0.1 m: the axis extends by MARGIN of the data's span."""
    lim, notes = limits(np.linspace(-0.1, 0.1, 50), (-0.2, 0.1))
    assert_allclose(lim, (-0.2, 0.1 + MARGIN * 0.2), rtol=1e-12)
    assert notes == []


def test_flat_data_get_their_own_scale_and_a_note() -> None:
    """Data spanning less than FILL of the printed range are drawn on their own scale, with a note."""
    values = np.linspace(-1.0, 1.0, 50)
    assert 2.0 < FILL * 80.0
    lim, notes = limits(values, (-40.0, 40.0))
    assert lim[1] - lim[0] < 3.0
    assert len(notes) == 1 and "[-40, 40]" in notes[0]


def test_palette_keeps_every_colour_close_to_the_drawing() -> None:
    """The palette image of a drawing with many colours (antialiased lines of the ten default colours, a
    colour map, text; 4507 colours): no pixel further from the drawing than under median cut, the route
    it replaced (50 against 70 of 255 here), the mean within 5 (1.95), and a plot's white and black kept
    within 2."""
    import matplotlib.pyplot as plt
    from PIL import Image

    from repro.plotting import palette_png

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(8.0, 3.5))
    t = np.linspace(0.0, 10.0, 2000)
    for k in range(10):
        ax.plot(t, np.sin(t + 0.3 * k) + 0.1 * k, label=f"line {k}")
    ax.legend(fontsize=6)
    bx.imshow(np.outer(np.linspace(0.0, 1.0, 64), np.linspace(1.0, 0.0, 64)), cmap="viridis")
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[..., :3]
    plt.close(fig)
    drawn = Image.fromarray(np.ascontiguousarray(rgb))
    back = np.asarray(palette_png(drawn).convert("RGB"), dtype=int)
    error = np.abs(back - rgb.astype(int)).max(axis=2)
    assert len(drawn.getcolors(1 << 24)) > 1000  # the case needs a palette to lose something
    median_cut = np.abs(np.asarray(drawn.quantize(256).convert("RGB"), dtype=int) - rgb.astype(int)).max(axis=2)
    assert error.max() <= median_cut.max() and error.mean() <= 5.0
    white, black = (rgb == 255).all(axis=2), (rgb == 0).all(axis=2)
    assert error[white].max() <= 2 and (not black.any() or error[black].max() <= 2)


@pytest.mark.parametrize("size, dpi", [((6.4, 4.8), 110), ((7.3, 5.15), 110), ((15.98, 9.21), 100), ((8.33, 6.1), 100)])
def test_png_is_a_deterministic_palette_image_of_the_drawing(tmp_path, size, dpi) -> None:  # noqa: ANN001
    """write_png gives the same bytes for the same drawing, at most 256 colours, and the bytes of
    matplotlib's own PNG of it reduced to a palette (the route write_png replaced: the raw pixels it hands
    to Pillow are those of the PNG, also on a canvas whose size in pixels is truncated)."""
    import matplotlib.pyplot as plt
    from PIL import Image

    from repro.plotting import PNG_COMPRESS_LEVEL, palette_png, write_png

    fig, ax = plt.subplots(figsize=size)
    ax.plot([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], label="a")
    ax.legend()
    write_png(fig, tmp_path / "a.png", dpi=dpi)
    write_png(fig, tmp_path / "b.png", dpi=dpi)
    fig.savefig(tmp_path / "full.png", dpi=dpi)
    plt.close(fig)
    with Image.open(tmp_path / "full.png") as full:
        palette_png(full.convert("RGB")).save(tmp_path / "c.png", format="PNG", compress_level=PNG_COMPRESS_LEVEL)
    a = (tmp_path / "a.png").read_bytes()
    assert a == (tmp_path / "b.png").read_bytes() == (tmp_path / "c.png").read_bytes()
    with Image.open(tmp_path / "a.png") as image:
        assert image.mode == "P" and len(image.getcolors(256) or []) <= 256
        assert image.size == Image.open(tmp_path / "full.png").size
