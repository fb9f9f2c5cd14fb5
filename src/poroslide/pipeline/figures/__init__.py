"""The figures: shared look, colours, axes and deterministic output; the notebooks' kit (`nbkit`, `tables`).

Colours and axes follow the data: `load_palette` gives each load of a run its colour (the paper's
caption colours only when the loads are the paper's, `poroslide.paper.LOADS`), `limits` gives axes
that contain the data, and `write_extent` records, per axes, its limits and the range of the data
points drawn in it (the workflow test checks that no point falls outside). The notebooks reach
`style`, `save` and `write_extent` through their shared preamble and finish, `nbkit.start` and
`nbkit.finish`.

matplotlib is imported inside the functions, so the library itself does not depend on it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from poroslide import paper
from poroslide.pipeline.workflow.io import atomic_path

#: The paper's caption colours, in the order of its loads (ascending): Figs. 2, 5, 6 and Fig. S1.
CAPTION_COLOURS = ("red", "blue", "black")
INDENTATION_CAPTION_COLOURS = ("red", "green", "blue")
#: Colours for any other set of loads, in ascending load order (named, so that captions can say them).
OTHER_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
                 "tab:olive", "tab:cyan")


def style():
    """Agg backend (deterministic files; figures appear in notebooks through `save`), the
    project's rc settings; call before making figures."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({
        "figure.dpi": 100, "savefig.dpi": 200, "font.size": 10, "axes.labelsize": 10,
        "legend.fontsize": 8, "axes.spines.top": True, "svg.hashsalt": "poroslide",
        "pdf.fonttype": 3, "image.interpolation": "nearest",  # Type 3: a third of the PDF time of Type 42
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
    saved_dpi = matplotlib.rcParams["savefig.dpi"]
    scale = fig.dpi / saved_dpi if saved_dpi != "figure" else 1
    display(Image(data=data, format="png", width=round(width_px * scale)))


def _mN(loads_mN):
    return tuple(sorted({round(float(x), 9) for x in np.atleast_1d(loads_mN)}))


def load_palette(loads_mN, caption=CAPTION_COLOURS) -> dict:
    """Colour of each load [mN], keys sorted ascending (float load → colour name).

    Where every load is one of the paper's (`poroslide.paper.LOADS`), each gets its colour in the
    paper's caption, `caption`; otherwise `OTHER_COLOURS` in ascending load order (up to 9 loads),
    or evenly spaced colours of viridis beyond that. The same loads always give the same colours.
    """
    loads = _mN(loads_mN)
    caption_of = dict(zip(_mN(np.asarray(paper.LOADS) * 1e3), caption, strict=True))
    if set(loads) <= set(caption_of):
        return {L: caption_of[L] for L in loads}
    if len(loads) <= len(OTHER_COLOURS):
        return dict(zip(loads, OTHER_COLOURS, strict=False))  # the first len(loads) colours
    from matplotlib import colormaps, colors

    cmap = colormaps["viridis"]
    return {L: colors.to_hex(cmap(x)) for L, x in zip(loads, np.linspace(0.0, 0.9, len(loads)), strict=True)}


def load_colour(load_mN: float, palette: dict) -> str:
    """The colour of one load in a palette of `load_palette`."""
    return palette[round(float(load_mN), 9)]

def describe_palette(palette: dict, unit: str = "mN") -> str:
    """The palette in words for a caption: "20 mN (blue), 80 mN (orange) and 300 mN (green)"."""
    parts = [f"{load:g} {unit} ({colour.removeprefix('tab:')})" for load, colour in palette.items()]
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]


def limits(*values, log: bool = False, pad: float = 0.06, include=(),
           min_span: float = 0.0) -> tuple[float, float]:
    """Axis limits that contain every finite value of `values` (and of `include`), with a margin:
    a fraction `pad` of the span on a linear axis, of the span in decades on a log axis. A span
    below `min_span` (in data units; decades on a log axis) is widened to it about its middle, so
    that noise on a constant is not blown up to fill the axis."""
    v = np.concatenate([np.ravel(np.asarray(x, float)) for x in (*values, include)])
    v = v[np.isfinite(v) & ((v > 0) if log else True)]
    if v.size == 0:
        raise ValueError("limits: no finite value to contain" + (" (log axis: none > 0)" if log else ""))
    lo, hi = (np.log10(v.min()), np.log10(v.max())) if log else (v.min(), v.max())
    if hi - lo < min_span:
        lo, hi = 0.5 * (lo + hi) - 0.5 * min_span, 0.5 * (lo + hi) + 0.5 * min_span
    margin = pad * (hi - lo) if hi > lo else (0.1 if log else 0.05 * max(abs(hi), 1e-300))
    lo, hi = lo - margin, hi + margin
    return (float(10**lo), float(10**hi)) if log else (float(lo), float(hi))


