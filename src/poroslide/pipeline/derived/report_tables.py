"""The tables of the report and of the figures, computed by rules so that notebooks only load and plot.

Figures (both modes): `friction_power_laws` (Fig. 2 guides, Fig. 5 arrows), `peclet_power_law`
(Fig. 6). Report (synthetic mode): `recovered_table`, `peclet_check`, `coverage_summary`,
`speed_ratios`, `closure_table`; the claims and hard cases are in `claims` and
`hardcases`. v_c comes from `indentation.static_scales` and Pe from `analysis.peclet_table`: nothing
here re-derives them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from poroslide import paper
from poroslide.friction import alpha_for_exponent
from poroslide.incompressible import bound_ratio
from poroslide.indentation import static_scales
from poroslide.pipeline.derived.analysis import peclet_table
from poroslide.pipeline.derived.regimes import shared_fit
from poroslide.pipeline.workflow.io import FRICTION_COLUMNS

NOMINAL = {"68": 0.6827, "95": 0.9545}


def power_law(x, y):
    """Least-squares fit of log y = log c + k log x; returns (k, c)."""
    k, logc = np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)
    return float(k), float(np.exp(logc))


def friction_power_laws(friction: pd.DataFrame) -> pd.DataFrame:
    """Per load: the largest friction force (v_peak_mm_s, Ft_peak_mN, a_peak_um; `peak_inside`: it is
    not at the slowest or fastest velocity, so the data show a peak) and power laws Ft = c v^k fitted
    from the slowest velocity to it (below) and from it to the fastest (above), with the number of
    points and the velocity span of each (NaN where fewer than 2 points)."""
    rows = []
    for load, g in friction.groupby("load_mN"):
        g = g.sort_values("v_mm_s").reset_index(drop=True)
        k = int(np.argmax(g.Ft_mN.to_numpy()))
        row = dict(load_mN=float(load), v_peak_mm_s=g.v_mm_s[k], Ft_peak_mN=g.Ft_mN[k], a_peak_um=g.a_um[k],
                   peak_inside=bool(0 < k < len(g) - 1))
        for side, part in (("below", g.iloc[: k + 1]), ("above", g.iloc[k:])):
            ok = len(part) >= 2
            exp, pre = power_law(part.v_mm_s, part.Ft_mN) if ok else (np.nan, np.nan)
            row.update({f"n_{side}": len(part), f"exponent_{side}": exp, f"prefactor_{side}": pre,
                        f"v_min_{side}_mm_s": part.v_mm_s.min(), f"v_max_{side}_mm_s": part.v_mm_s.max()})
        rows.append(row)
    return pd.DataFrame(rows)


def peclet_power_law(peclet: pd.DataFrame, pe_max: float = 1.0, noise: float = 0.0) -> pd.DataFrame:
    """Ft/Fn = c Pe^k fitted below `pe_max` per load and over all loads ("all": one slope shared by
    the loads, an intercept per load, SE with the floor of the data's stated relative noise `noise`,
    `regimes.shared_fit`, the estimate the claims quote; its prefactor the geometric mean of the
    loads'), with the slope's standard error (NaN with 3 points or fewer per load), and each load's
    friction peak (Pe, Ft/Fn)."""
    rows = []
    below = peclet[peclet.Pe < pe_max]
    for load, g in [(f"{L:g}", h) for L, h in below.groupby("load_mN")] + [("all", below)]:
        if load == "all":
            k, k_se, c = _shared_law(g, noise)
        else:
            k, c = power_law(g.Pe, g.Ft_over_Fn) if len(g) >= 2 else (np.nan, np.nan)
            k_se = (np.sqrt(np.polyfit(np.log(g.Pe), np.log(g.Ft_over_Fn), 1, cov=True)[1][0, 0])
                    if len(g) > 3 else np.nan)
        peak = (peclet if load == "all" else peclet[peclet.load_mN == float(load)])
        p = peak.loc[peak.Ft_over_Fn.idxmax()]
        rows.append(dict(load_mN=load, n_points=len(g), Pe_min=g.Pe.min(), Pe_max=g.Pe.max(), exponent=k,
                         exponent_se=k_se, prefactor=c, Pe_at_peak=p.Pe, peak_Ft_over_Fn=p.Ft_over_Fn))
    return pd.DataFrame(rows)


def _shared_law(g: pd.DataFrame, noise: float) -> tuple[float, float, float]:
    """(k, SE, prefactor) of Ft/Fn = c_L Pe^k over all loads of g (`regimes.shared_fit`; the
    prefactor the geometric mean of the c_L); NaNs when there are too few points."""
    try:
        k, se, intercepts, _ = shared_fit(g.Pe, g.Ft_over_Fn, g.load_mN, noise)
    except ValueError:
        return np.nan, np.nan, np.nan
    return k, se, float(np.exp(np.mean([c for c, _ in intercepts.values()])))


def zeta_trend(friction: pd.DataFrame, resolution_um: float) -> pd.DataFrame:
    """Per load, whether ζ = b/a falls monotonically with v in the data: the largest rise of ζ between
    consecutive velocities against the resolution of that step, (1 + ζ) · resolution_um / a (a and b
    each measured to `resolution_um`); `monotone` when no rise exceeds it."""
    rows = []
    for load, g in friction.groupby("load_mN"):
        g = g.sort_values("v_mm_s")
        zeta = (g.b_um / g.a_um).to_numpy()
        rise = np.diff(zeta)
        tol = ((1 + zeta[1:]) * resolution_um / g.a_um.to_numpy()[1:])
        k = int(np.argmax(rise - tol)) if len(rise) else 0
        rows.append(dict(load_mN=float(load), n_points=len(g), zeta_first=zeta[0], zeta_last=zeta[-1],
                         zeta_min=zeta.min(), largest_rise=float(rise.max()) if len(rise) else np.nan,
                         resolution_at_largest=float(tol[k]) if len(rise) else np.nan,
                         monotone=bool((rise <= tol).all())))
    return pd.DataFrame(rows)


def incompressible_bounds(R: float, e0: float, E_tilde: float, loads_mN) -> pd.DataFrame:
    """Per load, the incompressible thin-layer lower bound on a/a0 (`incompressible.bound_ratio`: slip at
    the sphere, the paper's ν = 0.45) and that contact's radius, with the Ẽ used."""
    loads = np.asarray(loads_mN, float)
    ratio, a = bound_ratio(R, e0, E_tilde, loads * 1e-3)
    return pd.DataFrame(dict(load_mN=loads, a_over_a0=np.atleast_1d(ratio), a_um=np.atleast_1d(a) * 1e6,
                             E_tilde_Pa=float(E_tilde)))


def recovered_table(truth: dict, per_load: pd.DataFrame, material_fit: dict) -> pd.DataFrame:
    """Recovered against true parameters: per load τ, δ∞, a0, Ẽ, κ, v_c and the joint Ẽ, κ, with
    estimate, SE, truth, relative error and z = (estimate − truth)/SE. v_c = static_scales(fitted Ẽ, κ);
    its SE ignores the Ẽ–κ correlation."""
    true = {row["load_mN"]: row for row in truth["loads"]}
    R, e0 = truth["R_m"], truth["e0_m"]
    rows = []
    for _, r in per_load.sort_values("load_mN").iterrows():
        t = true[r.load_mN]
        vc = float(static_scales(R, e0, r.E_tilde_Pa, r.kappa_m4_per_N_s, r.load_mN * 1e-3).v_c)
        vc_se = vc * np.hypot(r.E_tilde_se_Pa / r.E_tilde_Pa, r.kappa_se_m4_per_N_s / r.kappa_m4_per_N_s)
        for name, est, se, tru in [
            ("τ [s]", r.tau_s, r.tau_se_s, t["tau_s"]),
            ("δ∞ [m]", r.delta_inf_m, r.delta_inf_se_m, t["delta_inf_m"]),
            ("a0 [m]", r.a0_m, r.a0_se_m, t["a0_m"]),
            ("Ẽ [Pa] (this load)", r.E_tilde_Pa, r.E_tilde_se_Pa, truth["E_tilde_Pa"]),
            ("κ [m⁴/N s] (this load)", r.kappa_m4_per_N_s, r.kappa_se_m4_per_N_s, truth["kappa_m4_per_N_s"]),
            ("v_c [m/s] (SE without the Ẽ–κ correlation)", vc, vc_se, t["v_c_m_s"]),
        ]:
            rows.append(dict(load_mN=r.load_mN, quantity=name, truth=tru, estimate=est, se=se))
    for name, key in [("Ẽ [Pa] (joint)", "E_tilde_Pa"), ("κ [m⁴/N s] (joint)", "kappa_m4_per_N_s")]:
        se_key = key.replace("_Pa", "_se_Pa").replace("_m4", "_se_m4")
        rows.append(dict(load_mN=np.nan, quantity=name, truth=truth[key], estimate=material_fit[key],
                         se=material_fit[se_key]))
    out = pd.DataFrame(rows)
    out["rel_error"] = out.estimate / out.truth - 1
    out["z"] = (out.estimate - out.truth) / out.se
    return out


def peclet_check(peclet: pd.DataFrame, truth: dict) -> pd.DataFrame:
    """Pe from the fitted τ (the workflow's) against Pe from the true τ, both with the measured a."""
    true = pd.DataFrame(truth["loads"])[["load_mN", "tau_s", "a0_m"]]
    pe_true = peclet_table(peclet[list(FRICTION_COLUMNS)], true).Pe
    return pd.DataFrame(dict(load_mN=peclet.load_mN, v_mm_s=peclet.v_mm_s, Pe_fitted=peclet.Pe,
                             Pe_true=pe_true,
                             rel_diff=peclet.Pe / pe_true - 1))


def coverage_summary(coverage: pd.DataFrame) -> pd.DataFrame:
    """The replicate coverage table for the report: nominal levels beside the observed ones and
    whether each is off by more than 3 binomial SE."""
    cov = coverage.copy()
    cov["load"] = cov.load_mN.map(lambda x: "joint" if np.isnan(x) else f"{x:g} mN")
    cols = ["quantity", "load", "noise_a_um", "n", "bias_rel", "bias_rel_se", "spread_rel", "mean_se_rel",
            "coverage_68", "coverage_68_se", "coverage_95", "coverage_95_se"]
    out = cov[cols].rename(columns={"quantity": "parameter"})
    for tag, nominal in NOMINAL.items():
        out.insert(out.columns.get_loc(f"coverage_{tag}"), f"nominal_{tag}", nominal)
        out[f"off_{tag}"] = (out[f"coverage_{tag}"] - nominal).abs() > 3 * out[f"coverage_{tag}_se"]
    return out


def speed_ratios(baselines: pd.DataFrame) -> pd.DataFrame:
    """Per v̄ and step of the paper's incremental procedure: the fastest lightning solve at equal or
    better error of ā, and the ratio of their times."""
    rows = []
    for vb, g in baselines[baselines.table == "velocity"].groupby("vbar"):
        light = g[g.method == "lightning"].sort_values("time_s")
        for _, p in g[g.method.str.startswith("paper")].iterrows():
            ok = light[light.err_abar <= p.err_abar]
            if len(ok):
                rows.append(dict(vbar=vb, paper_step=p.param, paper_err_abar=p.err_abar,
                                 paper_time_s=p.time_s,
                                 lightning_time_s=ok.time_s.iloc[0], lightning_err_abar=ok.err_abar.iloc[0],
                                 speed_ratio=p.time_s / ok.time_s.iloc[0]))
    return pd.DataFrame(rows)


def closure_table(branch: pd.DataFrame, exponent: float = paper.FT_EXPONENT_HIGH) -> pd.DataFrame:
    """The α(ζ) that gives Ft ∝ v^exponent above the model's friction peak (MODEL §4), and its
    share of the shear term 2J(1+ζ)²ā³/(3π), along the branch (Pe ≥ 1)."""
    b = branch[branch.success.astype(bool) & (branch.pe >= 1)].reset_index(drop=True)
    mask, alpha = alpha_for_exponent(b.pe, b.vbar, b.Ft_over_Fn, exponent)
    return pd.DataFrame(dict(pe=b.pe[mask], zeta=b.zeta[mask], alpha=alpha[mask],
                             share=alpha[mask] / b.Ft_over_Fn[mask] ** 2)).reset_index(drop=True)


def closure_summary(closure: pd.DataFrame) -> dict:
    """Where α starts (the model's friction peak), peaks and ends along the branch, and whether its
    share of the shear term rises monotonically."""
    k = int(np.nanargmax(closure.alpha.to_numpy()))
    at = lambda col, i: float(closure[col].iloc[i])  # noqa: E731
    return dict(pe_start=at("pe", 0), zeta_start=at("zeta", 0), alpha_max=at("alpha", k),
                zeta_at_alpha_max=at("zeta", k),
                pe_at_alpha_max=at("pe", k), alpha_end=at("alpha", -1), zeta_end=at("zeta", -1),
                share_end=at("share", -1),
                share_monotone=bool((np.diff(closure.share.to_numpy()) >= -1e-12).all()))


def friction_peak(contact_bench: pd.DataFrame) -> dict | None:
    """The friction-peak row of bench_contact.py's table (Pe*, ζ*, Ft/Fn*, Pe* − √3), or None."""
    rows = contact_bench[contact_bench["table"] == "peak"]
    return None if rows.empty else rows.iloc[-1].to_dict()
