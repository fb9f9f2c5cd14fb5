"""What every figure notebook does before and after its figure, and the report's readings of its tables.

A figure notebook is its parameters, its figure and its text; the rest is here.

- `start(**inputs)` — the preamble: shows the data note (what the figure is computed from,
  `datanote.data_note`), applies the project's look (`figures.style`) and returns pyplot with the
  inputs, read by their kind on first use (`Inputs`: ``friction_csv`` → ``.friction``, a DataFrame).
- `Inputs.fields(prefix)` — one set of model fields written by the rule `contact_fields`
  (``grid.csv``, ``line.csv``, ``profile.csv``, ``meta.json``), as Figs. 7, S3 and S4 draw them.
- `finish(fig, png, pdf, axes_json)` — the finish: the layout, the legends moved off the data
  (`figures.place_legends`), the PNG and PDF written deterministically (`figures.save`, which also
  shows the PNG in the notebook) and the record of each axes' limits, data points and points under a
  legend (`figures.write_extent`, checked by the workflow test).
- `say(text)` — a computed sentence shown as Markdown on the page.

The report's sentences about the run's numbers are computed here from the tables the rules wrote
(`closure_intro`, `closure_reading`, `sliding_reading`), so that each says what the data show,
either way; the tests flip the data and check that the sentence flips with them.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from poroslide import paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures.datanote import NAMES, data_note

#: Parameter-name suffixes of the notebooks' inputs and how each kind is read.
READERS = {"_csv": pd.read_csv, "_json": lambda p: json.loads(Path(p).read_text(encoding="utf-8")),
           "_npz": np.load}


def _show_markdown(text: str) -> None:
    """Display `text` as Markdown in the running IPython kernel (nothing outside one)."""
    try:
        from IPython import get_ipython
    except ImportError:
        return
    if get_ipython() is None:
        return
    from IPython.display import Markdown, display

    display(Markdown(text))


def read(path, kind: str):
    """One input file, read by its kind (a parameter suffix of `READERS`): CSV → DataFrame,
    JSON → dict, NPZ → ``NpzFile``."""
    return READERS[kind](path)


@dataclass
class Fields:
    """One set of model fields of the rule `contact_fields`: the grid table (x̄, ȳ, σ̄, p̄), the
    contact line, the profile along ȳ = 0 and the solve's summary (Pe, ā, ζ, error, ...)."""

    grid: pd.DataFrame
    line: pd.DataFrame
    profile: pd.DataFrame
    meta: dict

    def map(self, column: str) -> pd.DataFrame:
        """`column` of the grid as a map: rows ȳ, columns x̄."""
        return self.grid.pivot(index="y", columns="x", values=column)

    @property
    def sigma(self) -> pd.DataFrame:
        """The normalized contact stress σ̄ as a map (rows ȳ, columns x̄)."""
        return self.map("sigma")

    @property
    def p(self) -> pd.DataFrame:
        """The normalized pore pressure p̄ as a map (rows ȳ, columns x̄)."""
        return self.map("p")


class Inputs:
    """A notebook's input files by parameter name without its suffix (``friction_csv`` →
    ``.friction``), each read on first use and kept; ``.paths`` holds the names as given."""

    def __init__(self, **paths):
        unknown = [name for name in paths if not name.endswith(tuple(READERS))]
        if unknown:
            raise ValueError(f"nbkit: inputs must end in {', '.join(READERS)}: {', '.join(unknown)}")
        self.paths = dict(paths)
        self._read = {}

    def _name(self, stem: str) -> str | None:
        return next((stem + kind for kind in READERS if stem + kind in self.paths), None)

    def __getattr__(self, stem: str):
        if stem.startswith("_") or stem in ("paths",):
            raise AttributeError(stem)
        name = self._name(stem)
        if name is None:
            raise AttributeError(f"no input {stem}_csv, {stem}_json or {stem}_npz "
                                 f"(inputs: {', '.join(self.paths)})")
        if name not in self._read:
            self._read[name] = read(self.paths[name], name[len(stem):])
        return self._read[name]

    def __dir__(self):
        return sorted({n.rsplit("_", 1)[0] for n in self.paths} | set(super().__dir__()))

    def fields(self, prefix: str = "") -> Fields:
        """The model fields of inputs ``{prefix}_grid_csv``, ``{prefix}_line_csv``,
        ``{prefix}_profile_csv``, ``{prefix}_meta_json`` (no prefix: ``grid_csv``, ...)."""
        p = f"{prefix}_" if prefix else ""
        return Fields(*(getattr(self, p + part) for part in ("grid", "line", "profile", "meta")))