def log_ticks(axis, max_decades: float = 2.5) -> None:
    """On a log `axis` (``ax.xaxis``, ``ax.yaxis``) spanning at most `max_decades`, labelled ticks at
    1, 2 and 5 × 10ᵏ (2, 3, 5 and 7 too under one decade) and no minor labels: matplotlib would
    otherwise label every minor tick of a short span, and the labels overlap. Call after the limits."""
    from matplotlib import ticker

    lo, hi = sorted(axis.get_view_interval())
    if axis.get_scale() != "log" or lo <= 0 or np.log10(hi / lo) > max_decades:
        return
    subs = (1.0, 2.0, 5.0) if np.log10(hi / lo) > 1 else (1.0, 2.0, 3.0, 5.0, 7.0)
    axis.set_major_locator(ticker.LogLocator(subs=subs))
    def label(x, _):
        e = int(np.floor(np.log10(x) + 1e-9))
        m = round(x / 10.0**e, 6)
        return f"$10^{{{e}}}$" if m == 1 else f"${m:g}\\times10^{{{e}}}$"

    axis.set_major_formatter(ticker.FuncFormatter(label))
    axis.set_minor_locator(ticker.LogLocator(subs=np.arange(2.0, 10.0).tolist()))
    axis.set_minor_formatter(ticker.NullFormatter())


def scale_bar_um(width_m: float, fraction: float = 0.3) -> float:
    """A round scale-bar length [µm] (1, 2 or 5 × 10^k) of at most `fraction` of a field `width_m` wide."""
    target = fraction * width_m * 1e6
    k = np.floor(np.log10(target))
    return float(max(m * 10**k for m in (1, 2, 5) if m * 10**k <= target))

def _points(ax):
    """x, y of the data points (markers of lines, scatter offsets) drawn in data coordinates, and
    the set of their edge colours (hex)."""
    from matplotlib.colors import to_hex

    xs, ys, colours = [], [], set()
    for line in ax.lines:
        if line.get_marker() in (None, "None", "", " ") or line.get_transform() != ax.transData:
            continue
        xy = np.asarray(line.get_xydata(), float).reshape(-1, 2)
        xs.append(xy[:, 0])
        ys.append(xy[:, 1])
        if len(xy):
            colours.add(to_hex(line.get_markeredgecolor()))
    for coll in ax.collections:
        if not hasattr(coll, "get_offsets") or coll.get_offset_transform() != ax.transData:
            continue
        xy = np.asarray(coll.get_offsets(), float).reshape(-1, 2)
        xs.append(xy[:, 0])
        ys.append(xy[:, 1])
    x = np.concatenate(xs) if xs else np.empty(0)
    y = np.concatenate(ys) if ys else np.empty(0)
    keep = np.isfinite(x) & np.isfinite(y)
    return x[keep], y[keep], sorted(colours)


def _all_axes(fig) -> list:
    """Every axes of `fig`, insets (child axes) included, each once, in drawing order."""
    out, stack, seen = [], list(fig.axes), set()
    while stack:
        ax = stack.pop(0)
        if id(ax) not in seen:
            seen.add(id(ax))
            out.append(ax)
            stack += list(getattr(ax, "child_axes", []))
    return out


def _legends(fig) -> list:
    """(legend, its axes or None for a figure legend) of every legend drawn in `fig`."""
    return [(ax.get_legend(), ax) for ax in _all_axes(fig) if ax.get_legend() is not None] + \
        [(leg, None) for leg in fig.legends]


