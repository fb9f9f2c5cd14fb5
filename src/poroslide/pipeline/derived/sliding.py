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
from poroslide.pipeline.workflow.io import RADIUS_SE_COLUMNS
from poroslide.results import describe
from poroslide.sliding_fit import (
    FRICTION,
    IdentificationError,
    fit_sliding,
    fit_sliding_joint,
    friction_peak_vbar,
    kappa_consistency,
)

#: Columns of results/fit/sliding.csv.
#: the sliding fit's status "not identified" (`poroslide.results.STATUS["SlidingFit"]`)
NOT_IDENTIFIED = 3
SLIDING_COLUMNS = [
    "fit",
    "load_mN",
    "v_c_m_s",
    "v_c_se_m_s",
    "a0_m",
    "a0_se_m",
    "E_tilde_Pa",
    "E_tilde_se_Pa",
    "kappa_m4_per_N_s",
    "kappa_se_m4_per_N_s",
    "tau_s",
    "n_points",
    "n_above",
    "n_friction",
    "vbar_max",
    "rms_ab_m",
    "chi2_ab",
    "radius_se",
    "dof",
    "friction",
    "success",
    "status",
    "message",
]


def _loads(friction: pd.DataFrame, mode: str):
    """Per load, (Fn, v, a, b[, Ft]) in SI, and the radii's standard errors and correlation (a_se, b_se [m],
    ab_corr) when the table has them (else None; ab_corr None when absent)."""
    out, se = [], []
    given = all(c in friction.columns for c in RADIUS_SE_COLUMNS[:2])
    for load, g in friction.groupby("load_mN", sort=True):
        row = (
            load * 1e-3,
            g["v_mm_s"].to_numpy() * 1e-3,
            g["a_um"].to_numpy() * 1e-6,
            g["b_um"].to_numpy() * 1e-6,
        )
        out.append(row + ((g["Ft_mN"].to_numpy() * 1e-3,) if mode != "none" else ()))
        if given:
            corr = g["ab_corr"].to_numpy() if "ab_corr" in g.columns else None
            se.append((g["a_se_um"].to_numpy() * 1e-6, g["b_se_um"].to_numpy() * 1e-6, corr))
    return out, (se if given else None)


def _not_identified(fit, load_mN, mode, err):
    return dict(fit=fit, load_mN=load_mN, friction=mode, success=False, status=NOT_IDENTIFIED,
                message=describe("SlidingFit", NOT_IDENTIFIED, reason=err))


def fit_sliding_table(friction: pd.DataFrame, *, R: float, e0: float, mode: str = "none",
                      alpha: Closure = alpha_zero) -> pd.DataFrame:
    """Per-load (fit = "load") and joint (fit = "joint", one row per load, Ẽ and κ shared) sliding fits of a
    friction table (load_mN, v_mm_s, Ft_mN, a_um, b_um). A load whose data cannot identify v_c gets a row with
    success False, status 3 (not identified, `poroslide.results.STATUS`) and the reason, not an exception."""
    rows = []
    data, radius_se = _loads(friction, mode)
    for k, (Fn, v, a, b, *Ft) in enumerate(data):
        a_se, b_se, ab_corr = (None, None, None) if radius_se is None else radius_se[k]
        try:
            f = fit_sliding(v, a, b, Ft=Ft[0] if Ft else None, R=R, e0=e0, Fn=Fn, friction=mode, alpha=alpha,
                            a_se=a_se, b_se=b_se, ab_corr=ab_corr)
        except IdentificationError as err:
            rows.append(_not_identified("load", Fn * 1e3, mode, err))
            continue
        rows.append(
            dict(
                fit="load",
                load_mN=Fn * 1e3,
                v_c_m_s=f.v_c,
                v_c_se_m_s=f.v_c_se,
                a0_m=f.a0,
                a0_se_m=f.a0_se,
                E_tilde_Pa=f.E_tilde,
                E_tilde_se_Pa=f.E_tilde_se,
                kappa_m4_per_N_s=f.kappa,
                kappa_se_m4_per_N_s=f.kappa_se,
                tau_s=f.tau,
                n_points=f.n_points,
                n_above=f.n_above,
                n_friction=f.n_friction,
                vbar_max=f.vbar_max,
                rms_ab_m=f.rms_ab,
                chi2_ab=f.chi2_ab,
                radius_se=f.radius_se,
                dof=f.dof,
                friction=mode,
                success=f.success,
                status=f.status,
                message=f.message,
            )
        )
    try:
        j = fit_sliding_joint(data, R=R, e0=e0, friction=mode, alpha=alpha, radius_se=radius_se)
    except IdentificationError as err:
        rows += [_not_identified("joint", d[0] * 1e3, mode, err) for d in data]
    else:
        for k, d in enumerate(data):
            rows.append(
                dict(
                    fit="joint",
                    load_mN=d[0] * 1e3,
                    v_c_m_s=j.v_c[k],
                    v_c_se_m_s=j.v_c_se[k],
                    a0_m=j.a0[k],
                    a0_se_m=j.a0_se[k],
                    E_tilde_Pa=j.E_tilde,
                    E_tilde_se_Pa=j.E_tilde_se,
                    kappa_m4_per_N_s=j.kappa,
                    kappa_se_m4_per_N_s=j.kappa_se,
                    tau_s=j.a0[k] / j.v_c[k],
                    n_points=len(d[1]),
                    n_above=int(j.n_above[k]),
                    n_friction=np.nan,
                    vbar_max=j.vbar_max,
                    rms_ab_m=j.rms_ab,
                    chi2_ab=j.chi2_ab,
                    radius_se=j.radius_se,
                    dof=j.dof,
                    friction=mode,
                    success=j.success,
                    status=j.status,
                    message=j.message,
                )
            )
    return pd.DataFrame(rows, columns=SLIDING_COLUMNS)