def start(**inputs):
    """The preamble of a figure notebook: show the data note of `inputs` (parameter name → path),
    apply the project's look; returns ``(plt, Inputs(**inputs))``."""
    run = Inputs(**inputs)
    _show_markdown(data_note(**inputs))
    return figures.style(), run


def finish(fig, png, pdf=None, axes_json=None, *, layout: str | None = "tight") -> None:
    """The finish of a figure notebook: `layout` ("tight": ``fig.tight_layout()``; None: the
    notebook laid the figure out itself), every legend moved off the data points it would hide
    (`figures.place_legends`), then the PNG (and PDF) saved deterministically and shown, and each
    axes' limits, data points and points under a legend recorded in `axes_json`. Returns None (the
    last expression of a cell: nothing is printed)."""
    if layout not in ("tight", None):
        raise ValueError(f"finish: layout is 'tight' or None, not {layout!r}")
    relayout = fig.tight_layout if layout == "tight" else (lambda: None)
    relayout()
    figures.place_legends(fig, relayout)
    figures.save(fig, png, pdf)
    if axes_json is not None:
        figures.write_extent(fig, axes_json)


def say(text: str) -> None:
    """Show `text` (Markdown) on the page: a sentence computed from the data, where a markdown cell
    could only state it unconditionally."""
    _show_markdown(text)


# ---- the report's readings ---------------------------------------------------------------------------

def _minus(text: str) -> str:
    return text.replace("-", "−")


def closure_facts(closure: pd.DataFrame, summary: dict) -> dict:
    """What the closure table (rule `report_tables`: α(ζ) that gives Fₜ ∝ v^k above the model's
    friction peak, and its share of the shear term) and its summary (``closure.json``) show:
    whether α is positive (the closure used decays more slowly than the target), grows first,
    is monotone along the branch, and whether the poroelastic dissipation (Fₜ/Fₙ)² = α/share falls
    at the end of the branch."""
    alpha = closure.alpha.to_numpy(float)
    share = closure.share.to_numpy(float)
    k = int(np.nanargmax(alpha))
    tol = 1e-12 * max(1.0, float(np.nanmax(np.abs(alpha))))
    inner = alpha[1:]  # α = 0 at the start (the peak) by construction
    with np.errstate(divide="ignore", invalid="ignore"):
        dissipation = np.where(share > 0, alpha / share, np.nan)
    finite = np.isfinite(dissipation)
    return dict(
        peak_above_pe1=bool(summary["pe_start"] > 1.0),
        zeta_start=float(summary["zeta_start"]),
        pe_start=float(summary["pe_start"]),
        positive=bool(np.all(inner > tol)) if inner.size else False,
        negative=bool(np.all(inner < -tol)) if inner.size else False,
        grows_first=bool(k > 0 and alpha[k] > tol),
        monotone=bool(np.all(np.diff(alpha) >= -tol)),
        falls_after_max=bool(k < len(alpha) - 1 and alpha[-1] < alpha[k] - tol),
        dissipation_falls=bool(finite.sum() > 1
                               and dissipation[finite][-1] < np.nanmax(dissipation) * (1 - 1e-9)),
        share_monotone=bool(summary["share_monotone"]),
        share_end=float(summary["share_end"]),
    )


#: Where the closure's words "just below ζ = 1" and "slightly above Pe = 1" apply (else "below", "above").
NEAR_ZETA, NEAR_PE = 0.1, 2.0
#: "toward 1": the share of the shear term at the end of the branch is at least this.
SHARE_NEAR_ONE = 0.9


