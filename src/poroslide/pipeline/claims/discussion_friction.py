"""Claims of the paper's Discussion of friction: the dissipation (Eqs. Gporo … friction:force), the Pe-law
of Ft/Fn (Fig. 6 bottom), the friction peak, and the closure above Pe = 1 (Eq. Gapp_Pe_gt_1)."""

from __future__ import annotations

import numpy as np

from poroslide.pipeline.derived.report_tables import closure_table

from ... import paper
from ...friction import energy_release_poro
from ...indentation import static_scales
from ...sliding import friction_ratio_circular
from .compute import PAPER_LOADS_MN, below_pe1_intercepts, contact_pe, noise, shared_slope
from .registry import claim
from .verdicts import about, extension, fmt, identity, judged, misprint_unless


def _force_over_length_dimensions():
    """Exponents of (kg, m, s) of Fn/R: N m⁻¹ = kg s⁻²."""
    newton, metre = np.array([1, 1, -2]), np.array([0, 1, 0])
    return tuple(int(d) for d in newton - metre)


@claim("discussion.g_poro", "Discussion ¶4 (Eq. Gporo); Appendix C",
       "energy dissipated per unit crack area G_poro", f"order {paper.G_PORO_ORDER:g} J m⁻¹ (sic)")
def g_poro(run):
    G = [energy_release_poro(contact_pe(1.0), L * 1e-3, run.R) for L in run.loads]
    unit_ok = _force_over_length_dimensions() == paper.G_PORO_UNIT_PRINTED
    order_ok = bool(np.all(np.abs(np.log10(np.asarray(G) / paper.G_PORO_ORDER)) <= 1))
    return misprint_unless(
        unit_ok, fmt(G, "J m⁻²") + run.loads_note(" ({})") + " at Pe = 1",
        ("" if unit_ok else "the unit of Fn Pe/(6πR) is J m⁻², not J m⁻¹ (ERRATA #3); ")
        + ("the order of magnitude is reproduced" if order_ok else "the order of magnitude differs"),
        "Eq. Gporo = Fn Pe/(6πR) (dimensions of N/m against the printed unit); Appendix C integral "
        "checked by quadrature in the tests")


@claim("discussion.g_poro_above_pe1", "Discussion ¶4",
       "for Pe > 1 the dissipated energy has the same order of magnitude", "same order as at Pe = 1",
       needs=('pe_above_1',))
def g_poro_above_pe1(run):
    """G_poro(Pe)/G_poro(1) = (J/ā)/(π/12) along the branch from Pe = 1 to the data's largest Pe."""
    b = run.branch[(run.branch.pe >= 1) & (run.branch.pe <= max(run.pe_top, 1.0))]
    ratio = (b.J / b.abar) / (np.pi / 12)
    lo, hi = float(ratio.min()), float(ratio.max())
    return extension(
        f"G_poro(Pe)/G_poro(1) = {lo:.2f}–{hi:.2f} over Pe = 1–{float(b.pe.max()):.3g} (the data's range)",
        "the extension's dissipation (1/R)∫∫|p x| dA on the computed contact stays within "
        + ("one order of magnitude" if hi < 10 and lo > 0.1 else "more than an order of magnitude"),
        "G_poro = 2Fn J/(π² R ā) along the computed branch")


@claim("discussion.e_star", "Discussion ¶5", "E* = E/(1−ν²) = Ẽ(1−2ν)/(1−ν)² ≈ Ẽ/3", "E*/Ẽ ≈ 1/3")
def e_star(run):
    """E*/Ẽ = (1−2ν)/(1−ν)² and, through E = Ẽ(1+ν)(1−2ν)/(1−ν), E/((1−ν²)Ẽ), at the paper's ν and at 0.5."""
    nu = paper.NU
    oedometric = lambda n: (1 - 2 * n) / (1 - n) ** 2  # noqa: E731
    es, plane = oedometric(nu), (1 + nu) * (1 - 2 * nu) / (1 - nu) / (1 - nu**2)
    return judged(
        abs(es - plane) < 1e-12 and about(es, paper.E_STAR_OVER_E_TILDE),
        f"E*/Ẽ = {es:.4f} (ν = {paper.NU:g}); from E/(1−ν²): {plane:.4f}; {oedometric(0.5):.2g} at ν = 0.5",
        (f"Ẽ/{1 / es:.2f}; note E* → 0 as ν → 0.5 (the undrained limit)",
         "the forms disagree or are far from Ẽ/3"),
        "E = Ẽ(1+ν)(1−2ν)/(1−ν) from Eq. oedometric")


@claim("discussion.friction_chain", "Discussion ¶5 (Eqs. Gapp, shear_stress_Pe, friction:force)",
       "G_app = G_poro with E* = Ẽ/3 gives σf = (ẼFn/(18πRe0))^½ √Pe and Ft = σf π a0² = (√2/3)Fn√Pe",
       "identities")
