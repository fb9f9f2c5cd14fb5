"""Notebook sources: one parameters cell, every path a parameter, and the workflow passes exactly those."""

import re
import subprocess
import sys
from pathlib import Path

import jupytext
import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "notebooks").glob("*.py"))
#: the two reports (synthetic mode: notebooks/report.py; real-data mode: notebooks/report_data.py); the rest
#: are figures
REPORTS = ("report", "report_data")


def parameters(path):
    nb = jupytext.read(path)
    cells = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(cells) == 1, f"{path.name}: expected one cell tagged 'parameters', found {len(cells)}"
    return dict(re.findall(r"^(\w+)\s*=\s*(.+?)\s*(?:#.*)?$", cells[0].source, flags=re.M))


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_papermill_lists_the_parameters(path, tmp_path):
    ipynb = tmp_path / (path.stem + ".ipynb")
    jupytext.write(jupytext.read(path), ipynb)
    out = subprocess.run([sys.executable, "-m", "papermill", "--help-notebook", str(ipynb)],
                         capture_output=True, text=True, check=True).stdout
    params = parameters(path)
    assert params, path.name
    for name in params:
        assert re.search(rf"^\s+{name}\b", out, flags=re.M), f"{name} not listed by papermill for {path.name}"
    # defaults are runnable: quoted paths into the repository's data or results folders
    for name, value in params.items():
        if name.endswith(("_csv", "_json", "_npz", "_png", "_dir")) or name in ("png", "pdf"):
            assert re.fullmatch(r"\"(data_synthetic|results)/[^\"]+\"", value), (name, value)


def test_workflow_passes_exactly_the_notebook_parameters():
    """The registry the rules read (workflow/notebooks.yaml) names every figure notebook and passes
    each exactly the parameters of its parameters cell (png, pdf, axes_json: the rule's outputs)."""
    from poroslide.pipeline.workflow.notebook import read_registry

    registry = read_registry(ROOT / "workflow" / "notebooks.yaml")
    figures = [p for p in SOURCES if p.stem not in REPORTS]
    assert sorted(registry) == sorted(p.stem for p in figures)
    for path in figures:
        nb = registry[path.stem]
        passed = [*nb["inputs"], *nb["setup"], *nb["config"], "png", "pdf", "axes_json"]
        assert len(passed) == len(set(passed)), (path.stem, passed)
        assert set(passed) == set(parameters(path)), (path.stem, set(passed) ^ set(parameters(path)))
        for name, f in nb["inputs"].items():  # the run's datasets, or outputs of the workflow
            assert f in ("{indentation}", "{friction}") or re.fullmatch(r"results/[\w./-]+", f), \
                (path.stem, name, f)


# --- notebook content: each figure notebook is its figure; the report's readings follow its tables -------

FIGURES = [p for p in SOURCES if p.stem not in REPORTS]


def code(path):
    return "\n".join(c.source for c in jupytext.read(path).cells if c.cell_type == "code")


@pytest.mark.parametrize("path", FIGURES, ids=[p.stem for p in FIGURES])
def test_figure_notebooks_share_the_preamble_and_the_finish(path):
    """One `nbkit.start` (data note, style, inputs) and one `nbkit.finish` (layout, save, extents);
    nothing of theirs repeated in the notebook, and no power law refitted (the rules' tables have them)."""
    text = code(path)
    assert text.count("nbkit.start(") == 1 and text.count("nbkit.finish(") == 1, path.name
    for own in ("figures.style(", "figures.save(", "figures.write_extent(", "data_note(", "tight_layout(",
                "pd.read_csv(", "np.load(", "json.load", "polyfit", "lstsq", "curve_fit"):
        assert own not in text, (path.name, own)
    # every input parameter goes to the preamble (so the data note lists it)
    start = text[text.index("nbkit.start("):]
    start = start[:start.index(")\n") + 1]
    for name in parameters(path):
        if name.endswith(("_csv", "_json", "_npz")) and name != "axes_json":
            assert f"{name}={name}" in start, (path.name, name)