def closure_intro(closure: pd.DataFrame, summary: dict, alpha0: float = 0.0) -> str:
    """The sentence that opens the closure section: how the run's extension decays above the peak
    against the paper's measured exponent (from the sign of the α(ζ) that would give it)."""
    f = closure_facts(closure, summary)
    law = "With α ≡ 0" if alpha0 == 0 else _minus(f"With α = {alpha0:g}(1 − ζ)")
    how = ("decays above the peak more slowly than" if f["positive"] else
           "decays above the peak faster than" if f["negative"] else
           "decays above the peak more slowly than, over part of the branch faster than,")
    return f"{law} the extension {how} the paper's measured exponent."


def closure_reading(closure: pd.DataFrame, summary: dict, alpha0: float = 0.0) -> str:
    """The reading of the closure section, from the closure table and its summary: where α
    vanishes, whether it grows, whether it is monotone (and so whether one slope α0(1 − ζ) can
    give a single exponent), and how its share of the energy balance evolves."""
    f = closure_facts(closure, summary)
    k = _minus(f"{paper.FT_EXPONENT_HIGH:g}")
    model = "the α = 0 model" if alpha0 == 0 else _minus(f"the model with α = {alpha0:g}(1 − ζ)")
    if f["peak_above_pe1"]:
        zeta = "just below 1" if 1 - f["zeta_start"] < NEAR_ZETA else "below 1"
        pe = "slightly above" if f["pe_start"] < NEAR_PE else "above"
        where = f"(ζ {zeta}, not exactly at ζ = 1, because {model} peaks {pe} Pe = 1)"
    else:
        where = f"(at ζ = 1: {model} peaks at Pe = 1)"
    grows = ("first grows as the contact becomes asymmetric, as the paper expects" if f["grows_first"] else
             "does not grow as the contact becomes asymmetric, unlike what the paper expects")
    text = [f"Reading the numbers above: the α(ζ) that reproduces the paper's {k} vanishes at the model's "
            f"friction peak {where} and {grows}."]
    if f["share_monotone"]:
        share = "keeps rising toward 1" if f["share_end"] >= SHARE_NEAR_ONE else "keeps rising"
    else:
        share = "does not rise monotonically"
    if f["monotone"]:
        text.append(f"It is monotone along the branch, and its *share* of the energy balance {share}. A "
                    "constant-slope closure α0(1 − ζ) can give a single exponent over the whole branch only "
                    "as far as α is linear in 1 − ζ;")
    else:
        why = (": at high Pe the whole poroelastic dissipation falls, so the α needed falls too,"
               if f["falls_after_max"] and f["dissipation_falls"] else
               ": it falls at high Pe," if f["falls_after_max"] else ",")
        text.append(f"It is not monotone, though{why} while its *share* of the energy balance {share}. "
                    "A constant-slope closure α0(1 − ζ) therefore cannot give a single exponent over the "
                    "whole branch;")
    text.append("with the config key `friction.alpha0` the workflow can explore such closures (σf² < 0 is "
                "refused as a configuration error).")
    return " ".join(text)


#: Nominal coverage of the ±1 SE and ±2 SE intervals of a normal estimate.
NOMINAL = {"68": math.erf(1 / math.sqrt(2)), "95": math.erf(2 / math.sqrt(2))}
#: A bias or a coverage is off when it is further than this many of its standard errors from 0 or nominal.
N_SE = 3.0
#: |z| of κ (sliding against indentation) above which the two routes disagree.
Z_AGREE = 2.0
#: The paper's friction peaks read as v_c disagree with its indentation κ when every ratio is off by this
#: factor.
PAPER_FACTOR = 1.5


def _percent(x: float, signed: bool = False) -> str:
    return _minus(f"{100 * x:+.1f} %") if signed else f"{100 * x:.1f} %"


def _span(values) -> tuple[float, float]:
    v = np.asarray(values, float)
    return (float(v.min()), float(v.max())) if v.size else (np.nan, np.nan)