def friction_chain(run, pe: float = 0.5):
    """Largest relative mismatch of G_app = G_poro (E* = Ẽ/3), Eq. shear_stress_Pe and Ft = σf π a0² =
    (√2/3)Fn√Pe at the run's loads."""
    Fn = run.loads * 1e-3
    a0 = np.asarray(run.scales(np.asarray(run.loads, float) * 1e-3).a0)
    G_poro = Fn * pe / (6 * np.pi * run.R)
    sigma_f = np.sqrt(run.E * Fn / (18 * np.pi * run.R * run.e0)) * np.sqrt(pe)
    G_app = sigma_f**2 * run.e0 / (run.E * paper.E_STAR_OVER_E_TILDE)
    Ft = sigma_f * np.pi * a0**2
    gaps = [G_app / G_poro, Ft / (np.sqrt(2) / 3 * Fn * np.sqrt(pe)), Ft / (Fn * friction_ratio_circular(pe))]
    return identity(float(max(np.max(np.abs(g - 1)) for g in gaps)), run.load_names,
                    ("the chain of equations is consistent", "the chain is inconsistent"),
                    "each equation evaluated with the truth's set-up at Pe = 0.5")


@claim("discussion.friction_ratio_at_pe1", "Discussion ¶6", "Ft/Fn at Pe = 1",
       f"∼ {paper.FRICTION_RATIO_AT_PE1:g}")
def friction_ratio_at_pe1(run):
    ratio = float(friction_ratio_circular(1.0))
    return judged(about(ratio, paper.FRICTION_RATIO_AT_PE1), f"{ratio:.3f}",
                  f"(√2/3)√1 = {ratio:.3f}, {100 * (ratio / paper.FRICTION_RATIO_AT_PE1 - 1):+.0f} %",
                  "Eq. friction:force")


@claim("discussion.friction_pe_exponent", "Discussion ¶6 (Fig. 6 bottom)",
       "Ft/Fn ∝ Pe^0.5 fits the data reasonably well", f"exponent {paper.FRICTION_PE_EXPONENT:g}",
       needs=('pe_below_1',))
def friction_pe_exponent(run):
    law = run.pe_law.loc["all"]
    k, se, n = float(law.exponent), float(law.exponent_se), int(law.n_points)
    return judged(
        abs(k - paper.FRICTION_PE_EXPONENT) <= 3 * se,
        f"{k:.3f} ± {se:.3f} (synthetic data at Pe < 1, {n} points); 0.5 (model)",
        ("the model's law is exactly 0.5 and the synthetic data, drawn from it, agree within 3 SE",
         "the data's exponent is more than 3 SE from 0.5"),
        "log(Ft/Fn) = c_L + k log Pe over Pe < 1 (one slope, an intercept per load)")


@claim("discussion.exponents_consistent", "Results ¶1 (Fig. 2) with Discussion ¶6 (Fig. 6)",
       "Ft ∝ v^0.25 below v_c and Ft/Fn ∝ Pe^0.5, while a = a0 so that Pe ∝ v",
       f"{paper.FT_EXPONENT_LOW:g} and {paper.FRICTION_PE_EXPONENT:g}", needs=('pe_below_1',))
def exponents_consistent(run):
    """At Pe < 1: d log Pe/d log v, and the exponents of Ft(v) and Ft/Fn(Pe) (one slope, an intercept per
    load)."""
    low = run.pe[run.pe.Pe < 1]
    pv, pv_se, _, _ = shared_slope(low.v_mm_s, low.Pe, low.load_mN)
    fv = shared_slope(low.v_mm_s, low.Ft_mN, low.load_mN)[0]
    fp = float(run.pe_law.loc["all"].exponent)
    k_pe, k_low = paper.FRICTION_PE_EXPONENT, paper.FT_EXPONENT_LOW
    ok = abs(pv * k_pe - k_low) <= paper.FT_EXPONENT_SE + 3 * pv_se
    return judged(
        ok,
        f"d log Pe/d log v at Pe < 1 = {pv:.4f} ± {pv_se:.1g} (data); so Ft/Fn ∝ Pe^{k_pe:g} means Ft ∝ v^"
        f"{pv * k_pe:.3f}",
        ("the two exponents are consistent",
         "inside the paper: with a = a0 (which the paper reports below v_c) Pe ∝ v, so both laws cannot "
         f"hold; the data give {fv:.2f} for Ft(v) and {fp:.2f} for Ft/Fn(Pe), equal"),
        "one slope shared by the loads at Pe < 1: log Pe on log v, log Ft on log v, log(Ft/Fn) on log Pe")