def test_report_states_no_conclusion_about_the_numbers_in_its_markdown():
    """The readings of sections 6 and 7 are computed (`nbkit.closure_reading`, `nbkit.sliding_reading`)."""
    nb = jupytext.read(ROOT / "notebooks" / "report.py")
    markdown = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    for said in ("Reading the numbers above", "decays above the peak more slowly", "is unbiased",
                 "comes out low", "several times", "issue"):
        assert said not in markdown, said
    text = code(ROOT / "notebooks" / "report.py")
    assert "nbkit.closure_intro(" in text and "nbkit.closure_reading(" in text
    assert "nbkit.sliding_reading(" in text


# --- nbkit ---------------------------------------------------------------------------------------------

def test_inputs_are_read_by_kind_once_and_fields_come_as_one_set(tmp_path):
    import json

    import numpy as np
    import pandas as pd

    from poroslide.pipeline.figures import nbkit

    grid = pd.DataFrame(dict(x=[0.0, 1.0, 0.0, 1.0], y=[0.0, 0.0, 1.0, 1.0], sigma=[1.0, 2.0, 3.0, 4.0],
                             p=[0.1, 0.2, 0.3, 0.4]))
    grid.to_csv(tmp_path / "grid.csv", index=False)
    for name in ("line", "profile"):
        pd.DataFrame(dict(x=[0.0, 1.0], y=[0.0, 0.0])).to_csv(tmp_path / f"{name}.csv", index=False)
    (tmp_path / "meta.json").write_text(json.dumps(dict(pe=30.0, abar=0.7)))
    np.savez(tmp_path / "scene.npz", image=np.zeros((2, 2)))
    run = nbkit.Inputs(pe30_grid_csv=tmp_path / "grid.csv", pe30_line_csv=tmp_path / "line.csv",
                       pe30_profile_csv=tmp_path / "profile.csv", pe30_meta_json=tmp_path / "meta.json",
                       scene_npz=tmp_path / "scene.npz")
    assert run.pe30_grid is run.pe30_grid  # read once
    assert run.pe30_meta == dict(pe=30.0, abar=0.7) and run.scene["image"].shape == (2, 2)
    f = run.fields("pe30")
    assert f.sigma.to_numpy().tolist() == [[1.0, 2.0], [3.0, 4.0]] and f.p.loc[1.0, 0.0] == 0.3
    with pytest.raises(AttributeError, match="no input other"):
        _ = run.other
    with pytest.raises(ValueError, match="must end in"):
        nbkit.Inputs(friction=tmp_path / "grid.csv")


def test_finish_saves_the_same_bytes_twice_and_records_the_extent(tmp_path):
    import json

    from poroslide.pipeline.figures import nbkit

    plt, _ = nbkit.start()
    out = []
    for k in range(2):
        fig, ax = plt.subplots(figsize=(3, 2))
        ax.plot([1, 2, 3], [3, 1, 2], "o")
        files = [tmp_path / f"f{k}.png", tmp_path / f"f{k}.pdf", tmp_path / f"f{k}.axes.json"]
        nbkit.finish(fig, *files)
        plt.close(fig)
        out.append([p.read_bytes() for p in files])
    assert out[0] == out[1]
    ext = json.loads(out[0][2])
    assert ext[0]["n_points"] == 3 and ext[0]["n_outside"] == 0
    with pytest.raises(ValueError, match="layout"):
        nbkit.finish(fig, tmp_path / "g.png", layout="constrained")


def _closure(alpha, share, pe_start=1.74, zeta_start=0.95):
    import numpy as np
    import pandas as pd

    alpha, share = np.asarray(alpha, float), np.asarray(share, float)
    zeta = np.linspace(zeta_start, 0.45, len(alpha))
    table = pd.DataFrame(dict(pe=np.geomspace(pe_start, 1e3, len(alpha)), zeta=zeta, alpha=alpha,
                              share=share))
    k = int(np.argmax(alpha))
    summary = dict(pe_start=pe_start, zeta_start=zeta_start, alpha_max=alpha[k], zeta_at_alpha_max=zeta[k],
                   pe_at_alpha_max=table.pe[k], alpha_end=alpha[-1], zeta_end=zeta[-1], share_end=share[-1],
                   share_monotone=bool((np.diff(share) >= 0).all()))
    return table, summary