def sliding_facts(comparison: pd.DataFrame, coverage: pd.DataFrame, paper_table: pd.DataFrame) -> dict:
    """What the permeability-from-sliding tables show: the replicate study's biases and coverages
    (results/sliding/coverage.csv; per kind of radii, `radii`: "model + noise" or "images") against
    `N_SE` of their SEs, the κ of the sliding fit against the indentation κ
    (results/fit/sliding_vs_indentation.csv: ratio, z, the two SEs; joint and per load), and the κ
    of the paper's peaks read as v_c against its indentation κ (results/fit/sliding_paper.csv)."""
    coverage = coverage if "radii" in coverage.columns else coverage.assign(radii="model + noise")
    kinds = {}
    for kind, cov in coverage.groupby("radii", sort=False):
        biased = cov[(cov.bias_rel.abs() > N_SE * cov.bias_rel_se)]
        off = []
        for tag, nominal in NOMINAL.items():
            bad = cov[(cov[f"coverage_{tag}"] - nominal).abs() > N_SE * cov[f"coverage_{tag}_se"]]
            off += [dict(row, tag=tag, nominal=nominal, observed=row[f"coverage_{tag}"])
                    for row in bad.to_dict("records")]
        kinds[kind] = dict(n_bias=len(cov), n_biased=len(biased), biased=biased.to_dict("records"),
                           n_coverages=len(NOMINAL) * len(cov), off=off, n_noise=cov["noise"].nunique()
                           if "noise" in cov.columns else cov["noise_ab_um"].nunique())
    kappa = comparison[comparison.quantity == "kappa_m4_per_N_s"]
    joint, per_load = kappa[kappa.fit == "joint"], kappa[kappa.fit == "load"]
    share = np.nan
    if len(joint) and {"sliding_se", "sliding", "indentation_se", "indentation"} <= set(joint.columns):
        j = joint.iloc[0]
        v_s, v_i = (j.sliding_se / j.sliding) ** 2, (j.indentation_se / j.indentation) ** 2
        share = float(v_s / (v_s + v_i)) if v_s + v_i > 0 else np.nan
    return dict(
        kinds=kinds, n_bias=int(sum(k["n_bias"] for k in kinds.values())),
        joint_ratio=float(joint.ratio.iloc[0]) if len(joint) else np.nan,
        joint_z=float(joint.z.iloc[0]) if len(joint) else np.nan,
        sliding_share=share,
        load_ratio=_span(per_load.ratio),
        load_z=_span(per_load.z),
        z_max=float(kappa.z.abs().max()) if len(kappa) else np.nan,
        paper_ratio=_span(paper_table.ratio),
    )


def _case(row: dict) -> str:
    name = NAMES.get(row["quantity"], row["quantity"])
    what = f"joint {name}" if pd.isna(row.get("load_mN")) else f"{name} at {row['load_mN']:g} mN"
    if "noise" in row and isinstance(row["noise"], str):
        return f"{what}, {row['noise']}"
    return f"{what} with {row['noise_ab_um']:g} µm noise"


def _calibration(kind: str, f: dict) -> str:
    """One kind of radii's replicate study in words: bias and coverage."""
    if f["n_biased"] == 0:
        bias = f"is unbiased (every bias within {N_SE:g} SE)"
    else:
        bias = (f"is biased in {f['n_biased']} of {f['n_bias']} cases (beyond {N_SE:g} SE: "
                + "; ".join(f"{_case(r)}, {_percent(r['bias_rel'], signed=True)}" for r in f["biased"]) + ")")
    if not f["off"]:
        cover = f"its ±1 SE, ±2 SE intervals cover at the nominal rates (within {N_SE:g} binomial SE)"
    else:
        n_ok = f["n_coverages"] - len(f["off"])
        cover = (f"its ±1 SE, ±2 SE intervals cover at the nominal rates in {n_ok} of {f['n_coverages']} "
                 f"cases (within {N_SE:g} binomial SE; outside: "
                 + "; ".join(f"{_case(r)}, ±{1 if r['tag'] == '68' else 2} SE: {r['observed']:.3f} "
                             f"against {r['nominal']:.3f}" for r in f["off"]) + ")")
    how = ("with radii drawn as model + Gaussian noise" if kind == "model + noise" else
           f"with radii measured on rendered contact images ({f['n_noise']} camera noise level"
           f"{'s' if f['n_noise'] != 1 else ''}, each image's standard errors in the fit)")
    return f"{how} the sliding fit {bias} and {cover}"