@claim("discussion.peclet_span", "Discussion ¶6", "the friction data span only about 1.5 decades of Pe",
       f"{paper.PE_DECADES:g} decades")
def peclet_span(run):
    """Decades of Pe of the data (all, and at Pe < 1), and the least span the paper's τ, a0 and velocity
    range allow (τ v/a0 at the ends; a ≤ a0 can only raise the top)."""
    pe = run.pe.Pe
    low = pe[pe < 1]
    v_lo, v_hi = paper.VELOCITY_RANGE
    a0 = np.asarray(static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, np.asarray(paper.LOADS)).a0)
    pe_paper = np.asarray(paper.TAU) / a0
    data = float(np.log10(pe.max() / pe.min()))
    below = float(np.log10(low.max() / low.min())) if len(low) > 1 else 0.0
    least = float(np.log10(pe_paper.max() * v_hi / (pe_paper.min() * v_lo)))
    return judged(
        abs(data - paper.PE_DECADES) <= 0.5,
        f"synthetic data: {data:.2f} decades (Pe {float(pe.min()):.2g}–{float(pe.max()):.3g}), {below:.2f} "
        f"of them at Pe < 1; the paper's τ, a0 and velocity range give at least {least:.2f} decades",
        ("as stated", f"with the paper's τ and 3 decades of velocity, Pe spans more than {least:.1f} decades "
         "(a ≤ a0 only widens it); the 1.5 may mean the points the 0.5 line is drawn through"),
        "log10 of the Péclet table's range; τ v/a0 at the paper's velocity ends")


@claim("discussion.lowest_load_discrepancy", "Discussion ¶6",
       f"discrepancy at the lowest load ({min(PAPER_LOADS_MN):g} mN) from the Pe^0.5 law",
       f"the {min(PAPER_LOADS_MN):g} mN points deviate", needs=('several_loads', 'pe_below_1'))
def lowest_load_discrepancy(run):
    """The lowest data load's intercept of the shared Pe-law (Pe < 1) against the mean of the others', in
    SE."""
    _, _, c, _ = below_pe1_intercepts(run)
    if len(c) < 2:
        load, rel, z = float(run.pe.load_mN.min()), np.nan, np.nan
    else:
        load = min(c)
        others = [c[g] for g in c if g != load]
        mean = np.mean([o[0] for o in others])
        se = np.hypot(c[load][1], np.sqrt(np.sum([o[1] ** 2 for o in others])) / len(others))
        rel, z = float(np.exp(c[load][0] - mean) - 1), float((c[load][0] - mean) / se)
    return judged(
        abs(z) > 3, f"{float(load):g} mN intercept minus the others' {100 * rel:+.1f} % ({z:+.1f} SE)",
        ("the lowest load deviates in the data",
         "the model has no load-dependent extra dissipation, so the synthetic data show none"),
        "log(Ft/Fn) = c_L + k log Pe over Pe < 1: the lowest load's c_L against the mean of the others'")


@claim("discussion.friction_peak_near_pe1", "Abstract; Results ¶8 (Fig. 6)",
       "the friction peak is at Pe close to 1", "Pe ≈ 1", needs=('peak_inside',))
def friction_peak_near_pe1(run):
    b = run.branch
    pe_peak = float(b.pe.iloc[int(np.argmax(b.Ft_over_Fn.to_numpy()))])
    data_peaks = np.array([float(g.loc[g.Ft_mN.idxmax(), "Pe"]) for _, g in run.pe.groupby("load_mN")])
    return extension(
        f"Pe = {pe_peak:.2f} (model, {run.closure}); data peaks at Pe = {fmt(data_peaks, digits=2)}",
        f"the extension peaks at Pe = {pe_peak:.2f}, " + ("close to 1" if 0.5 < pe_peak < 3 else "far from 1")
        + "; below Pe = 1 the paper's law only rises",
        "argmax of the model's Ft/Fn over the computed branch; argmax of Ft per load in the Péclet table")


@claim("discussion.extension_peak_at_sqrt3", "(not in the paper)",
       "the friction peak of this project's extension (α ≡ 0) at Pe* = √3?", "(not in the paper)")
def extension_peak_at_sqrt3(run):
    """The benchmark's precise maximum (bench_contact.py, table "peak"); not checkable without it."""
    peak = run.peak
    if peak is None:
        return None
    gap, spread = float(peak["pe_minus_sqrt3"]), float(peak.get("pe_spread", np.nan))
    n_est = int(peak.get("param", 1))  # independent estimates behind the spread (1 in the quick set)
    resolved = n_est >= 2 and np.isfinite(spread) and abs(gap) > 10 * spread
    return extension(
        f"Pe* = {float(peak['pe']):.6g}, Pe* − √3 = {gap:.3g} (spread of {n_est} estimates {spread:.2g}); "
        f"ζ* = {float(peak['zeta']):.4g}, Ft/Fn* = {float(peak['FtFn']):.4g}",
        "Pe* is not √3: the gap is far above the estimates' spread" if resolved
        else "the estimates do not resolve Pe* − √3 in this case set (run the default benchmarks)",
        "maximum of Ft/Fn along the branch from Chebyshev fits at rtol 1e-13 (benchmarks/bench_contact.py)")


