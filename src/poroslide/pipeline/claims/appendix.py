"""Claims of the paper's Appendices A–C (indentation fits, the contact's boundary and stresses, the
dissipation integral) and the permeability read off the friction peaks."""

from __future__ import annotations

import numpy as np

from ... import incompressible, paper
from ...indentation import material_constants, static_scales
from .compute import PAPER_LOADS_MN, contact_pe
from .registry import claim
from .verdicts import Z_RECOVERED, about, fmt, judged, misprint_unless, recovered

#: κ range stated by the paper (Appendix A ¶5).
KAPPA_RANGE = f"{paper.KAPPA_RANGE[0]:.0e}–{paper.KAPPA_RANGE[1]:.0e} m⁴ N⁻¹ s⁻¹"
_TAU_RATIOS = np.asarray(paper.TAU) / paper.TAU[0]


@claim("appendix.tau_per_load", "Appendix A ¶3 (Fig. SI1)",
       "poroelastic times τ from fits of Eq. poro_indent, Fn = " + fmt(PAPER_LOADS_MN, "mN", None),
       fmt(paper.TAU, "s"))
def tau_per_load(run):
    pl = run.per_load
    true_tau = {r["load_mN"]: r["tau_s"] for r in run.truth["loads"]}
    z = np.array([(r.tau_s - true_tau[r.load_mN]) / r.tau_se_s for r in pl.itertuples()])
    noise = run.truth.get("noise", {}).get("indentation_a_um", np.nan)
    ok = bool(np.all(np.abs(z) <= Z_RECOVERED))
    return judged(
        ok,
        f"truth {fmt([true_tau[L] for L in pl.load_mN], 's')}{run.loads_note()}; fitted {fmt(pl.tau_s, 's')} "
        f"(z = {fmt(z, digits=2)}); rms residual {fmt(pl.rms_a_m.to_numpy() * 1e6, 'µm', 2)} "
        f"(noise {noise:g} µm)",
        (f"the fits find the τ the data were drawn from (|z| ≤ {np.abs(z).max():.1f})",
         "a fitted τ is more than 3 SE from its truth"),
        "per-load fits of the synthetic indentation data (Eq. poro_indent)", yes="input recovered")


@claim("appendix.tau_scaling", "Appendix A ¶3 with Model (Eq. tau)",
       "the three τ follow τ = a0²/(4κẼ) ∝ Fn^½ with one (Ẽ, κ)", "ratios " + fmt(_TAU_RATIOS))
def tau_scaling(run):
    """The paper's τ ratios against √(Fn/Fn,1) at its loads."""
    ratios_model = np.sqrt(np.array(PAPER_LOADS_MN) / PAPER_LOADS_MN[0])
    return judged(about(_TAU_RATIOS, ratios_model), "τ ∝ Fn^½ fixes the ratios at " + fmt(ratios_model),
                  ("the paper's ratios match", "no single (Ẽ, κ) gives the paper's three τ"),
                  "Eq. tau with Eq. radius_equilibrium")


@claim("appendix.modulus", "Appendix A ¶4", "oedometric modulus Ẽ",
       f"{paper.E_TILDE / 1e6:g} ± {paper.E_TILDE_SE / 1e6:g} MPa")
def modulus(run):
    Ef, Ese = run.fit["E_tilde_Pa"], run.fit["E_tilde_se_Pa"]
    return recovered(f"{Ef / 1e6:.2f} ± {Ese / 1e6:.2f} MPa (joint fit; truth {run.E / 1e6:g} MPa)", "Ẽ",
                     (Ef - run.E) / Ese, "joint fit of the three indentation curves (Ẽ, κ shared)")


@claim("appendix.kappa", "Appendix A ¶5; Discussion ¶4", "κ = permeability/viscosity", KAPPA_RANGE)
def kappa(run):
    kf, kse = run.fit["kappa_m4_per_N_s"], run.fit["kappa_se_m4_per_N_s"]
    return recovered(f"{kf:.4g} ± {kse:.2g} m⁴ N⁻¹ s⁻¹ (joint fit; truth {run.kappa:.3g})", "κ",
                     (kf - run.kappa) / kse, "joint fit of the indentation curves")


