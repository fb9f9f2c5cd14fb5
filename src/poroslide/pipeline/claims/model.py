"""Claims of the paper's poroelastic contact model: its alternative forms of the static scales and of Pe,
and the pore pressure below Pe = 1."""

from __future__ import annotations

import numpy as np

from ...sliding import peclet
from .registry import claim
from .verdicts import identity, judged, misprint_unless


@claim("model.static_scale_forms",
       "Model (Eqs. radius_equilibrium, tau, v_c); Appendix A (Eqs. tau, delta_inf, a_infty)",
       "the static scales' alternative forms agree: a0 = √(2Rδ∞) = (4Re0Fn/πẼ)^¼, "
       "τ = (1/2κ)(Re0Fn/πẼ³)^½ = a0²/(4κẼ), 2Fn/(πa0²) = Ẽa0²/(2Re0)", "identities")
def static_scale_forms(run):
    """Largest relative difference between the paper's alternative forms of a0, τ and p0 at the run's
    loads."""
    Fn = run.loads * 1e-3
    R, e0, E, k = run.R, run.e0, run.E, run.kappa
    delta = np.sqrt(Fn * e0 / (np.pi * R * E))
    a0_c = (4 * R * e0 * Fn / (np.pi * E)) ** 0.25
    tau_b = a0_c**2 / (4 * k * E)
    sc = run.scales(Fn)
    gaps = [np.sqrt(2 * R * delta) / a0_c, np.sqrt(2) * (Fn * e0 * R / (np.pi * E)) ** 0.25 / a0_c,
            1 / (2 * k) * np.sqrt(R * e0 * Fn / (np.pi * E**3)) / tau_b,
            2 * Fn / (np.pi * a0_c**2) / (E * a0_c**2 / (2 * R * e0)), np.asarray(sc.a0) / a0_c,
            np.asarray(sc.tau) / tau_b]
    gap = float(max(np.max(np.abs(g - 1)) for g in gaps))
    return identity(gap, run.load_names, ("the forms agree to rounding", "the forms disagree"),
                    "each form evaluated with the truth's R, e0, Ẽ, κ")


def _disk_stress_min(pe: float) -> float:
    """min of the disk's contact stress σ̄ = (1 − r̄²)(1 + Pe x̄) on a polar grid of the unit disk."""
    r, t = np.meshgrid(np.linspace(0, 1, 201)[:-1], np.linspace(-np.pi, np.pi, 361))
    return float(np.min((1 - r**2) * (1 + pe * r * np.cos(t))))


@claim("model.peclet_forms", "Model (Eqs. peclet, peclet:2, velocity_cond, sigma_0irc1)",
       "Pe = τv/a = (v/v_c)(a0/a), so v < v_c ⇔ Pe < 1 at a = a0, and the disk is under "
       "compression exactly when Pe < 1", "identities")
def peclet_forms(run):
    """τv/a against (v/v_c)(a0/a) on the Péclet table's τ, v, a and a0 (v_c = 4Ẽκ/a0 with each load's κẼ =
    a0²/4τ), and the disk's minimum contact stress just below and above Pe = 1."""
    pe = run.pe
    a0, tau = pe.a0_um.to_numpy() * 1e-6, pe.tau_s.to_numpy()
    v_c = 4 * (a0**2 / (4 * tau)) / a0
    v, a = pe.v_mm_s.to_numpy() * 1e-3, pe.a_um.to_numpy() * 1e-6
    gap = float(np.max(np.abs(peclet(v, a, tau) / ((v / v_c) * (a0 / a)) - 1)))
    lo, hi = 0.99, 1.01
    below, above = _disk_stress_min(lo), _disk_stress_min(hi)
    return judged(
        gap < 1e-12 and below >= 0 and not above >= 0,
        f"largest |τv/a ÷ (v/v_c)(a0/a) − 1| = {gap:.1e} over the friction data; min σ̄ of the disk "
        f"{below:.2g} at Pe = {lo:g}, {above:.2g} at Pe = {hi:g}",
        ("both forms agree and σ̄ = (1 − r̄²)(1 + Pe x̄) turns negative just above Pe = 1",
         "the forms or the compression condition disagree"),
        "fitted τ, a0 and truth's v_c on the Péclet table; σ̄ on a polar grid of the unit disk")


@claim("model.pressure_prefactor", "Model (Eq. p_circ:Pe); Appendix C",
       "pore pressure at Pe < 1 in terms of Fn", "prefactor Fn/(2π a0²)")
def pressure_prefactor(run):
    """Eq. p_circ over the printed Eq. p_circ:Pe at one point of the middle load's disk, Pe = τv/a0."""
    L = float(np.median(run.loads))
    sc = run.scales(np.asarray(L, float) * 1e-3)
    a0, tau, Fn = float(sc.a0), float(sc.tau), L * 1e-3
    v = 0.5 * float(sc.v_c)
    r, cos_t = 0.4 * a0, -0.7
    p = v * r * (a0**2 - r**2) * cos_t / (8 * run.R * run.e0 * run.kappa)
    printed = Fn / (2 * np.pi * a0**2) * (1 - r**2 / a0**2) * (tau * v / a0) * r * cos_t / a0
    ratio = float(p / printed)
    return misprint_unless(
        abs(ratio - 1) <= 1e-9, f"Eq. p_circ gives {ratio:.6g} × the printed form: prefactor 2Fn/(π a0²)",
        ("the forms agree", "a factor 4 (ERRATA #1): p̄ = Pe x̄(1 − r̄²)"),
        "Eq. p_circ (v r (a0² − r²) cosθ/(8Re0κ)) against Eq. p_circ:Pe with Pe = τv/a0, truth's set-up")
