"""Claims of the paper's Discussion of the contact: the computed shapes and pore pressure (Figs. 6 top, 7),
ζ against the measurements, and the incompressible-layer bound."""

from __future__ import annotations

import numpy as np

from ... import incompressible, paper
from ...contact import zeta_limit
from .compute import (
    PAPER_LOADS_MN,
    branch_zeta_monotone,
    contact_pe,
    contact_v,
    max_pressure,
    min_pressure,
    vbar_grid,
)
from .registry import claim
from .verdicts import Result, about, fmt, graded, judged

#: The paper's a/a0 of an incompressible layer at its loads (Perriot's layered model).
A_INCOMPRESSIBLE = np.asarray(paper.A_OVER_A0_INCOMPRESSIBLE)


@claim("discussion.fig7_contact_shapes", "Discussion ¶1 (Fig. 7 top)",
       f"the computed contact is circular with a/a0 = 1 at Pe = "
       f"{paper.PE_FIG7[0]:g}, asymmetric with a/a0 < 1 at Pe = {paper.PE_FIG7[1]:g}",
       "a/a0 = 1 (circle); a/a0 < 1, asymmetric")
def fig7_contact_shapes(run):
    pe1, pe30 = (contact_pe(p) for p in paper.PE_FIG7)
    return judged(
        pe1.abar == 1 and pe1.zeta == 1 and pe30.abar < 1 and pe30.zeta < 1,
        f"Pe = {paper.PE_FIG7[0]:g}: ā = {pe1.abar:.4f}, ζ = {pe1.zeta:.4f}; Pe = {paper.PE_FIG7[1]:g}: "
        f"ā = {pe30.abar:.4f}, ζ = {pe30.zeta:.4f}",
        ("as stated", "the computed shapes differ"), "contact solver (lightning)")


@claim("discussion.fig7_lift", "Discussion ¶1 (Fig. 7 bottom)",
       "the pore pressure's net normal force is zero at Pe = 1 (symmetric profile) and a positive lift at "
       "Pe = 30",
       "zero at Pe = 1; lift > 0 at Pe = 30")
def fig7_lift(run):
    """Lift share (∫∫ p̄ dĀ)/(π/2) at the paper's Pe = 1 and 30, and the antisymmetry of p̄ at Pe = 1."""
    c1, c30 = (contact_pe(p) for p in paper.PE_FIG7)
    x = np.linspace(0, 1, 201)
    antisym = float(np.max(np.abs(c1.pressure(x, 0 * x) + c1.pressure(-x, 0 * x))))
    pe1, pe30 = float(c1.lift / (np.pi / 2)), float(c30.lift / (np.pi / 2))
    return judged(
        abs(pe1) < 1e-12 and antisym < 1e-12 and pe30 > 0,
        f"∫∫p̄ dĀ / (π/2) = {pe1:.1g} at Pe = {paper.PE_FIG7[0]:g} (|p̄(x) + p̄(−x)| ≤ {antisym:.1g}); "
        f"{pe30:.3f} at Pe = {paper.PE_FIG7[1]:g}",
        (f"at Pe = {paper.PE_FIG7[1]:g} the pore pressure carries {100 * pe30:.0f} % of the load",
         "the lift does not behave as stated"),
        "lift = ∫∫ p̄ dĀ of the computed contacts (share of the load π/2); p̄ on the sliding axis")


@claim("discussion.pressure_amplitude_and_asymmetry", "Discussion ¶1",
       "the amplitude of the pore pressure and its asymmetry both increase with Pe",
       "both increase with Pe (Pe > 1)")