def sliding_reading(comparison: pd.DataFrame, coverage: pd.DataFrame, paper_table: pd.DataFrame,
                    radii: str = "scenes") -> str:
    """The reading of the permeability-from-sliding section, from its tables: whether the replicate
    studies find the sliding fit unbiased and its intervals at nominal coverage, whether the run's
    sliding κ is consistent with the indentation κ (z, and the sliding measurement's share of the
    uncertainty of the difference), and how the paper's peaks read as v_c compare with the
    paper's indentation κ. `radii` is how this run's a and b were obtained (truth.json
    ``friction_radii``: "scenes", measured on rendered images, or "noise", model + noise)."""
    f = sliding_facts(comparison, coverage, paper_table)
    if f["n_bias"] == 0:  # no replicate identified v_c: the run's data cannot give the second κ
        text = ["Reading the numbers above: on this run's velocities the sliding fit identifies no v_c, "
                "neither in the run's data" + ("" if comparison.empty else " (only in part)")
                + " nor in its replicates: the contact keeps its static shape at every velocity (the fastest "
                "is at or below v_c), so the contact shape gives no second κ and there is nothing to "
                "calibrate; faster sliding would."]
        return " ".join(text + _paper_peaks_reading(*f["paper_ratio"]))
    studies = [_calibration(kind, k) for kind, k in f["kinds"].items()]
    text = ["Reading the numbers above: " + "; ".join(studies) + "."]
    r, z = f["joint_ratio"], f["joint_z"]
    lo, hi = f["load_ratio"]
    if np.isfinite(r):
        side = "low" if r < 1 else "high"
        per_load = ""
        if np.isfinite(lo) and ((hi < 1) if r < 1 else (lo > 1)):  # every load on the joint fit's side
            near, far = sorted((abs(lo - 1), abs(hi - 1)))
            per_load = f" and by {_percent(near)} to {_percent(far)} per load"
        size = f"the sliding κ comes out {side} by {_percent(abs(r - 1))} in the joint fit{per_load}"
        zl, zh = f["load_z"]
        zs = _minus(f"z = {z:.1f} for the joint κ"
                    + (f", {zl:.1f} to {zh:.1f} per load" if np.isfinite(zl) else ""))
        how = ("measures a and b on rendered contact images" if radii == "scenes"
               else "draws a and b as model + noise")
        if f["z_max"] > Z_AGREE:
            text.append(f"This run {how}: {size}, and the z-score against indentation exceeds {Z_AGREE:g} "
                        f"({zs}) although both datasets come from one material: the two routes are not "
                        "consistent within their standard errors, which flags a bias in the measured radii "
                        "or a disagreement of the model.")
        else:
            text.append(f"This run {how}: {size}, and it is consistent with the indentation κ within "
                        f"{Z_AGREE:g} SE ({zs}).")
        share = f["sliding_share"]
        if np.isfinite(share):
            part = _percent(share) if share >= 0.001 else "less than 0.1 %"
            text.append(f"The sliding κ's standard error makes {part} of the variance of the difference "
                        f"(the indentation κ's the rest): the "
                        + ("contact-shape measurement dominates the uncertainty." if share > 0.5 else
                           "indentation fit dominates the uncertainty."))
    text += _paper_peaks_reading(*f["paper_ratio"])
    return " ".join(text)


def _paper_peaks_reading(plo: float, phi: float) -> list[str]:
    """The sentence on the paper's peaks read as v_c (κ from them over the indentation κ, lowest
    and highest), or none where there is no ratio."""
    if not np.isfinite(plo):
        return []
    span = f"{plo:.1f} to {phi:.1f} times" if f"{plo:.1f}" != f"{phi:.1f}" else f"{plo:.1f} times"
    said = f"The paper's peaks, read as v_c, give a κ {span} the indentation κ"
    if plo > PAPER_FACTOR or phi < 1 / PAPER_FACTOR:
        return [f"{said}: that is the paper's own inconsistency, not a measurement effect."]
    if plo >= 1 / PAPER_FACTOR and phi <= PAPER_FACTOR:
        return [f"{said}, within a factor {PAPER_FACTOR:g} of it."]
    return [f"{said}: within a factor {PAPER_FACTOR:g} of it for some readings of the peaks, not for others."]
