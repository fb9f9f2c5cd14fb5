"""The report's first screen: its verdicts in a few sentences and one table, from the tables
the rule `report_tables` writes (recovered, coverage, claims, speed ratios, hard cases).

Text is Markdown in Unicode (no math to typeset); numbers come from the tables only.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from poroslide.pipeline.figures.tables import for_people, number

#: Parameters of the overview table: label in `recovered.quantity` (prefix), header, unit scale, unit.
OVERVIEW = [("Ẽ [Pa]", "Ẽ", 1e-6, "MPa"), ("κ [m⁴/N s]", "κ", 1e18, "10⁻¹⁸ m⁴ N⁻¹ s⁻¹"), ("τ [s]", "τ", 1.0,
                                                                                          "s")]


def recovered_overview(recovered: pd.DataFrame) -> pd.DataFrame:
    """One row per load (and "joint"): true and fitted Ẽ, κ, τ, their relative error (%) and z."""
    rows: dict[str, dict] = {}
    for _, r in recovered.iterrows():
        load = "joint" if pd.isna(r.load_mN) else f"{r.load_mN:g} mN"
        for prefix, name, scale, _ in OVERVIEW:
            if str(r.quantity).startswith(prefix):
                row = rows.setdefault(load, {"load": load})
                row.update({f"{name}_true": r.truth * scale, f"{name}_fit": r.estimate * scale,
                            f"{name}_err": 100 * r.rel_error, f"{name}_z": r.z})
    return pd.DataFrame(list(rows.values()))


def overview_table(recovered: pd.DataFrame):
    """`recovered_overview` for a reader (Styler): headers with units, τ blank for the joint fit."""
    table = recovered_overview(recovered)
    columns, digits = {"load": "load"}, {}
    for _, name, _, unit in OVERVIEW:
        columns.update({f"{name}_true": f"{name} true ({unit})", f"{name}_fit": f"{name} fitted ({unit})",
                        f"{name}_err": f"{name} error (%)", f"{name}_z": f"z({name})"})
        digits.update({f"{name}_true": 4, f"{name}_fit": 4, f"{name}_err": 2, f"{name}_z": 2})
    return for_people(table, columns, digits=digits,
                      signed=[c for c in columns if c.endswith(("_err", "_z"))])


def calibration(coverage: pd.DataFrame) -> str:
    """Calibration verdict: observed coverage of the ±1 SE and ±2 SE intervals against nominal."""
    n = coverage.n.astype(int)
    flagged = int(coverage.off_68.astype(bool).sum() + coverage.off_95.astype(bool).sum())
    parts = []
    for tag, width in (("68", "±1 SE"), ("95", "±2 SE")):
        c, se = coverage[f"coverage_{tag}"], coverage[f"coverage_{tag}_se"]
        parts.append(f"{width} intervals cover the truth in {number(100 * c.median(), 2)} % of replicates "
                     f"(median of {len(c)} rows, range {number(100 * c.min(), 2)}–{number(100 * c.max(), 3)} "
                     f"%, binomial SE {number(100 * se.median(), 2)} %; nominal "
                     f"{number(100 * coverage[f'nominal_{tag}'].iloc[0], 3)} %)")
    verdict = ("calibrated — no observed coverage is more than 3 binomial SE from nominal" if flagged == 0
               else f"**not calibrated everywhere** — {flagged} of {2 * len(coverage)} coverages are more "
                    "than 3 binomial SE from nominal (rows marked in section 2)")
    return (f"{verdict}. With {n.min()}{'' if n.min() == n.max() else f'–{n.max()}'} replicates per noise "
            f"level, {parts[0]}; {parts[1]}.")


def claims_counts(claims: pd.DataFrame) -> str:
    """How many of the paper's claims got each verdict of the vocabulary `claims.VERDICTS`.

    Raises ValueError naming the row when a verdict is not in the vocabulary."""
    from poroslide.pipeline.claims import VERDICTS

    unknown = claims.index[~claims.verdict.isin(list(VERDICTS))]
    if len(unknown):
        k = unknown[0]
        raise ValueError(f"claims: row {k} has the verdict {claims.verdict[k]!r}, not one of "
                         f"{list(VERDICTS)}")
    counts = claims.verdict.value_counts()
    words = {"input recovered": "are inputs the fits recovered", "reproduced": "reproduced",
             "partly reproduced": "partly reproduced", "differs": "differ, each with its reason",
             "misprint": "are misprints in the paper",
             "depends on this project's extension": "depend on this project's extension above Pe = 1",
             "not checkable on these data": "cannot be checked on this run's data"}
    listed = [f"{counts[k]} {words[k]}" for k in VERDICTS if counts.get(k, 0)]
    return f"{len(claims)} quantitative statements checked: " + ", ".join(listed) + " (section 3)."


def speed_up(ratios: pd.DataFrame) -> str:
    """The headline speed-up at equal or better accuracy of ā over the paper's procedure."""
    if len(ratios) == 0:
        return ("No run of the paper's procedure reached the accuracy of a lightning solve in this "
                "benchmark set.")
    r = ratios.speed_ratio
    best = ratios.loc[ratios.paper_err_abar.idxmin()]
    return ("at equal or better accuracy of ā, the lightning solver is "
            f"{number(r.min(), 2)}–{number(r.max(), 2)} times faster than the paper's incremental procedure "
            f"({len(ratios)} comparisons over {ratios.vbar.nunique()} "
            f"velocit{'y' if ratios.vbar.nunique() == 1 else 'ies'} v̄; at the paper procedure's best error, "
            f"{number(best.paper_err_abar, 2)} at v̄ = {number(best.vbar, 3)}, {number(best.speed_ratio, 2)} "
            "times; section 4).")


