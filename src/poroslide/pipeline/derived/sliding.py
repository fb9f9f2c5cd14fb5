"""Tables of the permeability-from-sliding study: per-load and joint sliding fits, their
comparison with the indentation fit, the paper's friction peaks read as v_c, and the calibration
replicates. Columns carry their units; the fits are `poroslide.sliding_fit`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from poroslide import paper
from poroslide.friction import Closure, alpha_zero
from poroslide.indentation import static_scales
from poroslide.sliding_fit import FRICTION, IdentificationError, fit_sliding, fit_sliding_joint, friction_peak_vbar, \
    kappa_consistency

#: Columns of results/fit/sliding.csv.
SLIDING_COLUMNS = ["fit", "load_mN", "v_c_m_s", "v_c_se_m_s", "a0_m", "a0_se_m", "E_tilde_Pa", "E_tilde_se_Pa",
                   "kappa_m4_per_N_s", "kappa_se_m4_per_N_s", "tau_s", "n_points", "n_above", "n_friction",
                   "vbar_max", "rms_ab_m", "dof", "friction", "success", "status", "message"]


def _loads(friction: pd.DataFrame, mode: str):
    out = []
    for load, g in friction.groupby("load_mN", sort=True):
        row = (load * 1e-3, g["v_mm_s"].to_numpy() * 1e-3, g["a_um"].to_numpy() * 1e-6, g["b_um"].to_numpy() * 1e-6)
        out.append(row + ((g["Ft_mN"].to_numpy() * 1e-3,) if mode != "none" else ()))
    return out


def _not_identified(fit, load_mN, mode, err):
    return dict(fit=fit, load_mN=load_mN, friction=mode, success=False, status=-1, message=f"not identified: {err}")


def fit_sliding_table(friction: pd.DataFrame, *, R: float, e0: float, mode: str = "none",
                      alpha: Closure = alpha_zero) -> pd.DataFrame:
    """Per-load (fit = "load") and joint (fit = "joint", one row per load, Ẽ and κ shared) sliding fits of a
    friction table (load_mN, v_mm_s, Ft_mN, a_um, b_um). A load whose data cannot identify v_c gets a row with
    success False, status −1 and the reason, not an exception."""
    rows = []
    data = _loads(friction, mode)
    for Fn, v, a, b, *Ft in data:
        try:
            f = fit_sliding(v, a, b, Ft=Ft[0] if Ft else None, R=R, e0=e0, Fn=Fn, friction=mode, alpha=alpha)
        except IdentificationError as err:
            rows.append(_not_identified("load", Fn * 1e3, mode, err))
            continue
        rows.append(dict(fit="load", load_mN=Fn * 1e3, v_c_m_s=f.v_c, v_c_se_m_s=f.v_c_se, a0_m=f.a0, a0_se_m=f.a0_se,
                         E_tilde_Pa=f.E_tilde, E_tilde_se_Pa=f.E_tilde_se, kappa_m4_per_N_s=f.kappa,
                         kappa_se_m4_per_N_s=f.kappa_se, tau_s=f.tau, n_points=f.n_points, n_above=f.n_above,
                         n_friction=f.n_friction, vbar_max=f.vbar_max, rms_ab_m=f.rms_ab, dof=f.dof, friction=mode,
                         success=f.success, status=f.status, message=f.message))
    try:
        j = fit_sliding_joint(data, R=R, e0=e0, friction=mode, alpha=alpha)
    except IdentificationError as err:
        rows += [_not_identified("joint", d[0] * 1e3, mode, err) for d in data]
    else:
        for k, d in enumerate(data):
            rows.append(dict(fit="joint", load_mN=d[0] * 1e3, v_c_m_s=j.v_c[k], v_c_se_m_s=j.v_c_se[k], a0_m=j.a0[k],
                             a0_se_m=j.a0_se[k], E_tilde_Pa=j.E_tilde, E_tilde_se_Pa=j.E_tilde_se,
                             kappa_m4_per_N_s=j.kappa, kappa_se_m4_per_N_s=j.kappa_se, tau_s=j.a0[k] / j.v_c[k],
                             n_points=len(d[1]), n_above=int(j.n_above[k]), n_friction=np.nan, vbar_max=j.vbar_max,
                             rms_ab_m=j.rms_ab, dof=j.dof, friction=mode, success=j.success, status=j.status,
                             message=j.message))
    return pd.DataFrame(rows, columns=SLIDING_COLUMNS)


def comparison_table(sliding: pd.DataFrame, per_load: pd.DataFrame, material: dict) -> pd.DataFrame:
    """κ, Ẽ (and a0 per load) from sliding against indentation: ratio sliding/indentation and the z-score of
    the difference of the logarithms (independent estimates; SEs in quadrature). Per load from the per-load
    fits, and the joint fits (load_mN empty)."""
    rows = []
    ind = per_load.set_index("load_mN")
    quantities = [("kappa_m4_per_N_s", "kappa_se_m4_per_N_s"), ("E_tilde_Pa", "E_tilde_se_Pa"), ("a0_m", "a0_se_m")]
    for _, s in sliding[(sliding.fit == "load") & sliding.success.astype(bool)].iterrows():
        if s.load_mN not in ind.index:
            continue
        i = ind.loc[s.load_mN]
        for q, se in quantities:
            rows.append(_compare("load", s.load_mN, q, i[q], i[se], s[q], s[se]))
    joint = sliding[(sliding.fit == "joint") & sliding.success.astype(bool)]
    if len(joint):
        s = joint.iloc[0]
        for q, se in quantities[:2]:
            rows.append(_compare("joint", np.nan, q, material[q], material[se], s[q], s[se]))
    return pd.DataFrame(rows, columns=["fit", "load_mN", "quantity", "indentation", "indentation_se", "sliding",
                                       "sliding_se", "ratio", "z"])


def _compare(fit, load, q, ind, ind_se, sl, sl_se):
    ratio, z, _ = kappa_consistency(sl, sl_se, ind, ind_se)
    return dict(fit=fit, load_mN=load, quantity=q, indentation=float(ind), indentation_se=float(ind_se),
                sliding=float(sl), sliding_se=float(sl_se), ratio=float(ratio), z=float(z))


def paper_table() -> pd.DataFrame:
    """The paper's friction peaks (Fig. 2) read as v_c, against its indentation τ (Appendix A).

    a0 = (4 R e0 Fn/(π Ẽ))^¼ with the paper's R, e0, Ẽ; κ_indentation = a0²/(4τẼ); κ_sliding = v_c a0/(4Ẽ)
    with v_c = v_peak/v̄_peak. Two readings: the paper's (the peak at Pe = 1, v̄_peak = 1) and this project's
    friction extension with α = 0 (the model's peak, v̄_peak ≈ 1.71). ratio = κ_sliding/κ_indentation =
    v_peak τ/(a0 v̄_peak): Ẽ cancels."""
    readings = [("peak at Pe = 1 (paper)", 1.0),
                ("peak of the friction extension, alpha = 0 (this project)", friction_peak_vbar(alpha_zero))]
    rows = []
    for Fn, tau, v_peak in zip(paper.LOADS, paper.TAU, paper.V_PEAK):
        sc = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, Fn)  # κ does not enter a0
        a0 = float(sc.a0)
        k_ind = a0**2 / (4 * tau * paper.E_TILDE)
        for label, vbar_peak in readings:
            v_c = v_peak / vbar_peak
            k_sl = v_c * a0 / (4 * paper.E_TILDE)
            rows.append(dict(load_mN=Fn * 1e3, reading=label, tau_s=tau, v_peak_m_s=v_peak, a0_m=a0,
                             E_tilde_Pa=paper.E_TILDE, vbar_peak=vbar_peak, v_c_m_s=v_c,
                             kappa_indentation_m4_per_N_s=k_ind, kappa_sliding_m4_per_N_s=k_sl, ratio=k_sl / k_ind))
    return pd.DataFrame(rows)


def replicate_rows(clean: pd.DataFrame, material, *, seed: int, noise_ab_m: float, noise_Ft_rel: float = 0.0,
                   mode: str = "none", alpha: Closure = alpha_zero) -> list[dict]:
    """One replicate of the sliding calibration: Gaussian noise (σ = noise_ab_m) on the clean radii, log-normal
    on Ft, then per-load and joint fits. Rows (quantity, load_mN (NaN: joint), estimate, se, truth, seed,
    noise_ab_um); loads that cannot be identified are left out."""
    if mode not in FRICTION:
        raise ValueError(f"mode must be one of {', '.join(FRICTION)}, got {mode!r}")
    rng = np.random.default_rng([int(seed), 3])
    df = clean.copy()
    n = len(df)
    df["a_um"] = df["a_um"] + noise_ab_m * 1e6 * rng.standard_normal(n)
    df["b_um"] = df["b_um"] + noise_ab_m * 1e6 * rng.standard_normal(n)
    df["Ft_mN"] = df["Ft_mN"] * np.exp(noise_Ft_rel * rng.standard_normal(n))
    t = fit_sliding_table(df, R=material.R, e0=material.e0, mode=mode, alpha=alpha)
    t = t[t.success.astype(bool)]
    rows = []
    for _, r in t.iterrows():
        sc = material.scales(r.load_mN * 1e-3)
        if r.fit == "load":
            rows += [dict(quantity="v_c_m_s", load_mN=r.load_mN, estimate=r.v_c_m_s, se=r.v_c_se_m_s,
                          truth=float(sc.v_c)),
                     dict(quantity="kappa_m4_per_N_s", load_mN=r.load_mN, estimate=r.kappa_m4_per_N_s,
                          se=r.kappa_se_m4_per_N_s, truth=material.kappa)]
    joint = t[t.fit == "joint"]
    if len(joint):
        r = joint.iloc[0]
        rows += [dict(quantity="E_tilde_Pa", load_mN=np.nan, estimate=r.E_tilde_Pa, se=r.E_tilde_se_Pa,
                      truth=material.E_tilde),
                 dict(quantity="kappa_m4_per_N_s", load_mN=np.nan, estimate=r.kappa_m4_per_N_s,
                      se=r.kappa_se_m4_per_N_s, truth=material.kappa)]
    return [dict(r, seed=seed, noise_ab_um=noise_ab_m * 1e6, friction=mode) for r in rows]


def coverage(replicates: pd.DataFrame) -> pd.DataFrame:
    """`analysis.coverage_table` over the sliding replicates, per quantity, load and noise level on a, b."""
    from poroslide.pipeline.derived.analysis import coverage_table

    t = coverage_table(replicates.rename(columns={"noise_ab_um": "noise_a_um"}))
    return t.rename(columns={"noise_a_um": "noise_ab_um"})
