"""Shared look and deterministic output of the figures (used by the notebooks).

matplotlib is imported inside the functions, so the library itself does not
depend on it.
"""

from __future__ import annotations

from pathlib import Path

from .io import atomic_path

#: Colours of the paper's captions (Figs. 2, 5, 6); Fig. S1 uses its own.
LOAD_COLOURS = {50.0: "red", 200.0: "blue", 600.0: "black"}
INDENTATION_COLOURS = {50.0: "red", 200.0: "green", 600.0: "blue"}


def style():
    """Agg backend (deterministic files; figures appear in notebooks through `save`), the
    project's rc settings; call before making figures."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({
        "figure.dpi": 100, "savefig.dpi": 200, "font.size": 10, "axes.labelsize": 10,
        "legend.fontsize": 8, "axes.spines.top": True, "svg.hashsalt": "poroslide",
        "pdf.fonttype": 42, "image.interpolation": "nearest",
    })
    return plt


def save(fig, png, pdf=None, *, show: bool = True) -> None:
    """Save `fig` as PNG (and PDF) atomically and deterministically (no dates, no software tags).

    In a notebook (an IPython kernel), `show` then displays the saved PNG itself, embedded in
    the cell's output, at the figure's size on screen (``figure.dpi``): the reader sees exactly
    the file ``png``.
    """
    targets = [(png, "png", {"Software": None})]
    if pdf is not None:
        targets.append((pdf, "pdf", {"Creator": None, "Producer": None, "CreationDate": None}))
    for path, fmt, meta in targets:
        with atomic_path(path, suffix=f".{fmt}") as tmp:
            fig.savefig(tmp, format=fmt, metadata=meta, bbox_inches="tight")
    if show:
        _display_png(png, fig)


def _display_png(png, fig) -> None:
    """Display the PNG file in the running IPython kernel, if there is one."""
    try:
        from IPython import get_ipython
    except ImportError:
        return
    if get_ipython() is None:
        return
    import struct

    import matplotlib
    from IPython.display import Image, display

    data = Path(png).read_bytes()
    width_px = struct.unpack(">I", data[16:20])[0]  # PNG IHDR: width, big-endian, at byte 16
    scale = fig.dpi / matplotlib.rcParams["savefig.dpi"] if matplotlib.rcParams["savefig.dpi"] != "figure" else 1
    display(Image(data=data, format="png", width=round(width_px * scale)))


def load_colour(load_mN: float, palette=LOAD_COLOURS) -> str:
    """Colour of a load; loads outside the paper's get grey."""
    return palette.get(float(load_mN), "0.5")


def power_law(x, y):
    """Least-squares fit of log y = log c + k log x; returns (k, c)."""
    import numpy as np

    x, y = np.asarray(x, float), np.asarray(y, float)
    k, logc = np.polyfit(np.log(x), np.log(y), 1)
    return float(k), float(np.exp(logc))


def show_scene(ax, image, pixel: float, *, half: int, bar_um: float = 100.0, fontsize: float = 9,
               arrow=((28, 70), (28, 250)), arrow_lw: float = 2.0):
    """Show a contact image cropped to ±`half` px around its centre, with a scale bar and the
    "substrate motion" arrow (bottom to top, as in the paper's Figs. 3 and 4). Returns the crop."""
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    c = image.shape[0] // 2
    crop = image[c - half:c + half, c - half:c + half]
    ax.imshow(crop, cmap="gray", vmin=0, vmax=4095)
    ax.set_axis_off()
    ax.add_artist(AnchoredSizeBar(ax.transData, bar_um * 1e-6 / pixel, f"{bar_um:g} µm", "lower right",
                                  pad=0.6, color="white", frameon=False, size_vertical=3,
                                  fontproperties={"size": fontsize}))
    (x, y1), (_, y0) = arrow
    ax.annotate("", xy=(x, y1), xytext=(x, y0),
                arrowprops=dict(arrowstyle="-|>", color="white", lw=arrow_lw, mutation_scale=8 * arrow_lw + 2))
    ax.text(x + 16, 0.5 * (y0 + y1), "substrate motion", color="white", rotation=90, ha="center", va="center",
            fontsize=fontsize)
    return crop