@claim("appendix.kappa_from_paper_tau", "Appendix A ¶5",
       "κ from the paper's τ and Ẽ lies in the stated range", KAPPA_RANGE)
def kappa_from_paper_tau(run):
    """κ = a0²/(4τẼ) with the paper's R, e0, Ẽ, loads and τ."""
    Fn, tau = np.array(PAPER_LOADS_MN) * 1e-3, np.asarray(paper.TAU)
    a0 = np.asarray(static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, Fn).a0)
    k = material_constants(paper.R, paper.E0, Fn, a0, tau)[1]
    lo, hi = paper.KAPPA_RANGE
    out = [f"{L:g} mN ({x:.2g})" for L, x in zip(PAPER_LOADS_MN, k, strict=True) if not lo <= x <= hi]
    return judged(not out, f"from τ and Ẽ = {paper.E_TILDE / 1e6:g} MPa: " + fmt(k, "m⁴ N⁻¹ s⁻¹"),
                  "all three inside" if not out else "outside the range at " + ", ".join(out),
                  "κ = a0²/(4τẼ) (Appendix A) with the paper's own τ")


@claim("appendix.mu_lambda", "Appendix A ¶5", f"shear modulus μ and Lamé constant λ (ν = {paper.NU:g})",
       f"μ ≈ {paper.MU_LAMBDA[0] / 1e6:g} MPa, λ ≈ {paper.MU_LAMBDA[1] / 1e6:g} MPa")
def mu_lambda(run):
    mu = incompressible.shear_modulus(paper.E_TILDE, paper.NU)
    lam = 2 * mu * paper.NU / (1 - 2 * paper.NU)
    return misprint_unless(
        about(mu, paper.MU_LAMBDA[0]) and about(lam, paper.MU_LAMBDA[1]),
        f"μ = {mu / 1e6:.2f} MPa, λ = {lam / 1e6:.1f} MPa",
        ("as printed", f"with Ẽ = 2μ(1−ν)/(1−2ν) = {paper.E_TILDE / 1e6:g} MPa the values are "
         f"{mu / paper.MU_LAMBDA[0]:.1f}× and {lam / paper.MU_LAMBDA[1]:.1f}× larger (ERRATA #4)"),
        "Eq. oedometric inverted at ν = 0.45")


@claim("appendix.boundary_equation", "Appendix B ¶2",
       "for v̄ = 1 + Δv̄ with ᾱ1 = 1 the σ̄ = 0 boundary is 0 = r̄cosθ(1 − r̄²v̄) + (1 − r̄²)", "identity")
def boundary_equation(run, vbar: float = 1.05):
    """Eq. contactstress_adim with ᾱ1 = 1 (others 0), ā = 1, against 0 = r̄cosθ(1 − r̄²v̄) + (1 − r̄²)."""
    r, t = np.meshgrid(np.linspace(0, 1.2, 61), np.linspace(-np.pi, np.pi, 73))
    sigma = (1 - r**2) - r**3 * vbar * np.cos(t) + r * np.cos(t)
    gap = float(np.max(np.abs(sigma - (r * np.cos(t) * (1 - r**2 * vbar) + (1 - r**2)))))
    return misprint_unless(
        gap < 1e-12, f"largest difference {gap:.1e} on a polar grid",
        ("Eq. contactstress_adim with ᾱ1 = 1 and v̄ = 1.05 gives it", "it does not follow"),
        "Eq. contactstress_adim evaluated against the printed boundary expression")


@claim("appendix.network_stress", "Appendix B ¶3 (Fig. SI2_Fig3)", "network stress", "σ̄ = ā² − r̄²")
def network_stress(run):
    """max |σ̄ − (ā² − r̄²)| on the sliding axis at Pe = 30: the pore pressure that the printed 'network
    stress' omits."""
    c = contact_pe(paper.PE_FIG7[1])
    x = np.linspace(-c.zeta * c.abar, c.abar, 801)[1:-1]
    gap = float(np.max(np.abs(c.stress(x, 0 * x) - c.network_stress(x, 0 * x))))
    return misprint_unless(
        gap <= 1e-9, f"σ̄ − (ā² − r̄²) = p̄ reaches {gap:.3f} at Pe = {paper.PE_FIG7[1]:g}",
        ("as printed", "σ̄ is the total stress; the network part is ā² − r̄² (ERRATA #5)"),
        "ContactResult.stress against network_stress at Pe = 30")