def pressure_amplitude_and_asymmetry(run):
    """Along v/v_c ≥ 1 up to the data's: the amplitude max p̄ − min p̄ and the asymmetry max p̄/|min p̄|."""
    cs = [c for c in (contact_v(vb) for vb in vbar_grid(run) if vb >= 1.0) if c.pe <= max(run.pe_top, 1.0)]
    pmax, pmin = np.array([max_pressure(c) for c in cs]), np.array([min_pressure(c) for c in cs])
    amplitude, asymmetry, pe = pmax - pmin, pmax / np.abs(pmin), [c.pe for c in cs]
    amp_up, asym_up = bool((np.diff(amplitude) > 0).all()), bool((np.diff(asymmetry) > 0).all())
    return Result(
        f"max p̄ − min p̄ from {amplitude[0]:.3f} to {amplitude[-1]:.3f}, max p̄/|min p̄| from "
        f"{asymmetry[0]:.3f} to {asymmetry[-1]:.3f} over Pe = {pe[0]:.3g}–{pe[-1]:.3g}",
        graded(amp_up and asym_up, amp_up or asym_up),
        f"amplitude {'rises' if amp_up else 'does not rise'} monotonically, asymmetry "
        f"{'rises' if asym_up else 'does not rise'} monotonically (the suction alone peaks near v_c)",
        "p̄ on the sliding axis of the computed contacts, v/v_c on a grid of 8 per decade up to the data's")


@claim("discussion.zeta_at_pe50", "Discussion ¶2; Appendix B (Fig. SI2_Fig1)",
       "asymmetry ζ of the computed contact at Pe = 50", f"{paper.ZETA_AT_PE50:g}")
def zeta_at_pe50(run):
    z50 = contact_pe(50.0)
    return judged(
        abs(z50.zeta - paper.ZETA_AT_PE50) <= 0.01, f"{z50.zeta:.4f} (error ≤ {z50.error:.0e})",
        (f"{z50.zeta - paper.ZETA_AT_PE50:+.4f}, within the paper's last digit (±0.01)",
         "off by more than the paper's last digit"),
        "Pe > 1 contact solver (lightning), checked against scikit-fem in the tests")


@claim("discussion.minimum_measured_zeta", "Discussion ¶2",
       "the minimum measured ζ (about 0.7) is consistent with the model "
       f"(ζ = {paper.ZETA_AT_PE50:g} at Pe = 50)",
       f"ζ_min ≈ {paper.ZETA_MIN_MEASURED:g}", needs=('pe_above_1',))
def minimum_measured_zeta(run):
    zeta_top = contact_pe(min(run.pe_top, 1e12)).zeta if run.pe_top > 1 else 1.0
    return judged(
        about(zeta_top, paper.ZETA_MIN_MEASURED),
        f"model ζ at the data's highest Pe = {run.pe_top:.3g}: {zeta_top:.3f}; lowest ζ of the synthetic "
        f"data {float(run.pe.zeta.min()):.3f}; ζ∞ = {zeta_limit():.6f}",
        f"over the experiment's velocities the model reaches ζ = {zeta_top:.2f}, "
        f"{100 * (1 - zeta_top / paper.ZETA_MIN_MEASURED):.0f} % below the measured minimum, which is "
        "followed by a rise the model lacks",
        "contact solver at the largest Pe of the Péclet table")


@claim("discussion.no_zeta_rise_in_model", "Discussion ¶3",
       "the model does not predict the increase of ζ at the highest velocities", "no rise of ζ in the model")
def no_zeta_rise_in_model(run):
    mono = branch_zeta_monotone(run)
    return judged(
        mono,
        f"ζ along the branch (Pe {run.branch.pe.min():.2g}–{run.branch.pe.max():.3g}) "
        f"{'monotone non-increasing' if mono else 'not monotone'}; ζ → ζ∞ = {zeta_limit():.4f}",
        ("the model's ζ only falls", "the computed ζ rises somewhere"), "computed branch")


def _bound(run, loads_mN):
    """The thin incompressible layer's a/a0 with the run's R, e0, Ẽ at these loads [mN]."""
    return incompressible.bound_ratio(run.R, run.e0, run.E, np.asarray(loads_mN) * 1e-3, nu=paper.NU)[0]