def test_closure_reading_follows_the_table_both_ways():
    from poroslide.pipeline.figures import nbkit

    # this run's shape: α rises from 0, peaks and falls while its share rises to 0.95
    rise_fall = _closure([0, 0.05, 0.11, 0.06, 0.007], [0, 0.3, 0.6, 0.85, 0.95])
    text = nbkit.closure_reading(*rise_fall)
    assert "paper's −0.6" in text and "ζ just below 1" in text and "slightly above Pe = 1" in text
    assert "first grows" in text and "It is not monotone, though: at high Pe the whole poroelastic" in text
    assert "keeps rising toward 1" in text and "therefore cannot give a single exponent" in text
    assert nbkit.closure_intro(*rise_fall) == ("With α ≡ 0 the extension decays above the peak more slowly "
                                               "than the paper's measured exponent.")
    # the other way: α rising monotonically, share rising to 0.5 only, the model peaking far above Pe = 1
    rising = _closure([0, 0.02, 0.04, 0.06, 0.08], [0, 0.1, 0.2, 0.35, 0.5], pe_start=3.0, zeta_start=0.8)
    text = nbkit.closure_reading(*rising, alpha0=0.2)
    assert "It is monotone" in text and "not monotone" not in text and "therefore cannot" not in text
    assert "ζ below 1" in text and "peaks above Pe = 1" in text and "α = 0.2(1 − ζ)" in text
    assert "keeps rising." in text and "toward 1" not in text
    # an extension that already decays faster: α < 0, and it does not grow
    faster = _closure([0, -0.02, -0.04, -0.05, -0.06], [0, -0.1, -0.2, -0.3, -0.4])
    assert "decays above the peak faster than" in nbkit.closure_intro(*faster)
    assert "does not grow" in nbkit.closure_reading(*faster)
    # the model peaking at Pe = 1
    assert "(at ζ = 1: the α = 0 model peaks at Pe = 1)" in nbkit.closure_reading(
        *_closure([0, 0.05, 0.1, 0.05, 0.01], [0, 0.3, 0.6, 0.8, 0.95], pe_start=1.0, zeta_start=1.0))


def _sliding(ratio_joint, z_joint, ratios_load, z_load, cov95=0.95, bias=0.0, paper_ratios=(1.8, 5.1),
             share_se=0.001):
    import pandas as pd

    comparison = pd.DataFrame(
        [dict(fit="load", load_mN=L, quantity="kappa_m4_per_N_s", ratio=r, z=z)
         for L, r, z in zip((50.0, 200.0, 600.0), ratios_load, z_load, strict=True)]
        + [dict(fit="joint", load_mN=float("nan"), quantity="kappa_m4_per_N_s", ratio=ratio_joint, z=z_joint,
                sliding=5.5e-18 * ratio_joint, sliding_se=5.5e-18 * ratio_joint * share_se,
                indentation=5.5e-18,
                indentation_se=5.5e-18 * 0.004),
           dict(fit="joint", load_mN=float("nan"), quantity="E_tilde_Pa", ratio=1.003, z=1.9)])
    coverage = pd.DataFrame([dict(quantity=q, load_mN=200.0, radii=n.split(",")[0], noise=n, bias_rel=bias,
                                  bias_rel_se=0.001, coverage_68=0.68, coverage_68_se=0.033, coverage_95=0.95,
                                  coverage_95_se=0.0147)
                             for q in ("kappa_m4_per_N_s", "v_c_m_s")
                             for n in ("model + noise, σ = 0.5 µm", "images, 20000 photons, read noise 4")])
    coverage.loc[0, "coverage_95"] = cov95  # κ at 200 mN with 0.5 µm noise
    paper = pd.DataFrame(dict(ratio=list(paper_ratios)))
    return comparison, coverage, paper