def _renderer(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def legend_overlaps(fig, ax, renderer=None) -> int:
    """How many data points of `ax` (markers and scatter offsets, `_points`) fall, at their display
    position, inside the bounding box of a legend of `fig` (any axes' or the figure's): points hidden
    under a legend. Draws the figure first unless a `renderer` of its last draw is given."""
    renderer = renderer or _renderer(fig)
    x, y, _ = _points(ax)
    if x.size == 0:
        return 0
    xy = ax.transData.transform(np.column_stack([x, y]))
    hidden = np.zeros(len(xy), bool)
    for leg, _ in _legends(fig):
        if leg.get_visible():
            b = leg.get_window_extent(renderer)
            hidden |= (xy[:, 0] >= b.x0) & (xy[:, 0] <= b.x1) & (xy[:, 1] >= b.y0) & (xy[:, 1] <= b.y1)
    return int(hidden.sum())


#: Where `place_legends` tries a legend that hides data points, in order, before putting it outside.
LEGEND_LOCATIONS = ("best", "upper right", "upper left", "lower left", "lower right", "center right",
                    "center left", "upper center", "lower center")


def _placements(ax, leg):
    """The places `place_legends` tries, in order: (loc, bbox_to_anchor in axes fraction or None,
    columns): every corner in one column, then in two, then above the axes in up to three columns,
    then right of it in one."""
    n = len(leg.get_texts())
    inside = [(loc, None, cols) for cols in sorted({1, min(2, n)}) for loc in LEGEND_LOCATIONS]
    return inside + [("lower center", (0.5, 1.01), min(3, n)), ("upper left", (1.02, 1.0), 1)]


def place_legends(fig, relayout=lambda: None) -> int:
    """Move every axes legend that hides data points (`legend_overlaps`) to the first place of
    `_placements` where no point of the figure is hidden: a corner inside its axes (one column, then
    two), else above the axes, else right of it; `relayout` (e.g. ``fig.tight_layout``) runs after a
    move outside the axes. Returns the points still hidden (0 unless the figure has no room anywhere).

    The figure is drawn once, and again only after a move outside the axes: a legend inside its axes
    does not move the axes (nor the points), and its box at a new place comes from the renderer of that
    draw (`Legend.get_window_extent` lays the legend out itself)."""
    renderer = _renderer(fig)

    def hidden():
        return sum(legend_overlaps(fig, ax, renderer) for ax in _all_axes(fig))

    count = hidden()
    for leg, ax in _legends(fig):
        if count == 0:
            break
        if ax is None:
            continue
        for loc, anchor, cols in _placements(ax, leg):
            leg = _relegend(ax, leg, loc, anchor, cols)
            if anchor is not None:  # outside the axes: the layout, and so every point, moves
                relayout()
                renderer = _renderer(fig)
            count = hidden()
            if count == 0:
                break
    return count


def _relegend(ax, leg, loc, anchor, cols):
    """`leg` drawn again in `ax` at `loc` (anchored at `anchor`, axes fraction) in `cols` columns, with
    its entries, frame and font size: a legend's columns are laid out once, when it is made."""
    texts = leg.get_texts()
    return ax.legend(handles=list(leg.legend_handles), labels=[t.get_text() for t in texts], loc=loc,
                     bbox_to_anchor=anchor, ncols=cols, frameon=leg.get_frame_on(),
                     fontsize=texts[0].get_fontsize() if texts else None)


def extent(fig) -> list[dict]:
    """Per axes of `fig` (insets included; axes without data points left out): its limits, scales,
    the number, range and colours of the data points drawn in it, how many fall outside the limits,
    and how many are hidden under a legend (`legend_overlaps`, at the figure's last layout)."""
    out: list[dict] = []
    renderer = _renderer(fig)
    for ax in _all_axes(fig):
        x, y, colours = _points(ax)
        if x.size == 0:
            continue
        (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
        tol = lambda a, b: 1e-9 * max(abs(a), abs(b))  # noqa: E731
        outside = ((x < x0 - tol(x0, x1)) | (x > x1 + tol(x0, x1))
                   | (y < y0 - tol(y0, y1)) | (y > y1 + tol(y0, y1)))
        out.append(dict(label=ax.get_label() or ax.get_title() or f"axes {len(out)}", xscale=ax.get_xscale(),
                        yscale=ax.get_yscale(), xlim=[float(x0), float(x1)], ylim=[float(y0), float(y1)],
                        n_points=int(x.size), x_range=[float(x.min()), float(x.max())],
                        y_range=[float(y.min()), float(y.max())], n_outside=int(outside.sum()),
                        colours=colours,
                        legend_overlaps=legend_overlaps(fig, ax, renderer)))
    return out


def write_extent(fig, path) -> list[dict]:
    """Write `extent(fig)` as JSON beside the figure (atomically); returns it."""
    ext = extent(fig)
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(ext, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return ext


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
                arrowprops=dict(arrowstyle="-|>", color="white", lw=arrow_lw,
                                mutation_scale=8 * arrow_lw + 2))
    ax.text(x + 16, 0.5 * (y0 + y1), "substrate motion", color="white", rotation=90, ha="center", va="center",
            fontsize=fontsize)
    return crop
