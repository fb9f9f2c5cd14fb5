"""Figures follow the data: colours over the data's loads, axes that contain the data, scenes chosen
from the data; end to end, a real-data run on another set-up (conftest's `other_run`: the set-up
``real-above-5loads`` of tests/setups.py)."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from poroslide import paper  # noqa: E402
from poroslide.material import Material  # noqa: E402
from poroslide.pipeline import figures  # noqa: E402
from poroslide.pipeline.derived.scene_choice import choose_scenes, trailing_min_pressure  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
loads = st.lists(st.floats(0.1, 5000.0, allow_nan=False), min_size=1, max_size=15, unique=True)


def test_paper_loads_get_the_captions_colours():
    mN = [1e3 * F for F in paper.LOADS]
    assert list(figures.load_palette(mN).values()) == list(figures.CAPTION_COLOURS)
    assert list(figures.load_palette(mN[::-1], caption=figures.INDENTATION_CAPTION_COLOURS).values()) == \
        list(figures.INDENTATION_CAPTION_COLOURS)
    # some of the paper's loads keep their colours; any other load makes it another set-up
    assert figures.load_palette([mN[0], mN[2]]) == {mN[0]: "red", mN[2]: "black"}
    assert not set(figures.load_palette(mN + [1000.0]).values()) & set(figures.CAPTION_COLOURS)


@given(loads)
@settings(max_examples=60, deadline=None)
def test_palette_covers_any_loads_deterministically_with_distinct_colours(values):
    palette = figures.load_palette(values)
    assert list(palette) == sorted({round(v, 9) for v in values})
    assert len(set(palette.values())) == len(palette)  # no two loads share a colour, none is grey
    assert figures.load_palette(values[::-1]) == palette
    for v in values:
        assert figures.load_colour(v, palette) == palette[round(v, 9)]
    text = figures.describe_palette(palette)
    assert all(f"{L:g} mN" in text for L in palette)


@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=1, max_size=50))
def test_linear_limits_contain_the_data(values):
    lo, hi = figures.limits(values)
    assert lo < hi and lo <= min(values) and max(values) <= hi


@given(st.lists(st.floats(1e-12, 1e12), min_size=1, max_size=50), st.floats(0.0, 3.0))
def test_log_limits_contain_the_data_and_keep_a_minimum_span(values, span):
    lo, hi = figures.limits(values, log=True, min_span=span)
    assert 0 < lo <= min(values) and max(values) <= hi
    assert np.log10(hi / lo) >= span * (1 - 1e-9)


def test_limits_refuse_data_without_a_finite_value():
    with pytest.raises(ValueError, match="no finite value"):
        figures.limits([np.nan, -1.0], log=True)


def test_extent_counts_points_outside_and_ignores_curves_and_annotations():
    fig, ax = plt.subplots()
    ax.plot([1, 2, 3], [1, 2, 3], "o", color="tab:blue")
    ax.plot([0, 10], [0, 10], "-")                       # a curve: not data points
    ax.annotate("", xy=(50, 50), xytext=(60, 60))       # not data either
    ins = ax.inset_axes([0.1, 0.1, 0.3, 0.3])
    ins.plot([5.0], [5.0], "s", color="red")
    ax.set_xlim(0.5, 2.5)
    ins.set_xlim(0, 10), ins.set_ylim(0, 10)
    ext = figures.extent(fig)
    plt.close(fig)
    main, inset = ext
    assert main["n_points"] == 3 and main["n_outside"] == 1 and main["colours"] == ["#1f77b4"]
    assert inset["n_points"] == 1 and inset["n_outside"] == 0 and inset["colours"] == ["#ff0000"]


def test_legend_overlaps_counts_the_points_under_a_legend_and_place_legends_clears_them():
    """A legend put over a cloud of points hides some (counted at their display position); moved by
    `place_legends` it hides none, and the extent record says so."""
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.linspace(0.05, 0.95, 10)
    ax.plot(*np.meshgrid(x, x[5:]), "o", color="tab:blue")  # the top half of the axes full of points
    ax.plot([], [], "o", label="a fairly long legend entry")
    ax.set_xlim(0, 1), ax.set_ylim(0, 1)
    ax.legend(loc="upper right")
    fig.tight_layout()
    hidden = figures.legend_overlaps(fig, ax)
    assert hidden > 0
    # by hand: the points whose display position is inside the legend's box
    renderer = fig.canvas.get_renderer()
    box = ax.get_legend().get_window_extent(renderer)
    xy = ax.transData.transform(np.column_stack([g.ravel() for g in np.meshgrid(x, x[5:])]))
    assert hidden == int(np.sum([box.contains(*p) for p in xy]))
    assert figures.place_legends(fig, fig.tight_layout) == 0
    assert figures.extent(fig)[0]["legend_overlaps"] == 0
    plt.close(fig)


def test_place_legends_goes_outside_when_no_corner_is_free():
    fig, ax = plt.subplots(figsize=(3, 3))
    g = np.linspace(0.02, 0.98, 25)
    ax.plot(*np.meshgrid(g, g), "o", ms=2, color="k")  # points everywhere
    ax.plot([], [], "o", label="entry")
    ax.set_xlim(0, 1), ax.set_ylim(0, 1)
    ax.legend()
    assert figures.place_legends(fig, fig.tight_layout) == 0
    box, frame = ax.get_legend().get_window_extent(fig.canvas.get_renderer()), ax.get_window_extent()
    assert box.y0 >= frame.y1 or box.x0 >= frame.x1  # outside the axes: above (tried first) or right of them
    plt.close(fig)


def test_log_ticks_label_one_two_five_on_a_short_span():
    fig, ax = plt.subplots()
    ax.loglog([2e-4, 5e-3], [1, 10], "o")
    ax.set_xlim(1.6e-4, 6.2e-3)
    figures.log_ticks(ax.xaxis)
    fig.canvas.draw()
    lo, hi = ax.get_xlim()
    labelled = [t.get_position()[0] for t in ax.xaxis.get_ticklabels()
                if t.get_text() and lo <= t.get_position()[0] <= hi]
    expected = [m * 10.0**e for e in range(-4, -2) for m in (1, 2, 5) if lo <= m * 10.0**e <= hi]
    np.testing.assert_allclose(sorted(labelled), expected, rtol=1e-12)  # tick positions: a rounding or two
    assert not [t for t in ax.xaxis.get_ticklabels(minor=True) if t.get_text()]
    plt.close(fig)


@given(st.floats(1e-5, 1e-1))
def test_scale_bar_is_round_and_fits(width):
    bar = figures.scale_bar_um(width)
    mantissa = bar / 10 ** np.floor(np.log10(bar))
    assert min(abs(mantissa - m) for m in (1, 2, 5)) < 1e-9
    assert bar <= 0.3 * width * 1e6 < 2.5 * bar + 1e-9


def test_scenes_are_chosen_from_the_data_unless_the_config_fixes_them():
    m = Material(**paper.MATERIAL)
    v = [0.001, 0.01, 0.05, 0.1, 1.0]
    friction = pd.DataFrame([dict(load_mN=L, v_mm_s=x) for L in (30.0, 450.0) for x in v])
    c = choose_scenes(friction, m, settings={}, cavitation_loads_mN=[1000.0], cavitation_Pa=6e6)
    assert (c["contact_low"]["load_mN"], c["contact_low"]["v_mm_s"]) == (450.0, 0.001)
    assert (c["contact_high"]["load_mN"], c["contact_high"]["v_mm_s"]) == (450.0, 1.0)
    p = {x: trailing_min_pressure(m, 1000.0, x) for x in v}
    assert c["cavitation"]["load_mN"] == 1000.0
    assert c["cavitation"]["v_mm_s"] == max(x for x in v if p[x] < -6e6)
    suction = c["cavitation_suction"]  # the pressures behind the choice, kept for Fig. 3's text
    assert suction["load_mN"] == 1000.0 and suction["v_mm_s"] == v
    assert suction["min_pressure_Pa"] == pytest.approx([p[x] for x in v], rel=1e-12)
    vc = float(m.scales(0.45).v_c) * 1e3
    assert c["shape_inset"]["v_mm_s"] == min(v, key=lambda x: abs(np.log(x / (20 * vc))))
    fixed = choose_scenes(friction, m, settings={"contact_high": {"load_mN": 30.0, "v_mm_s": 0.1},
                                                 "cavitation": {"v_mm_s": 0.05}},
                          cavitation_loads_mN=[], cavitation_Pa=1e9)
    assert (fixed["contact_high"]["load_mN"], fixed["contact_high"]["v_mm_s"]) == (30.0, 0.1)
    assert fixed["cavitation"] == dict(load_mN=450.0, v_mm_s=0.05,
                                       chosen="load: largest data load; velocity: config")
    assert fixed["cavitation_suction"]["load_mN"] == 450.0
    nothing = choose_scenes(friction, m, settings={}, cavitation_loads_mN=[], cavitation_Pa=1e9)
    assert "none is below" in nothing["cavitation"]["chosen"]


# --- end to end: real-data mode on another set-up -----------------------------------------

NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("fig*.py"))


def _parameters(cwd, name):
    notebook = json.loads((cwd / f"results/notebooks/{name}.ipynb").read_text())
    return notebook["metadata"]["papermill"]["parameters"]


@pytest.mark.slow
def test_the_real_data_run_is_on_another_set_up_and_both_sides_of_pe_1(other_run):
    """Real-data mode (no truth file) on a sphere, film, gel and loads that are not the paper's, with
    friction data on both sides of Pe = 1, so that the contact solver's branch is drawn from real
    data; the gel's modulus is fitted back within 4 of the fit's own standard errors."""
    cwd, config = other_run
    assert not config["synthetic"]
    m = config["material"]
    assert m["R_m"] != paper.R and m["e0_m"] != paper.E0 and m["E_tilde_Pa"] != paper.E_TILDE
    assert len(config["loads_mN"]) == 5 and not set(config["loads_mN"]) & {1e3 * F for F in paper.LOADS}
    pe = pd.read_csv(cwd / "results/peclet.csv").Pe
    assert pe.min() < 1.0 < pe.max()
    fit = json.loads((cwd / "results/fit/material.json").read_text())
    assert abs(fit["E_tilde_Pa"] - m["E_tilde_Pa"]) < 4 * fit["E_tilde_se_Pa"]
    assert not (cwd / "data_synthetic/truth.json").exists()


@pytest.mark.slow
def test_executed_notebooks_record_the_configs_set_up(other_run):
    cwd, config = other_run
    m, inputs = config["material"], config["inputs"]
    assert _parameters(cwd, "fig01_setup")["R_m"] == m["R_m"]
    assert _parameters(cwd, "fig01_setup")["e0_m"] == m["e0_m"]
    assert _parameters(cwd, "figS1_indentation")["R_m"] == m["R_m"]
    assert _parameters(cwd, "figS1_indentation")["indentation_csv"] == inputs["indentation"]
    assert _parameters(cwd, "fig06_peclet_collapse")["alpha0"] == config["friction"]["alpha0"]
    for name in ("fig02_friction_velocity", "fig05_contact_shape"):
        assert _parameters(cwd, name)["friction_csv"] == inputs["friction"]


@pytest.mark.slow
def test_every_figure_has_all_its_data_inside_its_axes(other_run):
    cwd, config = other_run
    friction = pd.read_csv(cwd / config["inputs"]["friction"])
    indentation = pd.read_csv(cwd / config["inputs"]["indentation"])
    for name in NOTEBOOKS:
        assert (cwd / f"results/figures/{name}.png").stat().st_size > 0, name
        for ax in json.loads((cwd / f"results/figures/{name}.axes.json").read_text()):
            assert ax["n_outside"] == 0, (name, ax)
    fig02 = json.loads((cwd / "results/figures/fig02_friction_velocity.axes.json").read_text())
    assert fig02[0]["n_points"] == len(friction)
    palette = figures.load_palette(friction.load_mN)
    from matplotlib.colors import to_hex

    assert fig02[0]["colours"] == sorted(to_hex(c) for c in palette.values())
    s1 = json.loads((cwd / "results/figures/figS1_indentation.axes.json").read_text())[0]
    assert s1["n_points"] == len(indentation)
    assert 0.97 < s1["y_range"][1] < 1.05  # δ/δ∞ levels off at 1: the figure used the config's R


@pytest.mark.slow
def test_scenes_and_captions_follow_the_run(other_run):
    cwd, config = other_run
    friction = pd.read_csv(cwd / config["inputs"]["friction"])
    top = friction.load_mN.max()
    for role, v in (("contact_low", friction[friction.load_mN == top].v_mm_s.min()),
                    ("contact_high", friction[friction.load_mN == top].v_mm_s.max())):
        z = np.load(cwd / f"results/scenes/{role}.npz")
        assert (float(z["load_mN"]), float(z["v_mm_s"])) == (top, v)
    cavitation_load = float(np.load(cwd / "results/scenes/cavitation.npz")["load_mN"])
    assert cavitation_load == max(config["cavitation_loads_mN"])
    report = (cwd / "report.html").read_text()
    legend = figures.describe_palette(figures.load_palette(friction.load_mN))
    assert legend in report  # the captions name this run's loads and colours, not the paper's
    paper_loads = [f"{1e3 * F:g}" for F in paper.LOADS]
    assert not any(f"{L} (red)" in report or f"{L} mN (black)" in report for L in paper_loads)
    assert f"{paper.E_TILDE / 1e6:g} MPa" not in report
    assert f"= {config['material']['R_m'] * 1000:g} mm" in report
    # Fig. 3 says, in its caption and on its page, whether its scene's load is one of the data's
    scene_load = float(np.load(cwd / "results/scenes/cavitation.npz")["load_mN"])
    said = ("is one of the data's loads" if scene_load in set(friction.load_mN)
            else "is not one of the data's loads")
    assert f"That load, {scene_load:g} mN, {said}" in report
    page = (cwd / "results/notebooks/fig03_cavitation.html").read_text()
    assert f"The scene's load, {scene_load:g} mN, " in page
    assert said.replace("is not", "is <strong>not</strong>") in page


@pytest.mark.slow
def test_no_legend_hides_a_data_point_and_bounds_are_drawn_only_where_valid(other_run):
    cwd, _ = other_run
    for name in NOTEBOOKS:
        for ax in json.loads((cwd / f"results/figures/{name}.axes.json").read_text()):
            assert ax["legend_overlaps"] == 0, (name, ax)
    from poroslide import incompressible

    bounds = pd.read_csv(cwd / "results/tables/incompressible_bounds.csv")
    assert (bounds.valid == (bounds.a_over_e0 >= incompressible.VALID_A_OVER_E0)).all()
    assert (bounds.thin_error[bounds.valid] <= incompressible.TOLERANCE).all()
    text = (cwd / "results/notebooks/fig06_peclet_collapse.html").read_text()
    if not bounds.valid.all():
        assert "Not drawn: the bound of" in text