def test_sliding_reading_follows_the_tables_both_ways():
    from poroslide.pipeline.figures import nbkit

    # sliding κ low by 1.7 %, z −4.3, one coverage outside 3 SE, the paper's κ 1.8–5.1×
    text = nbkit.sliding_reading(*_sliding(0.9831, -4.33, (0.9774, 0.9826, 0.9852), (-2.39, -2.20, -2.94),
                                           cov95=0.905), radii="scenes")
    assert ("with radii drawn as model + Gaussian noise the sliding fit is unbiased (every bias within 3 SE)"
            in text)
    assert "in 3 of 4 cases" in text
    assert "κ at 200 mN, model + noise, σ = 0.5 µm, ±2 SE: 0.905 against 0.954" in text
    assert ("with radii measured on rendered contact images (1 camera noise level, each image's standard "
            "errors in the fit) the sliding fit is unbiased") in text
    assert "measures a and b on rendered contact images" in text
    assert "low by 1.7 % in the joint fit and by 1.5 % to 2.3 % per load" in text
    assert "exceeds 2 (z = −4.3 for the joint κ, −2.9 to −2.2 per load)" in text and "not consistent" in text
    # the measurement's share: sliding SE 0.1 % against indentation 0.4 %: 1/17 of the variance
    assert "makes 5.9 % of the variance of the difference" in text and "indentation fit dominates" in text
    assert "1.8 to 5.1 times the indentation κ: that is the paper's own inconsistency" in text
    # the other way round: agreement, nominal coverage, a bias, radii from noise, the paper's κ close to
    # indentation
    text = nbkit.sliding_reading(*_sliding(1.004, 0.8, (1.01, 0.998, 1.003), (1.1, -0.3, 0.5), bias=0.01,
                                           paper_ratios=(0.9, 1.2), share_se=0.008), radii="noise")
    assert "is biased in 2 of 2 cases" in text
    assert "κ at 200 mN, images, 20000 photons, read noise 4, +1.0 %" in text
    assert "cover at the nominal rates (within 3 binomial SE)" in text
    assert ("This run draws a and b as model + noise: the sliding κ comes out high by 0.4 % in the joint "
            "fit, and it is consistent with the indentation κ within 2 SE (z = 0.8 for the joint κ, −0.3 to "
            "1.1 per load)") in text
    assert "makes 80.0 % of the variance" in text and "contact-shape measurement dominates" in text
    tiny = nbkit.sliding_reading(*_sliding(1.004, 0.8, (1.01, 0.998, 1.003), (1.1, -0.3, 0.5), share_se=1e-5))
    assert "makes less than 0.1 % of the variance" in tiny
    assert "exceeds" not in text and "not consistent" not in text
    assert "0.9 to 1.2 times the indentation κ, within a factor 1.5 of it" in text
    assert "inconsistency" not in text
    mixed = nbkit.sliding_reading(*_sliding(1.004, 0.8, (1.01, 0.998, 1.003), (1.1, -0.3, 0.5),
                                            paper_ratios=(1.2, 3)))
    assert "within a factor 1.5 of it for some readings of the peaks, not for others" in mixed
    # data all below v_c: no sliding fit, no replicate identified anything; no vacuous "unbiased"
    import pandas as pd

    from poroslide.pipeline.derived.analysis import coverage_table

    comparison, _, paper = _sliding(1.0, 0.0, (1.0, 1.0, 1.0), (0.0, 0.0, 0.0))
    empty = coverage_table(pd.DataFrame())
    none = nbkit.sliding_reading(comparison.iloc[0:0], empty, paper)
    assert "identifies no v_c" in none and "unbiased" not in none and "cover" not in none


def test_finish_returns_nothing_a_page_would_print(tmp_path):
    """`nbkit.finish` is a cell's last expression in every figure notebook: it returns None, so the
    page shows the figure and no repr of the axes record (a list of dicts, or [] for a map)."""
    from poroslide.pipeline.figures import nbkit

    plt, _ = nbkit.start()
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([1, 2], [1, 2], "o", label="x")
    ax.legend()
    assert nbkit.finish(fig, tmp_path / "f.png", axes_json=tmp_path / "f.json") is None
    plt.close(fig)