def hard_case_verdict(hard: pd.DataFrame) -> str:
    """Do the edge cases all either succeed with an error estimate or fail with a reason?"""
    success = hard.success.astype(str).str.lower().eq("true")
    has_error = pd.to_numeric(hard.estimated_error, errors="coerce").map(lambda x: math.isfinite(x))
    has_reason = hard.outcome.fillna("").str.strip().ne("")
    raised = ~success & hard.outcome.fillna("").str.match(r"^\w+(Error|Exception|Warning)\b")
    flagged = ~success & ~raised
    honest = bool(((success & has_error) | (~success & has_reason)).all())
    verdict = ("every one succeeds with an error estimate or fails with a reason" if honest else
               f"{int((~((success & has_error) | (~success & has_reason))).sum())} return a value without an "
               "error estimate or fail without a reason")
    return (f"{len(hard)} edge cases: {int(success.sum())} succeed with their estimated error, "
            f"{int(flagged.sum())} return success = False with a reason, {int(raised.sum())} raise a "
            f"one-line error; {verdict} (section 5).")


def report_summary(recovered, coverage, claims, ratios, hard) -> str:
    """The Markdown of the report's first screen (the overview table is shown beside it)."""
    joint = recovered[recovered.load_mN.isna()]
    worst = np.nanmax(np.abs(recovered.z.to_numpy(dtype=float)))
    lines = [
        f"- **Recovery**: the joint fit gives {_joint(joint, 'Ẽ')} and {_joint(joint, 'κ')}; over every "
        f"fitted quantity |z| ≤ {number(worst, 2)} (table below, section 1).",
        f"- **Calibration**: {calibration(coverage)}",
        f"- **The paper's claims**: {claims_counts(claims)}",
        f"- **Speed**: {speed_up(ratios)}",
        f"- **Hard cases**: {hard_case_verdict(hard)}",
    ]
    return "\n".join(lines)


def _joint(joint: pd.DataFrame, name: str) -> str:
    prefix, _, scale, unit = next(o for o in OVERVIEW if o[1] == name)
    r = joint[joint.quantity.str.startswith(prefix)].iloc[0]
    value = f"{number(r.estimate * scale, 4)} ± {number(r.se * scale, 2)}"
    value = f"({value}) × {unit}" if unit.startswith("10") else f"{value} {unit}"
    return (f"{name} = {value} (true "
            f"{number(r.truth * scale, 4)}, error {number(100 * r.rel_error, 2, signed=True)} %, "
            f"z = {number(r.z, 2, signed=True)})")


#: Reader's units of the recovered quantities: label prefix in `recovered.quantity`, name (unit), scale.
READER_UNITS = [("τ [s]", "τ (s)", 1.0), ("δ∞ [m]", "δ∞ (nm)", 1e9), ("a0 [m]", "a₀ (µm)", 1e6),
                ("Ẽ [Pa]", "Ẽ (MPa)", 1e-6), ("κ [m⁴/N s]", "κ (10⁻¹⁸ m⁴ N⁻¹ s⁻¹)", 1e18),
                ("v_c [m/s]", "v_c (µm s⁻¹)", 1e6)]


def recovered_table(recovered: pd.DataFrame):
    """The recovered-against-true table for a reader (Styler): each quantity in its usual unit."""
    rows = []
    for _, r in recovered.iterrows():
        prefix, name, scale = next((u for u in READER_UNITS if str(r.quantity).startswith(u[0])),
                                   (str(r.quantity), str(r.quantity), 1.0))
        remark = str(r.quantity)[len(prefix):].strip().strip("()")
        rows.append(dict(load="joint" if pd.isna(r.load_mN) else f"{r.load_mN:g}", quantity=name,
                         remark=remark,
                         truth=r.truth * scale, estimate=r.estimate * scale, se=r.se * scale,
                         err=100 * r.rel_error, z=r.z))
    return for_people(pd.DataFrame(rows),
                      {"load": "load (mN)", "quantity": "quantity (unit)", "remark": "fit", "truth": "true",
                       "estimate": "fitted", "se": "SE", "err": "error (%)", "z": "z"},
                      digits={"truth": 4, "estimate": 4, "se": 2, "err": 2, "z": 2}, signed=["err", "z"])