def comparison_table(sliding: pd.DataFrame, per_load: pd.DataFrame, material: dict) -> pd.DataFrame:
    """κ, Ẽ (and a0 per load) from sliding against indentation: ratio sliding/indentation and the z-score of
    the difference of the logarithms (independent estimates; SEs in quadrature). Per load from the per-load
    fits, and the joint fits (load_mN empty)."""
    rows = []
    ind = per_load.set_index("load_mN")
    quantities = [
        ("kappa_m4_per_N_s", "kappa_se_m4_per_N_s"),
        ("E_tilde_Pa", "E_tilde_se_Pa"),
        ("a0_m", "a0_se_m"),
    ]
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
    return pd.DataFrame(
        rows,
        columns=[
            "fit",
            "load_mN",
            "quantity",
            "indentation",
            "indentation_se",
            "sliding",
            "sliding_se",
            "ratio",
            "z",
        ],
    )


def _compare(fit, load, q, ind, ind_se, sl, sl_se):
    ratio, z, _ = kappa_consistency(sl, sl_se, ind, ind_se)
    return dict(fit=fit, load_mN=load, quantity=q, indentation=float(ind), indentation_se=float(ind_se),
                sliding=float(sl), sliding_se=float(sl_se), ratio=float(ratio), z=float(z))


def paper_table() -> pd.DataFrame:
    """The paper's friction peaks (Fig. 2) read as v_c, against its indentation τ (Appendix A).

    a0 = (4 R e0 Fn/(π Ẽ))^¼ with the paper's R, e0, Ẽ; κ_indentation = a0²/(4τẼ); κ_sliding = v_c a0/(4Ẽ)
    with v_c = v_peak/v̄_peak. Two readings: the paper's (the peak at Pe = 1, v̄_peak = 1) and this project's
    friction extension with α = 0 (the model's peak, v̄_peak ≈ 1.70). ratio = κ_sliding/κ_indentation =
    v_peak τ/(a0 v̄_peak): Ẽ cancels."""
    readings = [("peak at Pe = 1 (paper)", 1.0),
                ("peak of the friction extension, alpha = 0 (this project)", friction_peak_vbar(alpha_zero))]
    rows = []
    for Fn, tau, v_peak in zip(paper.LOADS, paper.TAU, paper.V_PEAK, strict=True):
        sc = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, Fn)  # κ does not enter a0
        a0 = float(sc.a0)
        k_ind = a0**2 / (4 * tau * paper.E_TILDE)
        for label, vbar_peak in readings:
            v_c = v_peak / vbar_peak
            k_sl = v_c * a0 / (4 * paper.E_TILDE)
            rows.append(
                dict(
                    load_mN=Fn * 1e3,
                    reading=label,
                    tau_s=tau,
                    v_peak_m_s=v_peak,
                    a0_m=a0,
                    E_tilde_Pa=paper.E_TILDE,
                    vbar_peak=vbar_peak,
                    v_c_m_s=v_c,
                    kappa_indentation_m4_per_N_s=k_ind,
                    kappa_sliding_m4_per_N_s=k_sl,
                    ratio=k_sl / k_ind,
                )
            )
    return pd.DataFrame(rows)


