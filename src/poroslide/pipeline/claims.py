"""The paper's quantitative claims, each checked by a computation of this project.

`claims_table` returns one row per quantitative statement of the paper: where it is (`section`: section
and paragraph), the statement, the paper's value, what this project computes, a verdict from the fixed
vocabulary `VERDICTS` (the term only), why that verdict (`why`, with the numbers) and the check
that decided it. Inputs are the workflow's products (truth, fits, friction data, model branch,
the benchmark's friction peak) and the paper's numbers (`poroslide.paper`), so the table is
rebuilt with every run and every verdict follows its check. The checks themselves are in
`claims_checks` (numbers) and in the `_…_rows` functions below (one per part of the paper).
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from .. import incompressible, paper
from ..contact import zeta_limit
from ..friction import energy_release_poro
from ..indentation import material_constants, static_scales
from ..sliding import friction_ratio_circular
from . import claims_checks as cc
from .analysis import peclet_table
from .regimes import regime_points
from .report import closure_table, friction_power_laws

#: The verdicts, each with its definition (shown above the claims table in the report).
VERDICTS = {
    "input recovered": "a parameter the synthetic data were drawn from, found again by this project's fit "
    "(within 3 standard errors): a check of the analysis, not of the paper's value",
    "reproduced": "this project's model or arithmetic gives the paper's value or behaviour, within the paper's "
    "stated uncertainty (or, for 'about'/'≈', within 10 %)",
    "partly reproduced": "part of the statement holds (e.g. a trend or a scaling) and part does not "
    "(e.g. the values); 'why' says which",
    "differs": "this project's computation contradicts the statement, or the paper contradicts itself; "
    "'why' gives the numbers",
    "misprint": "the paper's formula, value or unit is wrong as printed; the corrected form is reproduced "
    "(src/poroslide/ERRATA.md)",
    "depends on this project's extension": "the check rests on this project's friction law above Pe = 1 "
    "(MODEL §4; default closure α ≡ 0), which the paper does not give; "
    "'why' says what the extension finds",
    "not checkable on these data": "this run's data do not define a number the check needs (e.g. fewer "
    "points in a regime than the fit has parameters): no verdict; a run with more velocities decides it",
}
EXTENSION = "depends on this project's extension"
NOT_CHECKABLE = "not checkable on these data"
_NAN = re.compile(r"\bnan\b", re.IGNORECASE)
#: Relative tolerance of the paper's 'about', '≈', '∼' statements.
ABOUT = 0.1
#: Largest |z| of a recovered input.
Z_RECOVERED = 3.0
#: Largest |a/a0 − 1| (and 1 − ζ) of a contact that counts as the static disk.
DISK_TOL = 0.01

#: The paper's loads [mN]; its τ [s] and friction-peak velocities [mm/s] at those loads (`poroslide.paper`).
PAPER_LOADS_MN = tuple(1e3 * F for F in paper.LOADS)
PAPER_TAU = dict(zip(PAPER_LOADS_MN, paper.TAU))
PAPER_VC = dict(zip(PAPER_LOADS_MN, (1e3 * v for v in paper.V_PEAK)))
#: Loads [mN] and onset velocities [mm/s] of the cavitation check (paper, Results).
CAVITATION_LOADS_MN = tuple(1e3 * F for F in paper.CAVITATION_LOADS)
CAVITATION_V_MM_S = tuple(1e3 * v for v in paper.CAVITATION_ONSET_V)
ETA_WATER = cc.ETA_WATER


def _row(section, claim, paper_value, computed, verdict, why, check):
    if verdict not in VERDICTS:
        raise ValueError(f"claims: verdict {verdict!r} of the claim {claim!r} is not one of {list(VERDICTS)}")
    if _NAN.search(computed) and verdict != "misprint":
        # a number the check compares is undefined (too few data): any verdict drawn from it would be
        # the accident of a NaN comparison, so none is given
        verdict, why = NOT_CHECKABLE, "a number this check needs is undefined on this run's data (nan above)"
    return dict(
        section=section,
        claim=claim,
        paper_value=_minus(paper_value),
        computed_value=_minus(computed),
        verdict=verdict,
        why=_minus(why),
        check=check,
    )


#: Largest relative difference of two forms of one identity that counts as rounding.
IDENTITY_TOL = 1e-12


def _identity_row(section, claim, gap, where, whys, check):
    """A row for formulas that must agree (the paper's alternative forms): reproduced when their
    largest relative difference `gap` is rounding; `whys` = (reason if they agree, if not)."""
    holds = gap < IDENTITY_TOL
    return _row(section, claim, "identities", f"largest relative difference {gap:.1e} at {where}",
                "reproduced" if holds else "differs", whys[0] if holds else whys[1], check)


def _recovered_row(section, claim, paper_value, computed, name, z, check):
    """A row for a parameter the synthetic data were drawn from: input recovered when the fit's
    z = (fit − truth)/SE is within `Z_RECOVERED`."""
    found = abs(z) <= Z_RECOVERED
    why = (f"the joint fit finds the {name} the data were drawn from (z = {z:+.1f})" if found
           else f"the joint fit misses the truth (z = {z:+.1f})")
    return _row(section, claim, paper_value, computed, "input recovered" if found else "differs", why, check)


def _fmt(values, unit="", digits=3):
    return ", ".join(f"{v:.{digits}g}" for v in np.atleast_1d(values)) + (f" {unit}" if unit else "")


def _minus(text: str) -> str:
    """Unicode minus signs before the numbers of a text (not in exponents like 1e-18, nor in words)."""
    return re.sub(r"(?<![\w.])-(?=\.?\d)", "−", text)


def _about(x, target):
    return bool(np.all(np.abs(np.asarray(x, float) / target - 1) <= ABOUT))


class _Run:
    """The inputs of one table and the quantities several rows share."""

    def __init__(self, truth, per_load, material_fit, friction, branch):
        self.truth, self.per_load, self.fit, self.friction = (
            truth,
            per_load.sort_values("load_mN"),
            material_fit,
            friction,
        )
        self.R, self.e0 = truth["R_m"], truth["e0_m"]
        alpha0 = float(truth.get("alpha0", 0.0))
        self.closure = (
            "α ≡ 0" if alpha0 == 0 else f"α = {alpha0:g}(1 − ζ)"
        )  # the synthetic data's and the branch's
        self.E, self.kappa = truth["E_tilde_Pa"], truth["kappa_m4_per_N_s"]
        self.loads = np.array(PAPER_LOADS_MN)
        self.load_names = ", ".join(f"{L:g}" for L in self.loads) + " mN"
        self.sc = static_scales(self.R, self.e0, self.E, self.kappa, self.loads * 1e-3)
        self.pe = peclet_table(friction, per_load)
        self.regimes = regime_points(self.pe)
        self.laws = friction_power_laws(friction)
        self.branch = branch[branch.success.astype(bool)].sort_values("pe").reset_index(drop=True)
        self.pe_top = float(self.pe.Pe.max())
        self.vbar_peak = float(self.branch.vbar.iloc[int(np.argmax(self.branch.Ft_over_Fn.to_numpy()))])
        self.vbar_top = float(
            max(
                v * 1e-3 / float(static_scales(self.R, self.e0, self.E, self.kappa, L * 1e-3).v_c)
                for L, v in zip(friction.load_mN, friction.v_mm_s)
            )
        )


def claims_table(
    *,
    truth: dict,
    per_load: pd.DataFrame,
    material_fit: dict,
    friction: pd.DataFrame,
    branch: pd.DataFrame,
    peak: dict | None = None,
) -> pd.DataFrame:
    """Every quantitative statement of the paper, checked (see module docstring)."""
    run = _Run(truth, per_load, material_fit, friction, branch)
    rows = (
        _experimental_rows(run)
        + _friction_rows(run)
        + _shape_rows(run)
        + _model_rows(run)
        + _discussion_contact_rows(run)
        + _discussion_friction_rows(run, peak)
        + _appendix_rows(run)
    )
    return pd.DataFrame(rows)


# ---- Experimental details ---------------------------------------------------------------------------------
def _experimental_rows(run):
    rows = []
    e_swollen = paper.DRY_THICKNESS * paper.SWELLING_RATIO
    rows.append(
        _row(
            "Experimental: synthesis ¶3",
            "swollen thickness from dry thickness and swelling ratio",
            f"{paper.DRY_THICKNESS * 1e6:g} µm × {paper.SWELLING_RATIO:g} ≈ {paper.E0 * 1e6:g} µm",
            f"{e_swollen * 1e6:.3f} µm",
            "reproduced" if _about(e_swollen, paper.E0) else "differs",
            f"{100 * (e_swollen / paper.E0 - 1):+.1f} % from the stated {paper.E0 * 1e6:g} µm",
            "arithmetic",
        )
    )

    phi_data, phi_cav = cc.water_content(run)
    ok = min(phi_data.min(), phi_cav) > paper.WATER_CONTENT_GLASS
    rows.append(
        _row(
            "Experimental: friction set-up ¶2",
            "the water content φ stays above the glass-transition threshold during sliding",
            f"φ > {paper.WATER_CONTENT_GLASS:g}",
            f"lowest φ (contact centre, largest indentation δ of the friction data) {_fmt(phi_data)} at "
            + ", ".join(f"{L:g}" for L in phi_data.index)
            + f" mN; {phi_cav:.3f} at {max(CAVITATION_LOADS_MN):g} mN (static)",
            "reproduced" if ok else "differs",
            f"φ ≥ {min(phi_data.min(), phi_cav):.3f} {'>' if ok else '≤'} {paper.WATER_CONTENT_GLASS:g}: the "
            "film loses water where it is most compressed, at the centre of the static contact",
            "φ = 1 − (e0/S)/(e0 − δ): polymer volume per area e0/S conserved (S = swelling ratio), water "
            "drained by the compression δ = a²/(2R) (measured a; δ∞ at the largest cavitation load)",
        )
    )
    return rows


# ---- Results: friction against velocity (Fig. 2) -------------------------------------------------------------
def _friction_rows(run):
    rows = []
    var = cc.friction_variation(run.friction)
    paper_var = cc.paper_friction_variation()
    rows.append(
        _row(
            "Results ¶1 (Fig. 2)",
            "Ft varies by more than an order of magnitude over the velocity range",
            "max/min Ft > 10 per load",
            "max/min Ft of the synthetic data: "
            + _fmt(var.values)
            + " at "
            + ", ".join(f"{L:g}" for L in var.index)
            + " mN",
            EXTENSION,
            (
                "the data "
                + (
                    "vary by more than 10×"
                    if (var > 10).all()
                    else f"vary only {var.min():.2g}–{var.max():.2g}× per load"
                )
                + " (the fall above v_c is the extension's); the paper's own "
                f"exponents over its velocity range from its peaks give {_fmt(paper_var, digits=2)}× "
                f"({', '.join(f'{L:g}' for L in PAPER_LOADS_MN)} mN)"
            ),
            "max/min of Ft per load over the friction dataset; the paper's two power laws (Fig. 2) from its "
            "v_c to the ends of its velocity range",
        )
    )

    vc_model = np.asarray(run.sc.v_c) * 1e3
    vc_paper = np.array([PAPER_VC[L] for L in run.loads])
    peaks = dict(zip(run.laws.load_mN, run.laws.v_peak_mm_s))
    decreasing = bool((np.diff(vc_model) < 0).all() and (np.diff(vc_paper) < 0).all())
    ratio = vc_paper / vc_model
    verdict = "reproduced" if _about(vc_model, vc_paper) else "partly reproduced" if decreasing else "differs"
    rows.append(
        _row(
            "Results ¶1 (Fig. 2, 4)",
            "critical velocity v_c (friction peak), slightly decreasing with load, for " + run.load_names,
            _fmt(vc_paper, "mm/s"),
            "v_c = 4Ẽκ/a0: "
            + _fmt(vc_model, "mm/s")
            + "; friction peak of the synthetic data: "
            + _fmt([peaks.get(L, np.nan) for L in run.loads], "mm/s"),
            verdict,
            ("v_c decreases with load as observed (∝ Fn^−¼)" if decreasing else "the load dependence differs")
            + f"; the paper's values are {ratio.min():.2g}–{ratio.max():.2g}× the model's v_c"
            + (
                ""
                if verdict == "reproduced"
                else f" (the model's peak, at v/v_c = {run.vbar_peak:.2f}, is the extension's)"
            ),
            "Eq. v_c with the truth; argmax of Ft(v) per load",
        )
    )

    rise, fall = (pd.Series(cc.regime_exponent(run, r)) for r in ("rising", "falling"))
    low_ok = abs(rise.exponent - paper.FT_EXPONENT_LOW) <= paper.FT_EXPONENT_SE + 3 * rise.se
    rows.append(
        _row(
            "Results ¶1 (Fig. 2)",
            "exponent of Ft(v) below v_c",
            f"{paper.FT_EXPONENT_LOW:g} ± {paper.FT_EXPONENT_SE:g}",
            f"{rise.exponent:.3f} ± {rise.se:.3f} (synthetic data, {rise.n:.0f} points at Pe < 1); "
            "0.5 (model)",
            "reproduced" if low_ok else "differs",
            f"the data's {rise.exponent:.2f} ± {rise.se:.2f} is "
            + ("within" if low_ok else "outside")
            + f" {paper.FT_EXPONENT_LOW:g} ± {paper.FT_EXPONENT_SE:g} (+3 SE); the model's "
            "law is Ft ∝ √Pe (Eq. friction:force), exponent 0.5",
            "one slope shared by the loads, fitted over the points at Pe < 1 only (pipeline.regimes); "
            "SE from the residuals or the data's stated noise, whichever is larger",
        )
    )
    high_ok = abs(fall.exponent - paper.FT_EXPONENT_HIGH) <= paper.FT_EXPONENT_SE + 3 * fall.se
    rows.append(
        _row(
            "Results ¶1 (Fig. 2)",
            "exponent of Ft(v) above v_c",
            _minus(f"{paper.FT_EXPONENT_HIGH:g} ± {paper.FT_EXPONENT_SE:g}"),
            _minus(
                f"{fall.exponent:.3f} ± {fall.se:.3f} (synthetic data, {run.closure}, {fall.n:.0f} points)"
            ),
            EXTENSION,
            (
                f"the extension with {run.closure} "
                + (
                    "gives the paper's exponent"
                    if high_ok
                    else f"decays more slowly ({_minus(f'{fall.exponent:.2f}')})"
                )
                + "; the report's closure section "
                f"gives the α(ζ) that {_minus(f'{paper.FT_EXPONENT_HIGH:g}')} needs"
            ),
            "one slope shared by the loads, over the points past each load's friction maximum "
            "(pipeline.regimes); SE as above",
        )
    )

    f = cc.contact_frequency(run)
    rows.append(
        _row(
            "Results ¶1",
            "characteristic contact frequency v/a (a: a characteristic contact size)",
            f"< {paper.CONTACT_FREQUENCY_MAX:g} Hz",
            f"max v/a0 = {f['with_a0']:.2f} Hz (a0 = {f['a0_um']:.1f} µm, {f['load0']:g} mN); with the measured "
            f"a: max v/a = {f['with_a']:.1f} Hz ({f['load']:g} mN, {f['v']:g} mm/s, a/a0 = {f['a_over_a0']:.3f})",
            "reproduced" if f["with_a0"] < paper.CONTACT_FREQUENCY_MAX else "differs",
            f"with the paper's characteristic size a0, v/a0 {'<' if f['with_a0'] < paper.CONTACT_FREQUENCY_MAX else '≥'} "
            f"{paper.CONTACT_FREQUENCY_MAX:g} Hz; the {f['with_a']:.1f} Hz uses a contact "
            + (
                f"already below the incompressible bound (a/a0 = {f['a_over_a0']:.3f} < {f['bound']:.3f})"
                if f["a_over_a0"] < f["bound"]
                else f"above the incompressible bound {f['bound']:.3f}"
            ),
            "v/a0 with the fitted a0 and v/a with the measured a over the friction dataset; "
            "poroslide.incompressible.bound_ratio",
        )
    )

    cav = cc.cavitation(run)
    below = all(c["v_strongest"] < c["v_onset"] for c in cav)
    rows.append(
        _row(
            "Results ¶3 (Fig. 3)",
            "cavitation at the rear above a threshold velocity",
            "Fn ≳ 700 mN; above "
            + " and ".join(f"{v:g} mm/s ({L:g} mN)" for L, v in zip(CAVITATION_LOADS_MN, CAVITATION_V_MM_S)),
            "; ".join(
                f"{c['load']:g} mN: strongest suction {c['p_min'] / 1e6:.2f} MPa at {c['v_strongest']:.2g} mm/s "
                f"(v/v_c ≈ {c['vbar']:.2g}), {c['p_onset'] / 1e6:.2f} MPa at the observed onset {c['v_onset']:g} mm/s, "
                f"a suction as strong from {c['v_from']:.2g} mm/s on"
                for c in cav
            ),
            "differs" if below else "reproduced",
            (
                f"in the model the trailing suction is strongest near v_c (at v/v_c = {cav[0]['vbar']:.2f}) and "
                "weakens at higher v, "
                "so a pressure threshold reached at the observed onset would be reached at lower velocities "
                "first: the model would cavitate below, not above, the observed onset velocity"
            )
            if below
            else "the model's suction still grows at the observed onset velocities",
            "min p = p0 min p̄ on the trailing axis along the branch (contact solver; v/v_c of the strongest "
            "suction by bounded minimization); 'from': lowest v where min p reaches its value at the onset",
        )
    )
    return rows


# ---- Results: contact shape (Figs. 4, 5), EHL, collapse (Fig. 6) ------------------------------------------------
def _shape_rows(run):
    rows = []
    disk = cc.disk_and_shrink(run)
    ok = (
        disk["model_disk"] and disk["model_shrinks"] and disk["data_disk"] < DISK_TOL and disk["data_shrinks"]
    )
    rows.append(
        _row(
            "Abstract; Results ¶6 (Fig. 5); Results ¶8 (Fig. 6); Discussion ¶1",
            "below Pe = 1 (v < v_c) the contact is the static disk; above, it shrinks and turns asymmetric",
            "a = a0, ζ ≈ 1 for Pe < 1; a and ζ decrease for Pe > 1",
            f"model: ā = ζ = 1 exactly for Pe ≤ 1, ā = {disk['abar_above']:.4f}, ζ = {disk['zeta_above']:.4f} at "
            f"Pe = {disk['pe_above']:g}; data: max |a/a0 − 1| = {disk['data_disk']:.2g} at Pe < 1, a/a0 ≤ "
            f"{disk['data_max_above']:.3f} and ζ ≤ {disk['data_zeta_above']:.3f} at Pe > {disk['pe_split']:g}",
            "reproduced" if ok else "differs",
            "the disk is exact below Pe = 1 and both ā and ζ fall above it"
            if ok
            else "the data or the model leave the disk on the wrong side of Pe = 1",
            "contact solver at Pe = 0.99 and just above 1; Péclet table of the friction data",
        )
    )

    s = cc.fig4_scene(run)
    ok = (
        s["v_low"] < s["v_c"] < s["v_high"]
        and abs(s["a_low"] - 1) < DISK_TOL
        and s["zeta_low"] > 1 - DISK_TOL
        and s["a_high"] < 1 - DISK_TOL
        and s["zeta_high"] < 1 - DISK_TOL
    )
    rows.append(
        _row(
            "Results ¶4 (Fig. 4)",
            f"at {s['load']:g} mN the contact at the slowest velocity is the static "
            "circle, at the fastest it is smaller and lost at the trailing edge",
            "circular at 10⁻³ mm/s < v_c; smaller, trailing edge lost at 1 mm/s > v_c",
            f"v = {s['v_low']:g} mm/s: a/a0 = {s['a_low']:.3f}, ζ = {s['zeta_low']:.3f}; v = {s['v_high']:g} mm/s: "
            f"a/a0 = {s['a_high']:.3f}, ζ = {s['zeta_high']:.3f} (v_c = {s['v_c']:.2g} mm/s)",
            "reproduced" if ok else "differs",
            "the slow contact is the disk within 1 %, the fast one is smaller with a shortened rear (ζ < 1)"
            if ok
            else "the scene does not show the disk and the shrunk, asymmetric contact",
            "measured a, b of the friction dataset at the largest load's slowest and fastest velocity",
        )
    )

    z = cc.zeta_course(run)
    rise = z["rise"] > 3 * z["noise"]
    rows.append(
        _row(
            "Results ¶6 (Fig. 5)",
            "ζ first decreases, then increases at the highest velocities",
            "ζ has a minimum, then rises",
            f"data: ζ at the highest velocity minus its minimum {_fmt(z['rises'], digits=2)} per load (noise "
            f"of ζ {z['noise']:.1g}); model: ζ along the branch {'monotone' if z['branch_monotone'] else 'not monotone'}",
            "reproduced" if rise else "differs",
            "the data rise past their minimum"
            if rise
            else "the model's ζ falls monotonically toward ζ∞ and the synthetic data never rise; the paper "
            "attributes the rise to physics outside its model (the layer turning incompressible)",
            "b/a of the friction dataset per load; ζ along the computed branch",
        )
    )

    both = cc.concomitant_decrease(run)
    rows.append(
        _row(
            "Results ¶7",
            "above the threshold velocity both the contact area and Ft decrease",
            "a and Ft fall together above v_c",
            f"past each load's friction maximum: a falls in {both['a']}, Ft in {both['Ft']} of "
            f"{both['n']} velocity steps",
            EXTENSION,
            "the shrinking contact is the model's (no closure); the falling Ft is the extension's, which "
            + ("falls at every step" if both["Ft"] == both["n"] else "does not always fall"),
            "consecutive velocity steps of the friction dataset past each load's maximum",
        )
    )

    h = cc.ehl_lift(run)
    ok = (
        abs(np.log10(h["lift_paper"] / paper.EHL_LIFT)) <= 0.5
        and h["orders_below"] >= paper.EHL_ORDERS_BELOW_FN - 0.5
    )
    rows.append(
        _row(
            "Results ¶7 (EHL)",
            f"EHL lift force (h0 = {paper.EHL_GAP * 1e9:g} nm)",
            f"order {paper.EHL_LIFT:.0e} N, {paper.EHL_ORDERS_BELOW_FN} orders below Fn",
            f"{h['lift_paper']:.2g} N with μ = {paper.MU_LAMBDA[0] / 1e6:g}, λ = {paper.MU_LAMBDA[1] / 1e6:g} MPa; "
            f"{h['lift_fixed']:.2g} N with μ, λ from Ẽ; Fn/F_l = 10^{h['orders_below']:.1f}–10^{h['orders_max']:.1f}",
            "reproduced" if ok else "differs",
            f"the lift is within half a decade of {paper.EHL_LIFT:.0e} N and {h['orders_below']:.1f}–"
            f"{h['orders_max']:.1f} decades below the loads"
            if ok
            else "the order of magnitude differs",
            f"Sekimoto–Leibler/Skotheim–Mahadevan scaling with η = {ETA_WATER * 1e3:g} mPa s at the data's "
            f"fastest v = {h['v']:g} mm/s",
        )
    )

    col = cc.collapse(run)
    ok = col["z_max"] <= 3
    rows.append(
        _row(
            "Results ¶8 (Fig. 6); Discussion ¶6",
            "a/a0 and Ft/Fn of all loads collapse on master curves in Pe",
            "one curve for all loads",
            f"Ft/Fn at equal Pe across loads: intercepts of the shared Pe-law at Pe < 1 spread "
            f"{100 * col['spread_low']:.1f} % (largest difference {col['z_max']:.1f} SE); past the peak, "
            f"interpolated at equal Pe, Ft/Fn differs by ≤ {100 * col['ft_high']:.1f} % and a/a0 by ≤ "
            f"{100 * col['a_high']:.1f} %",
            "reproduced" if ok else "differs",
            (
                "in the model Ft/Fn and a/a0 depend on Pe alone, so the synthetic data collapse by "
                "construction; the spread is the noise"
                if ok
                else "the loads do not collapse"
            ),
            "log(Ft/Fn) = c_L + k log Pe over Pe < 1 (one slope, an intercept per load); log–log "
            "interpolation between loads over their common Pe range past the peak",
        )
    )
    return rows


# ---- Poroelastic contact model -----------------------------------------------------------------------------
def _model_rows(run):
    rows = []
    gap = cc.static_forms(run)
    rows.append(
        _identity_row(
            "Model (Eqs. radius_equilibrium, tau, v_c); Appendix A (Eqs. tau, delta_inf, a_infty)",
            "the static scales' alternative forms agree: a0 = √(2Rδ∞) = (4Re0Fn/πẼ)^¼, "
            "τ = (1/2κ)(Re0Fn/πẼ³)^½ = a0²/(4κẼ), 2Fn/(πa0²) = Ẽa0²/(2Re0)",
            gap, run.load_names, ("the forms agree to rounding", "the forms disagree"),
            "each form evaluated with the truth's R, e0, Ẽ, κ",
        )
    )

    pe = cc.peclet_forms(run)
    ok = pe["gap"] < 1e-12 and pe["compressed_below"] and not pe["compressed_above"]
    rows.append(
        _row(
            "Model (Eqs. peclet, peclet:2, velocity_cond, sigma_0irc1)",
            "Pe = τv/a = (v/v_c)(a0/a), so v < v_c ⇔ Pe < 1 at a = a0, and the disk is under "
            "compression exactly when Pe < 1",
            "identities",
            f"largest |τv/a ÷ (v/v_c)(a0/a) − 1| = {pe['gap']:.1e} over the friction data; min σ̄ of the disk "
            f"{pe['min_below']:.2g} at Pe = {pe['pe_below']:g}, {pe['min_above']:.2g} at Pe = {pe['pe_above']:g}",
            "reproduced" if ok else "differs",
            "both forms agree and σ̄ = (1 − r̄²)(1 + Pe x̄) turns negative just above Pe = 1"
            if ok
            else "the forms or the compression condition disagree",
            "fitted τ, a0 and truth's v_c on the Péclet table; σ̄ on a polar grid of the unit disk",
        )
    )

    ratio = cc.pressure_prefactor(run)
    rows.append(
        _row(
            "Model (Eq. p_circ:Pe); Appendix C",
            "pore pressure at Pe < 1 in terms of Fn",
            "prefactor Fn/(2π a0²)",
            f"Eq. p_circ gives {ratio:.6g} × the printed form: prefactor 2Fn/(π a0²)",
            "misprint" if abs(ratio - 1) > 1e-9 else "reproduced",
            "a factor 4 (ERRATA #1): p̄ = Pe x̄(1 − r̄²)" if abs(ratio - 1) > 1e-9 else "the forms agree",
            "Eq. p_circ (v r (a0² − r²) cosθ/(8Re0κ)) against Eq. p_circ:Pe with Pe = τv/a0, truth's set-up",
        )
    )
    return rows


# ---- Discussion: contact (Figs. 6 top, 7), incompressible bound -------------------------------------------------
def _discussion_contact_rows(run):
    rows = []
    pe1, pe30 = (cc.contact_pe(p) for p in paper.PE_FIG7)
    ok = pe1.abar == 1 and pe1.zeta == 1 and pe30.abar < 1 and pe30.zeta < 1
    rows.append(
        _row(
            "Discussion ¶1 (Fig. 7 top)",
            f"the computed contact is circular with a/a0 = 1 at Pe = "
            f"{paper.PE_FIG7[0]:g}, asymmetric with a/a0 < 1 at Pe = {paper.PE_FIG7[1]:g}",
            "a/a0 = 1 (circle); a/a0 < 1, asymmetric",
            f"Pe = {paper.PE_FIG7[0]:g}: ā = {pe1.abar:.4f}, ζ = {pe1.zeta:.4f}; Pe = {paper.PE_FIG7[1]:g}: "
            f"ā = {pe30.abar:.4f}, ζ = {pe30.zeta:.4f}",
            "reproduced" if ok else "differs",
            "as stated" if ok else "the computed shapes differ",
            "contact solver (lightning)",
        )
    )

    lift = cc.lift(run)
    ok = abs(lift["pe1"]) < 1e-12 and lift["antisym"] < 1e-12 and lift["pe30"] > 0
    rows.append(
        _row(
            "Discussion ¶1 (Fig. 7 bottom)",
            "the pore pressure's net normal force is zero at Pe = 1 "
            "(symmetric profile) and a positive lift at Pe = 30",
            "zero at Pe = 1; lift > 0 at Pe = 30",
            f"∫∫p̄ dĀ / (π/2) = {lift['pe1']:.1g} at Pe = {paper.PE_FIG7[0]:g} (|p̄(x) + p̄(−x)| ≤ "
            f"{lift['antisym']:.1g}); {lift['pe30']:.3f} at Pe = {paper.PE_FIG7[1]:g}",
            "reproduced" if ok else "differs",
            f"at Pe = {paper.PE_FIG7[1]:g} the pore pressure carries {100 * lift['pe30']:.0f} % of the load"
            if ok
            else "the lift does not behave as stated",
            "lift = ∫∫ p̄ dĀ of the computed contacts (share of the load π/2); p̄ on the sliding axis",
        )
    )

    sw = cc.sweep(run)
    amp_up, asym_up = bool((np.diff(sw["amplitude"]) > 0).all()), bool((np.diff(sw["asymmetry"]) > 0).all())
    rows.append(
        _row(
            "Discussion ¶1",
            "the amplitude of the pore pressure and its asymmetry both increase with Pe",
            "both increase with Pe (Pe > 1)",
            f"max p̄ − min p̄ from {sw['amplitude'][0]:.3f} to {sw['amplitude'][-1]:.3f}, max p̄/|min p̄| from "
            f"{sw['asymmetry'][0]:.3f} to {sw['asymmetry'][-1]:.3f} over Pe = {sw['pe'][0]:.3g}–{sw['pe'][-1]:.3g}",
            "reproduced" if amp_up and asym_up else "partly reproduced" if amp_up or asym_up else "differs",
            f"amplitude {'rises' if amp_up else 'does not rise'} monotonically, asymmetry "
            f"{'rises' if asym_up else 'does not rise'} monotonically (the suction alone peaks near v_c)",
            "p̄ on the sliding axis of the computed contacts, v/v_c on a grid of 8 per decade up to the data's",
        )
    )

    z50 = cc.contact_pe(50.0)
    rows.append(
        _row(
            "Discussion ¶2; Appendix B (Fig. SI2_Fig1)",
            "asymmetry ζ of the computed contact at Pe = 50",
            f"{paper.ZETA_AT_PE50:g}",
            f"{z50.zeta:.4f} (error ≤ {z50.error:.0e})",
            "reproduced" if abs(z50.zeta - paper.ZETA_AT_PE50) <= 0.01 else "differs",
            f"{z50.zeta - paper.ZETA_AT_PE50:+.4f}, within the paper's last digit (±0.01)"
            if abs(z50.zeta - paper.ZETA_AT_PE50) <= 0.01
            else "off by more than the paper's last digit",
            "Pe > 1 contact solver (lightning), checked against scikit-fem in the tests",
        )
    )

    zeta_top = cc.contact_pe(min(run.pe_top, 1e12)).zeta if run.pe_top > 1 else 1.0
    zmin_data = float(run.pe.zeta.min())
    rows.append(
        _row(
            "Discussion ¶2",
            "the minimum measured ζ (about 0.7) is consistent with the model "
            f"(ζ = {paper.ZETA_AT_PE50:g} at Pe = 50)",
            f"ζ_min ≈ {paper.ZETA_MIN_MEASURED:g}",
            f"model ζ at the data's highest Pe = {run.pe_top:.3g}: {zeta_top:.3f}; lowest ζ of the synthetic "
            f"data {zmin_data:.3f}; ζ∞ = {zeta_limit():.6f}",
            "reproduced" if _about(zeta_top, paper.ZETA_MIN_MEASURED) else "differs",
            f"over the experiment's velocities the model reaches ζ = {zeta_top:.2f}, "
            f"{100 * (1 - zeta_top / paper.ZETA_MIN_MEASURED):.0f} % below the measured minimum, which is "
            "followed by a rise the model lacks",
            "contact solver at the largest Pe of the Péclet table",
        )
    )

    mono = cc.zeta_course(run)["branch_monotone"]
    rows.append(
        _row(
            "Discussion ¶3",
            "the model does not predict the increase of ζ at the highest velocities",
            "no rise of ζ in the model",
            f"ζ along the branch (Pe {run.branch.pe.min():.2g}–"
            f"{run.branch.pe.max():.3g}) {'monotone non-increasing' if mono else 'not monotone'}; ζ → ζ∞ = {zeta_limit():.4f}",
            "reproduced" if mono else "differs",
            "the model's ζ only falls" if mono else "the computed ζ rises somewhere",
            "computed branch",
        )
    )

    bound, _ = incompressible.bound_ratio(run.R, run.e0, run.E, run.loads * 1e-3, nu=paper.NU)
    target = np.asarray(paper.A_OVER_A0_INCOMPRESSIBLE)
    tol = float(np.min(np.abs(np.diff(target)))) / 2  # the paper's values are multiples of their spacing
    slope = np.polyfit(np.log(run.loads), np.log(bound), 1)[0]
    slope_paper = np.polyfit(np.log(run.loads), np.log(target), 1)[0]
    slope_tol = 2 * tol / target.min() / np.log(run.loads.max() / run.loads.min())
    values_ok, slope_ok = bool((np.abs(bound - target) <= tol).all()), abs(slope - slope_paper) <= slope_tol
    verdict = (
        "reproduced"
        if values_ok and slope_ok
        else "partly reproduced"
        if slope_ok or values_ok
        else "differs"
    )
    rows.append(
        _row(
            "Discussion ¶3",
            "incompressible-layer a/a0 at " + run.load_names + " (Perriot's layered model)",
            _fmt(target),
            "thin bonded incompressible layer (ν = "
            + f"{paper.NU:g}, no shear at the sphere): "
            + _fmt(bound)
            + f"; load exponent {slope:.3f} (paper's values: {slope_paper:.3f})",
            verdict,
            (
                f"the load dependence agrees (within ±{slope_tol:.3f})"
                if slope_ok
                else "the load dependence differs"
            )
            + "; the values "
            + (
                "agree"
                if values_ok
                else f"are {100 * (bound / target - 1).min():.0f}–{100 * (bound / target - 1).max():.0f} % "
                "above Perriot's (the thin-layer limit drops finite-thickness terms)"
            )
            + f" (tolerance ±{tol:.3g}, half the spacing of the paper's values)",
            "poroslide.incompressible.bound_ratio (closed form checked against an obstacle-problem solution)",
        )
    )

    top = cc.highest_velocity_contacts(run)
    under = [f"{L:g} mN: {a:.3f} < {b:.3f}" for L, a, b in zip(run.loads, top["abar"], bound) if a < b]
    rows.append(
        _row(
            "Discussion ¶3",
            "the incompressible a/a0 lies below the a/a0 measured at the highest Pe, so it is a lower bound",
            "a/a0(highest Pe) > a/a0(incompressible)",
            "model ā at each load's highest velocity: "
            + _fmt(top["abar"])
            + "; measured a/a0: "
            + _fmt(top["measured"])
            + "; bound: "
            + _fmt(bound),
            "differs" if under else "reproduced",
            (
                "the model's contact falls below the bound (" + "; ".join(under) + "): the foundation model "
                "keeps shrinking where an incompressible layer could not"
            )
            if under
            else "every contact stays above the bound",
            "contact solver at the highest velocity of each load; measured a and fitted a0",
        )
    )
    return rows


# ---- Discussion: friction (Eqs. Gporo … friction:force, Gapp_Pe_gt_1) --------------------------------------------
def _discussion_friction_rows(run, peak):
    rows = []
    G = [energy_release_poro(cc.contact_pe(1.0), L * 1e-3, run.R) for L in run.loads]
    unit_ok = cc.dimensions_of_force_over_length() == paper.G_PORO_UNIT_PRINTED
    order_ok = bool(np.all(np.abs(np.log10(np.asarray(G) / paper.G_PORO_ORDER)) <= 1))
    rows.append(
        _row(
            "Discussion ¶4 (Eq. Gporo); Appendix C",
            "energy dissipated per unit crack area G_poro",
            f"order {paper.G_PORO_ORDER:g} J m⁻¹ (sic)",
            _fmt(G, "J m⁻²") + " at Pe = 1",
            "reproduced" if unit_ok else "misprint",
            ("" if unit_ok else "the unit of Fn Pe/(6πR) is J m⁻², not J m⁻¹ (ERRATA #3); ")
            + ("the order of magnitude is reproduced" if order_ok else "the order of magnitude differs"),
            "Eq. Gporo = Fn Pe/(6πR) (dimensions of N/m against the printed unit); Appendix C integral "
            "checked by quadrature in the tests",
        )
    )

    g = cc.dissipation_above_pe1(run)
    rows.append(
        _row(
            "Discussion ¶4",
            "for Pe > 1 the dissipated energy has the same order of magnitude",
            "same order as at Pe = 1",
            f"G_poro(Pe)/G_poro(1) = {g['min']:.2f}–{g['max']:.2f} over Pe = 1–"
            f"{g['pe_max']:.3g} (the data's range)",
            EXTENSION,
            "the extension's dissipation (1/R)∫∫|p x| dA on the computed contact stays within "
            + (
                "one order of magnitude"
                if g["max"] < 10 and g["min"] > 0.1
                else "more than an order of magnitude"
            ),
            "G_poro = 2Fn J/(π² R ā) along the computed branch",
        )
    )

    es = cc.e_star()
    ok = abs(es["oedometric"] - es["plane_strain"]) < 1e-12 and _about(
        es["oedometric"], paper.E_STAR_OVER_E_TILDE
    )
    rows.append(
        _row(
            "Discussion ¶5",
            "E* = E/(1−ν²) = Ẽ(1−2ν)/(1−ν)² ≈ Ẽ/3",
            "E*/Ẽ ≈ 1/3",
            f"E*/Ẽ = {es['oedometric']:.4f} (ν = {paper.NU:g}); from E/(1−ν²): {es['plane_strain']:.4f}; "
            f"{es['at_half']:.2g} at ν = 0.5",
            "reproduced" if ok else "differs",
            f"Ẽ/{1 / es['oedometric']:.2f}; note E* → 0 as ν → 0.5 (the undrained limit)"
            if ok
            else "the forms disagree or are far from Ẽ/3",
            "E = Ẽ(1+ν)(1−2ν)/(1−ν) from Eq. oedometric",
        )
    )

    chain = cc.friction_chain(run)
    rows.append(
        _identity_row(
            "Discussion ¶5 (Eqs. Gapp, shear_stress_Pe, friction:force)",
            "G_app = G_poro with E* = Ẽ/3 gives σf = (ẼFn/(18πRe0))^½ √Pe and Ft = σf π a0² = (√2/3)Fn√Pe",
            chain, run.load_names, ("the chain of equations is consistent", "the chain is inconsistent"),
            "each equation evaluated with the truth's set-up at Pe = 0.5",
        )
    )

    ratio1 = float(friction_ratio_circular(1.0))
    rows.append(
        _row(
            "Discussion ¶6",
            "Ft/Fn at Pe = 1",
            f"∼ {paper.FRICTION_RATIO_AT_PE1:g}",
            f"{ratio1:.3f}",
            "reproduced" if _about(ratio1, paper.FRICTION_RATIO_AT_PE1) else "differs",
            f"(√2/3)√1 = {ratio1:.3f}, {100 * (ratio1 / paper.FRICTION_RATIO_AT_PE1 - 1):+.0f} %",
            "Eq. friction:force",
        )
    )

    k = cc.peclet_exponent(run)
    ok = abs(k["exponent"] - paper.FRICTION_PE_EXPONENT) <= 3 * k["se"]
    rows.append(
        _row(
            "Discussion ¶6 (Fig. 6 bottom)",
            "Ft/Fn ∝ Pe^0.5 fits the data reasonably well",
            f"exponent {paper.FRICTION_PE_EXPONENT:g}",
            f"{k['exponent']:.3f} ± {k['se']:.3f} (synthetic data at Pe < 1, {k['n']} points); 0.5 (model)",
            "reproduced" if ok else "differs",
            "the model's law is exactly 0.5 and the synthetic data, drawn from it, agree within 3 SE"
            if ok
            else "the data's exponent is more than 3 SE from 0.5",
            "log(Ft/Fn) = c_L + k log Pe over Pe < 1 (one slope, an intercept per load)",
        )
    )

    inc = cc.exponent_consistency(run)
    consistent = (
        abs(inc["pe_vs_v"] * paper.FRICTION_PE_EXPONENT - paper.FT_EXPONENT_LOW)
        <= paper.FT_EXPONENT_SE + 3 * inc["pe_vs_v_se"]
    )
    rows.append(
        _row(
            "Results ¶1 (Fig. 2) with Discussion ¶6 (Fig. 6)",
            "Ft ∝ v^0.25 below v_c and Ft/Fn ∝ Pe^0.5, while a = a0 so that Pe ∝ v",
            f"{paper.FT_EXPONENT_LOW:g} and {paper.FRICTION_PE_EXPONENT:g}",
            f"d log Pe/d log v at Pe < 1 = {inc['pe_vs_v']:.4f} ± {inc['pe_vs_v_se']:.1g} (data); so Ft/Fn ∝ "
            f"Pe^{paper.FRICTION_PE_EXPONENT:g} means Ft ∝ v^{inc['pe_vs_v'] * paper.FRICTION_PE_EXPONENT:.3f}",
            "reproduced" if consistent else "differs",
            "the two exponents are consistent"
            if consistent
            else "inside the paper: with a = a0 (which the paper reports below v_c) Pe ∝ v, so both laws cannot "
            f"hold; the data give {inc['ft_vs_v']:.2f} for Ft(v) and {inc['ft_vs_pe']:.2f} for Ft/Fn(Pe), equal",
            "one slope shared by the loads at Pe < 1: log Pe on log v, log Ft on log v, log(Ft/Fn) on log Pe",
        )
    )

    span = cc.peclet_span(run)
    ok = abs(span["data"] - paper.PE_DECADES) <= 0.5
    rows.append(
        _row(
            "Discussion ¶6",
            "the friction data span only about 1.5 decades of Pe",
            f"{paper.PE_DECADES:g} decades",
            f"synthetic data: {span['data']:.2f} decades (Pe {span['pe_min']:.2g}–"
            f"{span['pe_max']:.3g}), {span['below']:.2f} of them at Pe < 1; the paper's τ, a0 and velocity "
            f"range give at least {span['paper_min']:.2f} decades",
            "reproduced" if ok else "differs",
            "as stated"
            if ok
            else "with the paper's τ and 3 decades of velocity, Pe spans more than "
            f"{span['paper_min']:.1f} decades (a ≤ a0 only widens it); the 1.5 may mean the points the 0.5 "
            "line is drawn through",
            "log10 of the Péclet table's range; τ v/a0 at the paper's velocity ends",
        )
    )

    d = cc.low_load_discrepancy(run)
    rows.append(
        _row(
            "Discussion ¶6",
            f"discrepancy at the lowest load ({d['load']:g} mN) from the Pe^0.5 law",
            f"the {d['load']:g} mN points deviate",
            f"{d['load']:g} mN intercept minus the others' {100 * d['rel']:+.1f} % ({d['z']:+.1f} SE)",
            "reproduced" if abs(d["z"]) > 3 else "differs",
            "the lowest load deviates in the data"
            if abs(d["z"]) > 3
            else "the model has no load-dependent extra dissipation, so the synthetic data show none",
            "log(Ft/Fn) = c_L + k log Pe over Pe < 1: the lowest load's c_L against the mean of the others'",
        )
    )

    b = run.branch
    pe_peak = float(b.pe.iloc[int(np.argmax(b.Ft_over_Fn.to_numpy()))])
    data_peaks = cc.data_peak_pe(run)
    rows.append(
        _row(
            "Abstract; Results ¶8 (Fig. 6)",
            "the friction peak is at Pe close to 1",
            "Pe ≈ 1",
            f"Pe = {pe_peak:.2f} (model, {run.closure}); data peaks at Pe = {_fmt(data_peaks, digits=2)}",
            EXTENSION,
            (
                f"the extension peaks at Pe = {pe_peak:.2f}, "
                + ("close to 1" if 0.5 < pe_peak < 3 else "far from 1")
                + "; below Pe = 1 the paper's law only rises"
            ),
            "argmax of the model's Ft/Fn over the computed branch; argmax of Ft per load in the Péclet table",
        )
    )
    if peak is not None:  # the benchmark's precise maximum (bench_contact.py, table "peak")
        gap, spread = float(peak["pe_minus_sqrt3"]), float(peak.get("pe_spread", np.nan))
        n_est = int(peak.get("param", 1))  # independent estimates behind the spread (1 in the quick set)
        resolved = n_est >= 2 and np.isfinite(spread) and abs(gap) > 10 * spread
        rows.append(
            _row(
                "(not in the paper)",
                "the friction peak of this project's extension (α ≡ 0) at Pe* = √3?",
                "(not in the paper)",
                f"Pe* = {float(peak['pe']):.6f}, Pe* − √3 = {gap:.3g} (spread of {n_est} estimates {spread:.2g}); "
                f"ζ* = {float(peak['zeta']):.6f}, Ft/Fn* = {float(peak['FtFn']):.6f}",
                EXTENSION,
                "Pe* is not √3: the gap is far above the estimates' spread"
                if resolved
                else "the estimates do not resolve Pe* − √3 in this case set (run the default benchmarks)",
                "maximum of Ft/Fn along the branch from Chebyshev fits at rtol 1e-13 (benchmarks/bench_contact.py)",
            )
        )

    a = cc.closure_shape(closure_table(run.branch))
    rows.append(
        _row(
            "Discussion ¶7 (Eq. Gapp_Pe_gt_1)",
            "α(ζ) is positive, a decreasing function of ζ, and 0 at ζ = 1",
            "α > 0, dα/dζ < 0, α(1) = 0",
            f"α giving Ft ∝ v^{_minus(f'{paper.FT_EXPONENT_HIGH:g}')}: ≥ {a['min']:.2g}, zero at ζ = {a['zeta_zero']:.3f}, largest {a['max']:.3f} at "
            f"ζ = {a['zeta_max']:.3f}, {a['end']:.3f} at ζ = {a['zeta_end']:.3f}",
            EXTENSION,
            (
                "within the extension α is "
                + (
                    "monotone in ζ"
                    if a["monotone"]
                    else "not monotone in ζ (it rises, then falls as ζ decreases)"
                )
                + f" and vanishes at the extension's friction peak ζ = {a['zeta_zero']:.3f}, "
                "not at ζ = 1"
            ),
            "report.closure_table on the computed branch (α = (Ft/Fn)²_α=0 − target²)",
        )
    )

    s = cc.stress_ratio(run)
    ok = s["min_above"] >= 10
    rows.append(
        _row(
            "Discussion ¶7",
            "σn ≫ σf in the experiments",
            "σn/σf ≫ 1",
            f"σn/σf = Fn/Ft: {_fmt(s['at_peaks'], digits=3)} at each load's friction peak, {s['min']:.2f}–{s['max']:.1f} "
            f"over the data ({s['min_above']:.2f}–{s['max_above']:.1f} at Pe > 1); {s['at_pe1']:.2f} from "
            "Eq. friction:force at Pe = 1",
            "reproduced" if ok else "differs",
            "σn/σf exceeds 10 wherever Pe > 1"
            if ok
            else f"near the friction peak σn/σf is only {s['min']:.2f} (the paper's own Ft/Fn ≈ 0.5 at Pe = 1 "
            f"gives {s['at_pe1']:.2f})",
            "σn = Fn/A, σf = Ft/A on the same area A",
        )
    )

    fs = cc.friction_stress_trend(run)
    rows.append(
        _row(
            "Discussion ¶7",
            "the frictional stress decreases with increasing velocity when Pe > 1",
            "σf falls with v at Pe > 1",
            f"σf = Ft/A ∝ v^{fs['exponent']:.3f} ± {fs['se']:.3f} past the peak "
            f"(A = πa(a + b)/2, {fs['n']} points)",
            EXTENSION,
            (
                f"with {run.closure} the friction stress "
                + ("falls" if fs["exponent"] < 0 else "rises")
                + " past the peak: "
                "the contact shrinks faster than Ft"
                * (fs["exponent"] >= 0)
                + "; the paper's decrease needs the α σn² term"
            ),
            "one slope shared by the loads over the falling regime (pipeline.regimes)",
        )
    )
    return rows


# ---- Appendices A–C ---------------------------------------------------------------------------------------------
def _appendix_rows(run):
    rows = []
    pl = run.per_load
    true_tau = {r["load_mN"]: r["tau_s"] for r in run.truth["loads"]}
    z_tau = np.array([(r.tau_s - true_tau[r.load_mN]) / r.tau_se_s for r in pl.itertuples()])
    rms = pl.rms_a_m.to_numpy() * 1e6
    noise = run.truth.get("noise", {}).get("indentation_a_um", np.nan)
    rows.append(
        _row(
            "Appendix A ¶3 (Fig. SI1)",
            "poroelastic times τ from fits of Eq. poro_indent, Fn = " + run.load_names,
            _fmt([PAPER_TAU[L] for L in run.loads], "s"),
            "truth "
            + _fmt([true_tau[L] for L in pl.load_mN], "s")
            + "; fitted "
            + _fmt(pl.tau_s, "s")
            + f" (z = {_fmt(z_tau, digits=2)}); rms residual {_fmt(rms, 'µm', 2)} (noise {noise:g} µm)",
            "input recovered" if np.all(np.abs(z_tau) <= Z_RECOVERED) else "differs",
            f"the fits find the τ the data were drawn from (|z| ≤ {np.abs(z_tau).max():.1f})"
            if np.all(np.abs(z_tau) <= Z_RECOVERED)
            else "a fitted τ is more than 3 SE from its truth",
            "per-load fits of the synthetic indentation data (Eq. poro_indent)",
        )
    )

    tau_paper = np.array([PAPER_TAU[L] for L in run.loads])
    ratios_model = np.sqrt(run.loads / run.loads[0])
    ok = _about(tau_paper / tau_paper[0], ratios_model)
    rows.append(
        _row(
            "Appendix A ¶3 with Model (Eq. tau)",
            "the three τ follow τ = a0²/(4κẼ) ∝ Fn^½ with one (Ẽ, κ)",
            "ratios " + _fmt(tau_paper / tau_paper[0]),
            "τ ∝ Fn^½ fixes the ratios at " + _fmt(ratios_model),
            "reproduced" if ok else "differs",
            "the paper's ratios match" if ok else "no single (Ẽ, κ) gives the paper's three τ",
            "Eq. tau with Eq. radius_equilibrium",
        )
    )

    Ef, Ese = run.fit["E_tilde_Pa"], run.fit["E_tilde_se_Pa"]
    zE = (Ef - run.E) / Ese
    rows.append(
        _recovered_row(
            "Appendix A ¶4",
            "oedometric modulus Ẽ",
            f"{paper.E_TILDE / 1e6:g} ± {paper.E_TILDE_SE / 1e6:g} MPa",
            f"{Ef / 1e6:.2f} ± {Ese / 1e6:.2f} MPa (joint fit; truth {run.E / 1e6:g} MPa)",
            "Ẽ", zE, "joint fit of the three indentation curves (Ẽ, κ shared)",
        )
    )

    kf, kse = run.fit["kappa_m4_per_N_s"], run.fit["kappa_se_m4_per_N_s"]
    zk = (kf - run.kappa) / kse
    k_lo, k_hi = paper.KAPPA_RANGE
    k_range = f"{k_lo:.0e}–{k_hi:.0e} m⁴ N⁻¹ s⁻¹"
    rows.append(
        _recovered_row(
            "Appendix A ¶5; Discussion ¶4",
            "κ = permeability/viscosity",
            k_range,
            f"{kf:.4g} ± {kse:.2g} m⁴ N⁻¹ s⁻¹ (joint fit; truth {run.kappa:.3g})",
            "κ", zk, "joint fit of the indentation curves",
        )
    )

    a0_paper = np.asarray(static_scales(run.R, run.e0, paper.E_TILDE, run.kappa, run.loads * 1e-3).a0)
    kappa_from_paper = material_constants(run.R, run.e0, run.loads * 1e-3, a0_paper, tau_paper)[1]
    out = [f"{L:g} mN ({k:.2g})" for L, k in zip(run.loads, kappa_from_paper) if not k_lo <= k <= k_hi]
    rows.append(
        _row(
            "Appendix A ¶5",
            "κ from the paper's τ and Ẽ lies in the stated range",
            k_range,
            f"from τ and Ẽ = {paper.E_TILDE / 1e6:g} MPa: " + _fmt(kappa_from_paper, "m⁴ N⁻¹ s⁻¹"),
            "differs" if out else "reproduced",
            ("outside the range at " + ", ".join(out)) if out else "all three inside",
            "κ = a0²/(4τẼ) (Appendix A) with the paper's own τ",
        )
    )

    mu = incompressible.shear_modulus(paper.E_TILDE, paper.NU)
    lam = 2 * mu * paper.NU / (1 - 2 * paper.NU)
    ok = _about(mu, paper.MU_LAMBDA[0]) and _about(lam, paper.MU_LAMBDA[1])
    rows.append(
        _row(
            "Appendix A ¶5",
            f"shear modulus μ and Lamé constant λ (ν = {paper.NU:g})",
            f"μ ≈ {paper.MU_LAMBDA[0] / 1e6:g} MPa, λ ≈ {paper.MU_LAMBDA[1] / 1e6:g} MPa",
            f"μ = {mu / 1e6:.2f} MPa, λ = {lam / 1e6:.1f} MPa",
            "reproduced" if ok else "misprint",
            "as printed"
            if ok
            else f"with Ẽ = 2μ(1−ν)/(1−2ν) = {paper.E_TILDE / 1e6:g} MPa the values are "
            f"{mu / paper.MU_LAMBDA[0]:.1f}× and {lam / paper.MU_LAMBDA[1]:.1f}× larger (ERRATA #4)",
            "Eq. oedometric inverted at ν = 0.45",
        )
    )

    bnd = cc.boundary_equation()
    rows.append(
        _row(
            "Appendix B ¶2",
            "for v̄ = 1 + Δv̄ with ᾱ1 = 1 the σ̄ = 0 boundary is 0 = r̄cosθ(1 − r̄²v̄) + (1 − r̄²)",
            "identity",
            f"largest difference {bnd:.1e} on a polar grid",
            "reproduced" if bnd < 1e-12 else "misprint",
            "Eq. contactstress_adim with ᾱ1 = 1 and v̄ = 1.05 gives it"
            if bnd < 1e-12
            else "it does not follow",
            "Eq. contactstress_adim evaluated against the printed boundary expression",
        )
    )

    ns = cc.network_stress_gap()
    rows.append(
        _row(
            "Appendix B ¶3 (Fig. SI2_Fig3)",
            "network stress",
            "σ̄ = ā² − r̄²",
            f"σ̄ − (ā² − r̄²) = p̄ reaches {ns:.3f} at Pe = {paper.PE_FIG7[1]:g}",
            "misprint" if ns > 1e-9 else "reproduced",
            "σ̄ is the total stress; the network part is ā² − r̄² (ERRATA #5)" if ns > 1e-9 else "as printed",
            "ContactResult.stress against network_stress at Pe = 30",
        )
    )

    w = cc.dissipation_integral(run)
    rows.append(
        _row(
            "Appendix C (Eq. Ft, first line)",
            "dissipation per unit advance W/Δ at Pe < 1",
            "Fn/(2πa0²) Pe ∫∫|x²(1 − r²/a0²)| = a0FnPe/(6R)",
            f"(1/R)∫∫|p x| dA = {w['correct']:.6g} × a0FnPe/(6R); the printed first line gives "
            f"{w['printed']:.3g} × it (in SI units)",
            "misprint" if abs(w["printed"] - 1) > 1e-6 else "reproduced",
            "the first line lacks 1/(R a0) and ×4; its result a0FnPe/(6R) is right (ERRATA #2)"
            if abs(w["printed"] - 1) > 1e-6
            else "as printed",
            "polar quadrature of the integral with the truth's set-up at the middle load",
        )
    )
    rows.append(_sliding_kappa_claim())
    return rows


def _sliding_kappa_claim():
    """The paper's friction peaks read as v_c = 4Ẽκ/a0 give a second κ (issue 15); its ratio to the κ of
    the indentation τ is v_peak τ/a0 (`pipeline.sliding.paper_table`, results/fit/sliding_paper.csv)."""
    from .sliding import paper_table

    t = paper_table()
    at_pe1, model = t[t.vbar_peak == 1.0], t[t.vbar_peak != 1.0]
    agree = _about(at_pe1.ratio.to_numpy(), 1.0)
    return _row(
        "Results ¶1 with Appendix A",
        "the friction peak marks v_c = 4Ẽκ/a0 (Pe ≈ 1), so κ from the peaks equals κ from indentation",
        "v_c ≈ "
        + _fmt(at_pe1.v_peak_m_s * 1e3, "mm/s")
        + " and τ = "
        + _fmt(at_pe1.tau_s, "s")
        + " at "
        + _fmt(at_pe1.load_mN, "mN"),
        "κ_peak/κ_indentation = v_peak τ/a0 = "
        + _fmt(at_pe1.ratio)
        + " (peak read as v_c); "
        + _fmt(model.ratio)
        + f" (peak of the friction extension, α = 0, at v/v_c = {model.vbar_peak.iloc[0]:.2f})",
        "reproduced" if agree else "differs",
        "the two routes agree"
        if agree
        else f"the observed peaks sit {at_pe1.ratio.min():.2g}–{at_pe1.ratio.max():.2g}× above the v_c that the "
        "indentation τ implies: the two routes to κ disagree by that factor",
        "κ = v_c a0/(4Ẽ) against a0²/(4τẼ) with the paper's R, e0, Ẽ; results/fit/sliding_paper.csv",
    )