@claim("discussion.incompressible_bound", "Discussion ¶3",
       f"incompressible-layer a/a0 at {fmt(PAPER_LOADS_MN, 'mN', None)} (Perriot's layered model)",
       fmt(A_INCOMPRESSIBLE), needs=('paper_material',))
def incompressible_bound(run):
    """The bound at the paper's loads against the paper's values, and its load exponent against theirs: the
    finite bonded layer's (Perriot's method, as the paper computes it;
    results/tables/incompressible_bounds.csv)
    where the run has that table, and the thin-layer limit beside it."""
    loads, thin, target = np.array(PAPER_LOADS_MN), _bound(run, PAPER_LOADS_MN), A_INCOMPRESSIBLE
    finite = None
    if run.bounds is not None and "a_over_a0_finite" in run.bounds:
        finite = np.interp(loads, run.bounds.load_mN, run.bounds.a_over_a0_finite)
    bound = thin if finite is None or not np.isfinite(finite).all() else finite
    tol = float(np.min(np.abs(np.diff(target)))) / 2  # the paper's values are multiples of their spacing
    slope, slope_paper = (np.polyfit(np.log(loads), np.log(y), 1)[0] for y in (bound, target))
    slope_tol = 2 * tol / target.min() / np.log(loads.max() / loads.min())
    values_ok, slope_ok = bool((np.abs(bound - target) <= tol).all()), abs(slope - slope_paper) <= slope_tol
    rel = 100 * (bound / target - 1)
    what = ("finite bonded layer (Perriot's method)" if bound is not thin else "thin bonded "
                                                                               "incompressible layer")
    return Result(
        f"{what}, ν = {paper.NU:g}, no shear at the sphere: {fmt(bound)}; load exponent {slope:.3f} (paper's "
        f"values: {slope_paper:.3f})" + ("" if bound is thin else f"; thin-layer limit {fmt(thin)}"),
        graded(values_ok and slope_ok, slope_ok or values_ok),
        (f"the load dependence agrees (within ±{slope_tol:.3f})" if slope_ok
         else "the load dependence differs")
        + "; the values "
        + ("agree" if values_ok else f"are {rel.min():.0f}–{rel.max():.0f} % above Perriot's "
           "(the thin-layer limit drops finite-thickness terms)")
        + f" (tolerance ±{tol:.3g}, half the spacing of the paper's values)"
        + ("" if bound is thin else f"; the thin-layer limit is {100 * (thin / target - 1).min():.0f}–"
           f"{100 * (thin / target - 1).max():.0f} % above them"),
        "poroslide.incompressible.finite_ratio (rule figure_tables) and bound_ratio, the "
        "thin-layer closed form")


@claim("discussion.incompressible_lower_bound", "Discussion ¶3",
       "the incompressible a/a0 lies below the a/a0 measured at the highest Pe, so it is a lower bound",
       "a/a0(highest Pe) > a/a0(incompressible)", needs=('pe_above_1',))
def incompressible_lower_bound(run):
    """Per run load: the model's ā at the data's fastest velocity and the measured a/a0, against the bound."""
    abar, measured = [], []
    for L in run.loads:
        g = run.pe[run.pe.load_mN == L].sort_values("v_mm_s")
        abar.append(contact_v(float(g.v_mm_s.iloc[-1]) * 1e-3 / float(run.scales(L * 1e-3).v_c)).abar)
        measured.append(float(g.a_over_a0.iloc[-1]))
    bound = _bound(run, run.loads)
    under = [f"{L:g} mN: {a:.3f} < {b:.3f}" for L, a, b in zip(run.loads, abar, bound, strict=True) if a < b]
    return judged(
        not under,
        f"model ā at each load's highest velocity: {fmt(abar)}; measured a/a0: {fmt(measured)}; "
        f"bound: {fmt(bound)}{run.loads_note()}",
        ("every contact stays above the bound",
         f"the model's contact falls below the bound ({'; '.join(under)}): the foundation model keeps "
         "shrinking where an incompressible layer could not"),
        "contact solver at the highest velocity of each load; measured a and fitted a0")