#: Columns of the rows of `image_replicate_rows` (results/sliding/image_replicates_camera*.csv).
IMAGE_REPLICATE_COLUMNS = [
    "quantity",
    "load_mN",
    "estimate",
    "se",
    "truth",
    "seed",
    "noise_ab_um",
    "friction",
    "radii",
    "photons_full_scale",
    "read_noise",
    "unresolved",
]


def image_replicate_rows(
    material,
    loads_N,
    velocities_m_s,
    *,
    camera,
    seed: int,
    crescent_gap: float = 60e-9,
    noise_Ft_rel: float = 0.0,
    near_vc=(0, 3.0),
    rtol: float = 1e-10,
    mode: str = "none",
    alpha: Closure = alpha_zero,
    images: dict | None = None,
) -> list[dict]:
    """One replicate of the sliding calibration on radii measured on images: a friction dataset whose a and b
    are measured on contact images rendered with `camera`'s noise and a crescent of water gap
    `crescent_gap` [m] (seed `seed`; `synthetic.friction_dataset`, `images` its cache of noise-free
    images), then the per-load and joint fits weighted by the images' standard errors. Rows as
    `replicate_rows`, with the camera's photons and read noise."""
    from poroslide.synthetic import friction_dataset

    df = pd.DataFrame(
        friction_dataset(
            material,
            loads_N,
            velocities_m_s,
            noise_Ft_rel=noise_Ft_rel,
            seed=seed,
            alpha=alpha,
            rtol=rtol,
            radii="scenes",
            camera=camera,
            crescent_gap=crescent_gap,
            near_vc=near_vc,
            images=images,
        )
    )
    extra = dict(radii="images", photons_full_scale=camera.photons_full_scale, read_noise=camera.read_noise,
                 unresolved=int(np.sum(df["b_se_um"] > 0.25 * camera.pixel * 1e6)))
    return [
        dict(r, **extra)
        for r in _fit_rows(df, material, seed=seed, noise_ab_m=np.nan, mode=mode, alpha=alpha)
    ]


def replicate_rows(clean: pd.DataFrame, material, *, seed: int, noise_ab_m: float, noise_Ft_rel: float = 0.0,
                   mode: str = "none", alpha: Closure = alpha_zero) -> list[dict]:
    """One replicate of the sliding calibration: Gaussian noise (σ = noise_ab_m) on the clean radii,
    log-normal on Ft, then per-load and joint fits. Rows (quantity, load_mN (NaN: joint), estimate, se, truth,
    seed,
    noise_ab_um); loads that cannot be identified are left out."""
    if mode not in FRICTION:
        raise ValueError(f"mode must be one of {', '.join(FRICTION)}, got {mode!r}")
    rng = np.random.default_rng([int(seed), 3])
    df = clean.copy()
    n = len(df)
    df["a_um"] = df["a_um"] + noise_ab_m * 1e6 * rng.standard_normal(n)
    df["b_um"] = df["b_um"] + noise_ab_m * 1e6 * rng.standard_normal(n)
    df["Ft_mN"] = df["Ft_mN"] * np.exp(noise_Ft_rel * rng.standard_normal(n))
    return [dict(r, radii="model + noise") for r in _fit_rows(df, material, seed=seed, noise_ab_m=noise_ab_m,
                                                               mode=mode, alpha=alpha)]


def _fit_rows(df, material, *, seed, noise_ab_m, mode, alpha):
    """The per-load and joint sliding fits of the friction table `df` as replicate rows against the truth."""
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


def noise_label(row) -> str:
    """How a replicate's radii were drawn, for the coverage table: model + noise of σ, or measured on images
    from a camera of so many photons and read noise."""
    if row.get("radii") == "images":
        return f"images, {row['photons_full_scale']:g} photons, read noise {row['read_noise']:g}"
    return f"model + noise, σ = {row['noise_ab_um']:g} µm"


def coverage(replicates: pd.DataFrame) -> pd.DataFrame:
    """`analysis.coverage_table` over the sliding replicates, per quantity, load and noise: `noise` says how
    the radii were drawn (`noise_label`), `radii` whether model + noise or measured on images."""
    from poroslide.pipeline.derived.analysis import coverage_table

    labelled = replicates.assign(noise_a_um=[noise_label(r) for r in replicates.to_dict("records")])
    t = coverage_table(labelled).rename(columns={"noise_a_um": "noise"})
    t.insert(t.columns.get_loc("noise"), "radii", [str(x).split(",")[0] for x in t["noise"]])
    return t