def _closure_shape(run) -> dict:
    """Sign, zero, maximum, end and monotonicity in ζ of the α(ζ) of `report.closure_table` on the branch."""
    closure = closure_table(run.branch)
    a, z = closure.alpha.to_numpy(), closure.zeta.to_numpy()
    k = int(np.nanargmax(a))
    order = np.argsort(-z)  # ζ decreasing: α should rise monotonically if it is a decreasing function of ζ
    return dict(min=float(np.nanmin(a)), zeta_zero=float(z[0]), max=float(a[k]), zeta_max=float(z[k]),
                end=float(a[-1]), zeta_end=float(z[-1]), monotone=bool((np.diff(a[order]) >= -1e-12).all()))


@claim("discussion.closure_alpha_shape", "Discussion ¶7 (Eq. Gapp_Pe_gt_1)",
       "α(ζ) is positive, a decreasing function of ζ, and 0 at ζ = 1", "α > 0, dα/dζ < 0, α(1) = 0")
def closure_alpha_shape(run):
    a = _closure_shape(run)
    return extension(
        f"α giving Ft ∝ v^{paper.FT_EXPONENT_HIGH:g}: ≥ {a['min']:.2g}, zero at ζ = {a['zeta_zero']:.3f}, "
        f"largest {a['max']:.3f} at ζ = {a['zeta_max']:.3f}, {a['end']:.3f} at ζ = {a['zeta_end']:.3f}",
        "within the extension α is "
        + ("monotone in ζ" if a["monotone"] else "not monotone in ζ (it rises, then falls as ζ decreases)")
        + f" and vanishes at the extension's friction peak ζ = {a['zeta_zero']:.3f}, not at ζ = 1",
        "report.closure_table on the computed branch (α = (Ft/Fn)²_α=0 − target²)")


@claim("discussion.stress_ratio", "Discussion ¶7", "σn ≫ σf in the experiments", "σn/σf ≫ 1",
       needs=('peak_inside',))
def stress_ratio(run):
    """σn/σf = Fn/Ft over the data, at Pe > 1, at each load's peak, and at Pe = 1 from Eq. friction:force."""
    r = 1 / run.pe.Ft_over_Fn
    above = r[run.pe.Pe > 1]
    peaks = np.array([float(1 / g.Ft_over_Fn.max()) for _, g in run.pe.groupby("load_mN")])
    at_pe1 = float(1 / friction_ratio_circular(1.0))
    ok = float(above.min()) >= 10
    return judged(
        ok,
        f"σn/σf = Fn/Ft: {fmt(peaks, digits=3)} at each load's friction peak, {float(r.min()):.2f}–"
        f"{float(r.max()):.1f} over the data ({float(above.min()):.2f}–{float(above.max()):.1f} at Pe > 1); "
        f"{at_pe1:.2f} from Eq. friction:force at Pe = 1",
        ("σn/σf exceeds 10 wherever Pe > 1",
         f"near the friction peak σn/σf is only {float(r.min()):.2f} (the paper's own Ft/Fn ≈ 0.5 at Pe = 1 "
         f"gives {at_pe1:.2f})"),
        "σn = Fn/A, σf = Ft/A on the same area A")


@claim("discussion.friction_stress_falls", "Discussion ¶7",
       "the frictional stress decreases with increasing velocity when Pe > 1", "σf falls with v at Pe > 1",
       needs=('peak_inside',))
def friction_stress_falls(run):
    """Exponent of σf = Ft/A (A = πa(a + b)/2) on v over the falling regime."""
    g = run.regimes[run.regimes.regime == "falling"]
    area = np.pi * g.a_um * (g.a_um + g.b_um) / 2 * 1e-12
    k, se, _, n = shared_slope(g.v_mm_s, g.Ft_mN * 1e-3 / area, g.load_mN, noise(run))
    return extension(
        f"σf = Ft/A ∝ v^{k:.3f} ± {se:.3f} past the peak (A = πa(a + b)/2, {n} points)",
        f"with {run.closure} the friction stress "
        + ("falls" if k < 0 else "rises past the peak: the contact shrinks faster than Ft")
        + "; the paper's decrease needs the α σn² term",
        "one slope shared by the loads over the falling regime (pipeline.regimes)")
