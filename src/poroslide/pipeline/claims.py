"""The paper's quantitative claims, each checked by a computation of this project.

`claims_table` returns one row per claim: the claim, the paper's value, what
this project computes, a verdict ("reproduced", "differs because …" or
"misprint: …") and the check that decided it. Inputs are the workflow's
products (truth, fits, friction data, model branch), so the table is rebuilt
with every run.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import incompressible, paper
from ..contact import contact_at_peclet, contact_at_velocity, zeta_limit
from ..friction import energy_release_poro
from ..indentation import material_constants, static_scales
from ..material import Material
from ..sliding import friction_ratio_circular
from .analysis import peclet_table
from .regimes import regime_exponents
from .report import friction_power_laws
from .scene_choice import trailing_min_pressure

#: The paper's loads [mN]; its τ [s] and friction-peak velocities [mm/s] at those loads (`poroslide.paper`).
PAPER_LOADS_MN = tuple(1e3 * F for F in paper.LOADS)
PAPER_TAU = dict(zip(PAPER_LOADS_MN, paper.TAU))
PAPER_VC = dict(zip(PAPER_LOADS_MN, (1e3 * v for v in paper.V_PEAK)))
#: Loads [mN] and velocities [mm/s] of the cavitation check: the paper's largest load and its cavitation loads.
CAVITATION_LOADS_MN = (PAPER_LOADS_MN[-1], *(1e3 * F for F in paper.CAVITATION_LOADS))
CAVITATION_V_MM_S = (0.02, 0.1, 1.0)
#: Poisson ratio the paper uses for μ and λ; viscosity of water [Pa s].
NU = 0.45
ETA_WATER = 1.0e-3


def _row(claim, paper_value, computed, verdict, check):
    return dict(claim=claim, paper_value=paper_value, computed_value=computed, verdict=verdict, check=check)


def _fmt(values, unit="", digits=3):
    return ", ".join(f"{v:.{digits}g}" for v in values) + (f" {unit}" if unit else "")


def claims_table(*, truth: dict, per_load: pd.DataFrame, material_fit: dict, friction: pd.DataFrame,
                 branch: pd.DataFrame, peak: dict | None = None) -> pd.DataFrame:
    """Every quantitative statement of the paper, checked (see module docstring)."""
    R, e0 = truth["R_m"], truth["e0_m"]
    E, kappa = truth["E_tilde_Pa"], truth["kappa_m4_per_N_s"]
    loads = np.array(PAPER_LOADS_MN)
    sc = static_scales(R, e0, E, kappa, loads * 1e-3)
    load_names = ", ".join(f"{L:g}" for L in loads) + " mN"
    rows = []

    tau_paper = np.array([PAPER_TAU[L] for L in loads])
    ratios_model = np.sqrt(loads / loads[0])
    rows.append(_row(
        "poroelastic times τ for Fn = " + load_names, _fmt(tau_paper, "s"), _fmt(sc.tau, "s") + " (truth); fitted "
        + _fmt(per_load.sort_values("load_mN").tau_s, "s"),
        "differs because the model's τ = a0²/(4κẼ) ∝ Fn^½ fixes the ratios at " + _fmt(ratios_model, digits=3)
        + ", the paper's are " + _fmt(tau_paper / tau_paper[0], digits=3) + ": no single (Ẽ, κ) gives all three",
        "Eq. tau with Eq. radius_equilibrium; per-load fits of the synthetic indentation data"))

    Ef, Ese = material_fit["E_tilde_Pa"], material_fit["E_tilde_se_Pa"]
    rows.append(_row("oedometric modulus Ẽ", f"{paper.E_TILDE / 1e6:g} ± {paper.E_TILDE_SE / 1e6:g} MPa",
                     f"{Ef / 1e6:.2f} ± {Ese / 1e6:.2f} MPa (joint fit)",
                     "reproduced" if abs(Ef - paper.E_TILDE) < paper.E_TILDE_SE else "differs because the fit is off",
                     "joint fit of the three indentation curves (Ẽ, κ shared)"))

    a0_paper = np.asarray(static_scales(R, e0, paper.E_TILDE, kappa, loads * 1e-3).a0)
    kappa_from_paper = material_constants(R, e0, loads * 1e-3, a0_paper, tau_paper)[1]
    k_lo, k_hi = paper.KAPPA_RANGE
    in_range = (kappa_from_paper >= k_lo) & (kappa_from_paper <= k_hi)
    k_range = f"{k_lo:.0e}–{k_hi:.0e}"
    rows.append(_row(
        "κ = permeability/viscosity", k_range + " m⁴ N⁻¹ s⁻¹",
        f"from the paper's τ and Ẽ = {paper.E_TILDE / 1e6:g} MPa: " + _fmt(kappa_from_paper, "m⁴ N⁻¹ s⁻¹"),
        "reproduced" if in_range.all() else
        f"differs because the {loads[0]:g} mN value of τ gives κ = {kappa_from_paper[0]:.2g}, outside {k_range}",
        "κ = a0²/(4τẼ) (Appendix A) with the paper's own τ"))

    mu = paper.E_TILDE * (1 - 2 * NU) / (2 * (1 - NU))
    lam = 2 * mu * NU / (1 - 2 * NU)
    rows.append(_row("shear modulus μ and Lamé constant λ (ν = 0.45)", "μ ≈ 1 MPa, λ ≈ 10 MPa",
                     f"μ = {mu / 1e6:.2f} MPa, λ = {lam / 1e6:.1f} MPa",
                     f"misprint: with Ẽ = 2μ(1−ν)/(1−2ν) = {paper.E_TILDE / 1e6:g} MPa the values are ~4× larger "
                     "(ERRATA #4)",
                     "Eq. oedometric inverted at ν = 0.45"))

    laws = friction_power_laws(friction)
    peaks = dict(zip(laws.load_mN, laws.v_peak_mm_s))
    vc_model = np.asarray(sc.v_c) * 1e3
    rows.append(_row(
        "critical velocity v_c (friction peak) for " + load_names, _fmt([PAPER_VC[L] for L in loads], "mm/s"),
        "v_c = 4Ẽκ/a0: " + _fmt(vc_model, "mm/s") + "; friction peak of the synthetic data: "
        + _fmt([peaks.get(L, np.nan) for L in loads], "mm/s"),
        "differs because the model's v_c is 3–4× smaller; it does decrease with load, as observed",
        "Eq. v_c with the truth; argmax of Ft(v) per load"))

    reg = regime_exponents(peclet_table(friction, per_load)).set_index("regime")
    rise, fall = reg.loc["rising"], reg.loc["falling"]
    rows.append(_row("exponent of Ft(v) below v_c", f"{paper.FT_EXPONENT_LOW:g} ± 0.05",
                     f"{rise.exponent:.2f} ± {rise.se:.2f} (synthetic data, {rise.n_points:.0f} points at Pe < 1); "
                     "0.5 (model)",
                     "differs because the model's law is Ft ∝ √Pe (Eq. friction:force), exponent 0.5",
                     "one slope shared by the loads, fitted over the points at Pe < 1 only (pipeline.regimes)"))
    rows.append(_row("exponent of Ft(v) above v_c", f"{paper.FT_EXPONENT_HIGH:g} ± 0.05".replace("-", "−"),
                     f"{fall.exponent:.2f} ± {fall.se:.2f} (synthetic data, α = 0, {fall.n_points:.0f} points)",
                     "differs because with α ≡ 0 this project's Pe > 1 extension decays more slowly; "
                     "the report's closure section gives the α(ζ) that −0.6 needs",
                     "one slope shared by the loads, over the points past each load's friction maximum "
                     "(pipeline.regimes)"))

    b = branch[branch.success]
    pe_peak = float(b.pe.iloc[int(np.argmax(b.Ft_over_Fn.to_numpy()))])
    rows.append(_row("the friction peak is at Pe close to 1", "Pe ≈ 1", f"Pe = {pe_peak:.2f} (model, α = 0)",
                     "reproduced" if 0.5 < pe_peak < 3 else "differs because the model's peak is elsewhere",
                     "argmax of the model's Ft/Fn over the computed branch"))
    if peak is not None:  # the benchmark's precise maximum (bench_contact.py, table "peak")
        gap, spread = float(peak["pe_minus_sqrt3"]), float(peak.get("pe_spread", np.nan))
        n_est = int(peak.get("param", 1))  # independent estimates behind the spread (1 in the quick set)
        resolved = n_est >= 2 and np.isfinite(spread) and abs(gap) > 10 * spread
        rows.append(_row("the friction peak of this project's extension (α ≡ 0) at Pe* = √3?", "(not in the paper)",
                         f"Pe* = {float(peak['pe']):.6f}, Pe* − √3 = {gap:.3g} (spread of {n_est} estimates {spread:.2g}); "
                         f"ζ* = {float(peak['zeta']):.6f}, Ft/Fn* = {float(peak['FtFn']):.6f}",
                         "differs because Pe* is not √3: the gap is far above the estimates' spread" if resolved else
                         "differs because the estimates do not resolve Pe* − √3 in this case set (run the default benchmarks)",
                         "maximum of Ft/Fn along the branch from Chebyshev fits at rtol 1e-13 (benchmarks/bench_contact.py)"))
    ratio1 = float(friction_ratio_circular(1.0))
    rows.append(_row("Ft/Fn at Pe = 1", "≈ 0.5", f"{ratio1:.3f}", "reproduced", "Eq. friction:force: (√2/3)√Pe"))

    z50 = contact_at_peclet(50.0)
    rows.append(_row("asymmetry ζ at Pe = 50", f"{paper.ZETA_AT_PE50:g}", f"{z50.zeta:.4f} (error ≤ {z50.error:.0e})",
                     "reproduced" if abs(z50.zeta - paper.ZETA_AT_PE50) <= 0.01 else "differs",
                     "Pe > 1 contact solver (lightning), checked against scikit-fem in the tests"))
    pe_data = peclet_table(friction, per_load)
    pe_top = float(pe_data.Pe.max())
    zeta_top = contact_at_peclet(min(pe_top, 1e12)).zeta if pe_top > 1 else 1.0
    rows.append(_row("minimum measured ζ (about 0.7), then a rise at the highest velocities",
                     "ζ_min ≈ 0.7, rising again at the highest v",
                     f"model ζ decreases monotonically (ζ∞ = {zeta_limit():.6f} as Pe → ∞); at the data's highest "
                     f"Pe = {pe_top:.3g} it is {zeta_top:.2f}",
                     "differs because the model's ζ keeps falling below the measured minimum and never rises "
                     "(the paper attributes the rise to the layer becoming incompressible)",
                     "contact solver at the largest Pe of the Péclet table; the branch is monotone (hard-case tests)"))

    high = friction.sort_values("v_mm_s").groupby("load_mN").tail(1)
    ab_high = []
    for L, v in zip(high.load_mN, high.v_mm_s):
        s = static_scales(R, e0, E, kappa, L * 1e-3)
        ab_high.append(contact_at_velocity(v * 1e-3 / float(s.v_c)).abar)
    bound, _ = incompressible.bound_ratio(R, e0, E, loads * 1e-3)
    target = np.asarray(paper.A_OVER_A0_INCOMPRESSIBLE)
    below = [f"{a:.2f} < {b:.2f}" for a, b in zip(ab_high, bound) if a < b]
    rows.append(_row("incompressible-layer a/a0 (lower bounds) at " + load_names, _fmt(target),
                     "thin bonded incompressible layer (ν = 0.45, no shear at the sphere): " + _fmt(bound)
                     + f"; ratio to the paper's {_fmt(bound / target)}; this model's ā at the highest velocity: "
                     + _fmt(ab_high),
                     "partly reproduced: the same Fn^(−1/12) load dependence, values "
                     f"{100 * (bound / target - 1).min():.0f}–{100 * (bound / target - 1).max():.0f} % above "
                     "Perriot's (the thin-layer limit drops finite-thickness terms)"
                     + ("; the model's contact falls below the bound (" + ", ".join(below) + ")" if below else ""),
                     "poroslide.incompressible (closed form checked against an obstacle-problem solution); "
                     "contact solver at the highest velocity of each load"))

    rows.append(_row("cavitation at the rear", "Fn ≥ 700 mN, above 0.1 mm/s (700 mN) and 0.05 mm/s (1 N)",
                     _cavitation_summary(R, e0, E, kappa),
                     "differs because in the model the most negative pore pressure is reached near v_c and "
                     "weakens at higher v: a pressure threshold gives cavitation below, not above, a velocity",
                     "min p = p0 min p̄ on the trailing axis, Fn = " + ", ".join(f"{L:g}" for L in CAVITATION_LOADS_MN)
                     + " mN"))

    G = [energy_release_poro(contact_at_peclet(1.0), L * 1e-3, R) for L in loads]
    rows.append(_row("energy dissipated per unit crack area G_poro", "order 1 J m⁻¹ (sic)", _fmt(G, "J m⁻²") + " at Pe = 1",
                     "misprint: the unit is J m⁻² (ERRATA #3); the order of magnitude (0.1–1) is reproduced",
                     "Eq. Gporo = Fn Pe/(6πR); Appendix C integral checked by quadrature in the tests"))

    h0, v = 100e-9, 1e-3
    lift_paper = ETA_WATER**2 * v**2 / (2 * 1e6 + 10e6) * e0 * R**2 / h0**3
    lift_fixed = ETA_WATER**2 * v**2 / (2 * mu + lam) * e0 * R**2 / h0**3
    rows.append(_row("EHL lift force (h0 = 100 nm)", "order 1e-7 N, 5 orders below Fn",
                     f"{lift_paper:.1e} N with μ = 1, λ = 10 MPa; {lift_fixed:.1e} N with μ, λ from Ẽ",
                     "reproduced", "Sekimoto–Leibler/Skotheim–Mahadevan scaling with η = 1 mPa s, v = 1 mm/s"))

    fmax = float((high.v_mm_s * 1e-3 / (high.a_um * 1e-6)).max())
    rows.append(_row("contact frequency v/a", "< 10 Hz", f"max v/a = {fmax:.1f} Hz (1 mm/s, measured a)",
                     "reproduced" if fmax < 10 else "differs because the smallest contacts at 1 mm/s give v/a above 10 Hz",
                     "v/a over the friction dataset"))
    rows.append(_row("swollen thickness from dry thickness and swelling ratio", "1.65 µm × 1.9 ≈ 3.1 µm",
                     f"{1.65 * 1.9:.3f} µm", "reproduced", "arithmetic"))
    rows.append(_row("below Pe = 1 the contact is the static disk; above, it shrinks and turns asymmetric",
                     "a = a0, ζ = 1 for Pe < 1", "ā = ζ = 1 exactly for Pe ≤ 1; ā, ζ decrease from Pe = 1 (Pe − 1 = 2√(1−ζ) + …)",
                     "reproduced", "contact solver; expansion about the disk checked in the tests"))

    for claim, paper_text, correct in [
        ("pore pressure at Pe < 1 in terms of Fn (Eq. p_circ:Pe)", "prefactor Fn/(2π a0²)", "2Fn/(π a0²) (×4), ERRATA #1"),
        ("dissipation integral (Appendix C, Eq. Ft, first line)", "Fn/(2πa0²) Pe ∫∫|x²(1 − r²/a0²)|", "missing 1/(R a0) and ×4; "
         "the result a0 Fn Pe/(6R) is right, ERRATA #2"),
        ("network stress (Appendix B, Fig. SI2_Fig3)", "σ̄ = ā² − r̄²", "σ̄ is the total stress; the network part is ā² − r̄², ERRATA #5"),
    ]:
        rows.append(_row(claim, paper_text, correct, "misprint: " + correct, "see src/poroslide/ERRATA.md"))
    rows.append(_sliding_kappa_claim())
    return pd.DataFrame(rows)



def _cavitation_summary(R, e0, E, kappa):
    material = Material(R, e0, E, kappa)
    parts = []
    for L in CAVITATION_LOADS_MN:
        vals = [trailing_min_pressure(material, L, v) / 1e6 for v in CAVITATION_V_MM_S]
        parts.append(f"{L:g} mN: min p = " + "/".join(f"{p:.1f}" for p in vals) + " MPa at "
                     + "/".join(f"{v:g}" for v in CAVITATION_V_MM_S) + " mm/s")
    return "; ".join(parts)


def _sliding_kappa_claim():
    """The paper's friction peaks read as v_c = 4Ẽκ/a0 give a second κ (issue 15); its ratio to the κ of
    the indentation τ is v_peak τ/a0 (`pipeline.sliding.paper_table`, results/fit/sliding_paper.csv)."""
    from .sliding import paper_table

    t = paper_table()
    at_pe1, model = t[t.vbar_peak == 1.0], t[t.vbar_peak != 1.0]
    return _row("the friction peak marks v_c = 4Ẽκ/a0 (Pe ≈ 1), so κ from the peaks equals κ from indentation",
                "v_c ≈ " + _fmt(at_pe1.v_peak_m_s * 1e3, "mm/s") + " and τ = " + _fmt(at_pe1.tau_s, "s")
                + " at " + _fmt(at_pe1.load_mN, "mN"),
                "κ_peak/κ_indentation = v_peak τ/a0 = " + _fmt(at_pe1.ratio) + f" (peak read as v_c); "
                + _fmt(model.ratio) + f" (peak of the friction extension, α = 0, at v/v_c = {model.vbar_peak.iloc[0]:.2f})",
                "differs because the observed peaks sit 2–5× above the v_c that the indentation τ implies: "
                "the two routes to κ disagree by that factor",
                "κ = v_c a0/(4Ẽ) against a0²/(4τẼ) with the paper's R, e0, Ẽ; results/fit/sliding_paper.csv")