@claim("appendix.dissipation_integral", "Appendix C (Eq. Ft, first line)",
       "dissipation per unit advance W/Δ at Pe < 1", "Fn/(2πa0²) Pe ∫∫|x²(1 − r²/a0²)| = a0FnPe/(6R)")
def dissipation_integral(run):
    """(1/R)∫∫|p x| dA (p of Eq. p_circ:Pe, corrected) and the printed first line of Eq. Ft, each over
    a0FnPe/(6R), at the run's middle load and Pe = 1/2 (polar Gauss quadrature)."""
    L = float(np.median(run.loads))
    a0, Fn, pe, R = float(run.scales(np.asarray(L, float) * 1e-3).a0), L * 1e-3, 0.5, run.R
    xr, wr = np.polynomial.legendre.leggauss(40)
    r, wr = a0 * (xr + 1) / 2, wr * a0 / 2
    t = np.linspace(0, 2 * np.pi, 257)[:-1]
    rr, tt = np.meshgrid(r, t)
    w = np.outer(np.full(t.size, 2 * np.pi / t.size), wr) * rr
    x = rr * np.cos(tt)
    p = 2 * Fn / (np.pi * a0**2) * (1 - rr**2 / a0**2) * pe * x / a0
    ref = a0 * Fn * pe / (6 * R)
    correct = float(np.sum(np.abs(p * x) * w) / R / ref)
    printed = float(Fn / (2 * np.pi * a0**2) * pe * np.sum(np.abs(x**2 * (1 - rr**2 / a0**2)) * w) / ref)
    return misprint_unless(
        abs(printed - 1) <= 1e-6,
        f"(1/R)∫∫|p x| dA = {correct:.6g} × a0FnPe/(6R); the printed first line gives {printed:.3g} × it "
        "(in SI units)",
        ("as printed", "the first line lacks 1/(R a0) and ×4; its result a0FnPe/(6R) is right (ERRATA #2)"),
        "polar quadrature of the integral with the truth's set-up at the middle load")


@claim("appendix.kappa_from_friction_peaks", "Results ¶1 with Appendix A",
       "the friction peak marks v_c = 4Ẽκ/a0 (Pe ≈ 1), so κ from the peaks equals κ from indentation",
       "v_c ≈ " + fmt(1e3 * np.asarray(paper.V_PEAK), "mm/s") + " and τ = " + fmt(paper.TAU, "s") + " at "
       + fmt(PAPER_LOADS_MN, "mN"))
def kappa_from_friction_peaks(run):
    """The paper's friction peaks read as v_c give a second κ; its ratio to the κ of the indentation τ is
    v_peak τ/a0 (results/fit/sliding_paper.csv)."""
    t = run.sliding_paper
    at_pe1, model = t[t.vbar_peak == 1.0], t[t.vbar_peak != 1.0]
    agree = about(at_pe1.ratio.to_numpy(), 1.0)
    return judged(
        agree,
        f"κ_peak/κ_indentation = v_peak τ/a0 = {fmt(at_pe1.ratio)} (peak read as v_c); {fmt(model.ratio)} "
        f"(peak of the friction extension, α = 0, at v/v_c = {model.vbar_peak.iloc[0]:.2f})",
        ("the two routes agree",
         f"the observed peaks sit {at_pe1.ratio.min():.2g}–{at_pe1.ratio.max():.2g}× above the v_c that the "
         "indentation τ implies: the two routes to κ disagree by that factor"),
        "κ = v_c a0/(4Ẽ) against a0²/(4τẼ) with the paper's R, e0, Ẽ; results/fit/sliding_paper.csv")
