"""The workflow's analysis steps on tables: fits, Péclet numbers, the model branch and fields.

Each function takes and returns pandas tables or plain dicts in the units of
the dataset schemas (`poroslide.pipeline.workflow.io`), so the workflow scripts only read, call
and write.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from poroslide.contact import ContactSolverError, contact_at_peclet, trace_branch
from poroslide.fitting import fit_joint, fit_load
from poroslide.friction import Closure, alpha_zero, friction_ratio, friction_ratio_error
from poroslide.pipeline.workflow import io
from poroslide.sliding import peclet


def fit_indentation_table(df: pd.DataFrame, *, R: float, e0: float, fit_offset: bool = False,
                          check_plausible: bool = True):
    """Per-load and joint fits of an indentation table (load_mN, t_s, a_um).

    Returns
    -------
    per_load : DataFrame
        load_mN, tau_s, tau_se_s, delta_inf_m, delta_inf_se_m, a0_m, a0_se_m, t0_s,
        E_tilde_Pa, E_tilde_se_Pa, kappa_m4_per_N_s, kappa_se_m4_per_N_s, rms_a_m, dof,
        success, status, message (the fit's health, `poroslide.fitting.STATUS`).
    material : dict
        The set-up the fit used, R_m = `R` and e0_m = `e0` [m], and the joint fit: E_tilde_Pa,
        E_tilde_se_Pa, kappa_m4_per_N_s, kappa_se_m4_per_N_s, corr_E_kappa, and diagnostics
        (rms_a_m, dof, nfev, status, message, per-load τ). The workflow writes it as
        results/fit/material.json, the one file the rules after the fit read the set-up from.
    """
    curves, rows = [], []
    for load, g in df.groupby("load_mN", sort=True):
        Fn = load * 1e-3
        t, a = g["t_s"].to_numpy(), g["a_um"].to_numpy() * 1e-6
        f = fit_load(t, a, R=R, e0=e0, Fn=Fn, fit_offset=fit_offset, check_plausible=check_plausible)
        curves.append((Fn, t, a))
        rows.append(dict(load_mN=load, tau_s=f.tau, tau_se_s=f.tau_se, delta_inf_m=f.delta_inf,
                         delta_inf_se_m=f.delta_inf_se, a0_m=f.a0, a0_se_m=f.a0_se, t0_s=f.t0,
                         E_tilde_Pa=f.E_tilde, E_tilde_se_Pa=f.E_tilde_se, kappa_m4_per_N_s=f.kappa,
                         kappa_se_m4_per_N_s=f.kappa_se, rms_a_m=f.rms, dof=f.dof, success=f.success,
                         status=f.status, message=f.message))
    j = fit_joint(curves, R=R, e0=e0, fit_offset=fit_offset, check_plausible=check_plausible)
    material = dict(
        R_m=float(R), e0_m=float(e0),  # the set-up, for the rules after the fit
        E_tilde_Pa=j.E_tilde, E_tilde_se_Pa=j.E_tilde_se, kappa_m4_per_N_s=j.kappa,
        kappa_se_m4_per_N_s=j.kappa_se, corr_E_kappa=j.corr_E_kappa, rms_a_m=j.rms, dof=j.dof,
        nfev=j.nfev, status=j.status, message=j.message, success=j.success, fit_offset=fit_offset,
        per_load=[dict(load_mN=float(F * 1e3), tau_s=float(t), tau_se_s=float(ts), a0_m=float(a),
                       t0_s=float(t0), rms_a_m=float(r))
                  for F, t, ts, a, t0, r in zip(j.Fn, j.tau, j.tau_se, j.a0, j.t0, j.rms_per_load,
                                                strict=True)],
    )
    return pd.DataFrame(rows), material


def peclet_table(friction: pd.DataFrame, per_load: pd.DataFrame) -> pd.DataFrame:
    """Every friction datum with Pe = τ v/a (fitted τ of its load, measured a), a/a0, ζ = b/a, Ft/Fn.

    Raises ValueError naming the load when a friction load has no indentation fit.
    """
    fits = per_load.set_index("load_mN")
    missing = sorted(set(friction["load_mN"]) - set(fits.index))
    if missing:
        raise ValueError(f"friction load_mN={missing[0]:g} has no indentation fit; fitted loads: "
                         f"{sorted(fits.index)}")
    f = fits.loc[friction["load_mN"]]
    out = friction.copy()
    out["tau_s"] = f["tau_s"].to_numpy()
    out["a0_um"] = f["a0_m"].to_numpy() * 1e6
    out["Pe"] = peclet(out["v_mm_s"].to_numpy() * 1e-3, out["a_um"].to_numpy() * 1e-6,
                       out["tau_s"].to_numpy())
    out["a_over_a0"] = out["a_um"] / out["a0_um"]
    out["zeta"] = out["b_um"] / out["a_um"]
    out["Ft_over_Fn"] = out["Ft_mN"] / out["load_mN"]
    out.attrs["lines"] = friction.attrs.get("lines")
    return out


#: v̄ = v τ/a0 beyond which the model's ζ is below 0.5 (`poroslide.branch_interp`): a round contact there
#: (ζ ≥ `ROUND_ZETA`) on two rows or more is a velocity or time unit mistake (×1000), not a material; a
#: κ from indentation 30 × off the sliding one would still put such rows below 0.9.
FAST_VBAR, ROUND_ZETA = 100.0, 0.9
#: v̄ below which the model's contact is the disk (ζ = 1): a crescent there (ζ ≤ `CRESCENT_ZETA`) on two
#: rows or more is a unit mistake the other way.
SLOW_VBAR, CRESCENT_ZETA = 0.1, 0.8


def peclet_mismatch(table: pd.DataFrame, path) -> str | None:
    """Why the friction data's contact shape cannot be at the velocities the indentation fit puts them
    (`peclet_table` rows; v̄ = Pe a/a0 = v/v_c): a message naming the likely unit mistake, or None."""
    vbar = (table["Pe"] * table["a_over_a0"]).to_numpy()
    zeta = table["zeta"].to_numpy()
    lines = table.attrs.get("lines")

    def where(rows):
        if not lines:
            return f"{len(rows)} rows"
        return f"lines {', '.join(str(lines[r]) for r in rows[:4])}{', …' if len(rows) > 4 else ''}"

    round_fast = np.flatnonzero((vbar >= FAST_VBAR) & (zeta >= ROUND_ZETA))
    if len(round_fast) >= 2:
        v = vbar[round_fast]
        return (f"{path}: {where(round_fast)}: at v/v_c = {v.min():.3g} to {v.max():.3g} (v_c = a0/τ "
                f"from the indentation fit) the contact is round (ζ = b/a ≥ {ROUND_ZETA:g}), where the "
                "model's ζ is below 0.5: is v_mm_s in mm/s (not µm/s), and t_s of the indentation file "
                "in seconds (not ms)?")
    crescent_slow = np.flatnonzero((vbar <= SLOW_VBAR) & (zeta <= CRESCENT_ZETA))
    if len(crescent_slow) >= 2:
        v = vbar[crescent_slow]
        return (f"{path}: {where(crescent_slow)}: at v/v_c = {v.min():.3g} to {v.max():.3g} (v_c = a0/τ "
                f"from the indentation fit) the contact is a crescent (ζ = b/a ≤ {CRESCENT_ZETA:g}), where "
                "the model's contact is the disk (ζ = 1): is v_mm_s in mm/s (not m/s), and t_s in seconds "
                "(not minutes)?")
    return None


def branch_table(*, pe_max: float, n: int, alpha: Closure = alpha_zero, rtol: float = 1e-10, part: int = 0,
                 parts: int = 1) -> pd.DataFrame:
    """The computed branch from Pe = 1 to pe_max, with the friction prediction, plus a Pe < 1 segment.

    Each point's solve gives its lift, J and Ft/Fn (J, the costly integral, is computed once per
    point and reused by Ft/Fn). `part` of `parts`: only the rows of the part-th of `parts`
    consecutive slices of the points (the branch itself is traced whole, so every part sees the
    same points); the parts' rows in order are the whole table.
    """
    if not 0 <= part < parts:
        raise ValueError(f"part must be in 0..parts-1, got part={part!r}, parts={parts!r}")
    below = [contact_at_peclet(p, rtol=rtol) for p in np.geomspace(1e-2, 1.0, 21)[:-1]]
    points = below + trace_branch(pe_max, n, rtol=rtol)
    mine = np.array_split(np.arange(len(points)), parts)[part]
    return pd.DataFrame([_branch_row(points[k], alpha) for k in mine])


def _branch_row(c, alpha: Closure) -> dict:
    return dict(pe=c.pe, abar=c.abar, zeta=c.zeta, vbar=c.vbar, V=c.V, lift=c.lift, J=c.J,
                Ft_over_Fn=friction_ratio(c, alpha), error=c.error, J_error=c.J_error,
                lift_error=c.lift_error, Ft_over_Fn_error=friction_ratio_error(c, alpha),
                residual=c.residual, success=c.success, status=c.status)


def write_branch(table: pd.DataFrame, path) -> None:
    """Write (a part of) the branch table as CSV, atomically, 15 significant digits."""
    io.write_csv(table, path, float_format="%.15g")


def merge_branch_parts(paths, out) -> pd.DataFrame:
    """Concatenate the parts written by `write_branch` (in order) into `out`; returns the whole table.

    The lines are joined as written, so `out` has the bytes of the table written in one piece.
    """
    lines: list[str] = []
    for k, f in enumerate(paths):
        text = Path(f).read_text().splitlines(keepends=True)
        if k and text[0] != lines[0]:
            raise ValueError(f"{f}: header {text[0].strip()!r} differs from the first part's "
                             f"{lines[0].strip()!r}")
        lines += text if k == 0 else text[1:]
    with io.atomic_path(out) as tmp:
        Path(tmp).write_text("".join(lines))
    return pd.read_csv(out)


def field_tables(pe: float, *, n_grid: int = 201, rtol: float = 1e-10):
    """Maps of σ̄ and p̄ on an n_grid² square [-1.05, 1.05]², the contact line, and profiles along y = 0.

    Returns (grid, line, profile) DataFrames: grid (x, y, sigma, p), line (x, y),
    profile (x, sigma, p, network).
    """
    c = contact_at_peclet(pe, rtol=rtol)
    if not c.success:
        raise ContactSolverError(f"contact at Pe={pe!r} did not reach rtol: {c.message}")
    s = np.linspace(-1.05, 1.05, n_grid)
    X, Y = np.meshgrid(s, s)
    grid = pd.DataFrame(dict(x=X.ravel(), y=Y.ravel(), sigma=c.stress(X, Y).ravel(),
                             p=c.pressure(X, Y).ravel()))
    lx, ly = c.contact_line(721)
    x = np.linspace(-1.05, 1.05, 841)
    profile = pd.DataFrame(dict(x=x, sigma=c.stress(x, 0.0), p=c.pressure(x, 0.0),
                                network=c.network_stress(x, 0.0)))
    meta = dict(pe=c.pe, abar=c.abar, zeta=c.zeta, vbar=c.vbar, error=c.error, success=c.success,
                lift_over_load=c.lift / (0.5 * np.pi), force_balance=c.force_balance())
    return grid, pd.DataFrame(dict(x=lx, y=ly)), profile, meta


def replicate_fits(material, loads_N, times_s, *, seed: int, noise_a_m: float,
                   fit_offset: bool = False) -> list[dict]:
    """One replicate of the generate-and-fit chain: a fresh indentation dataset, per-load and joint fits.

    Returns rows (one per fitted quantity: tau per load, E_tilde and kappa per load and joint) with
    estimate, standard error and truth, for the calibration study of the report.
    """
    from poroslide.synthetic import indentation_dataset

    df = pd.DataFrame(indentation_dataset(material, loads_N, times_s, noise_a_m=noise_a_m, seed=seed))
    per_load, joint = fit_indentation_table(df, R=material.R, e0=material.e0, fit_offset=fit_offset)
    sc = material.scales(per_load["load_mN"].to_numpy() * 1e-3)
    rows = []
    for k, r in per_load.iterrows():
        load = float(r.load_mN)
        rows += [
            dict(quantity="tau_s", load_mN=load, estimate=r.tau_s, se=r.tau_se_s, truth=float(sc.tau[k])),
            dict(quantity="E_tilde_Pa", load_mN=load, estimate=r.E_tilde_Pa, se=r.E_tilde_se_Pa,
                 truth=material.E_tilde),
            dict(quantity="kappa_m4_per_N_s", load_mN=load, estimate=r.kappa_m4_per_N_s,
                 se=r.kappa_se_m4_per_N_s,
                 truth=material.kappa),
        ]
    rows += [
        dict(quantity="E_tilde_Pa", load_mN=np.nan, estimate=joint["E_tilde_Pa"], se=joint["E_tilde_se_Pa"],
             truth=material.E_tilde),
        dict(quantity="kappa_m4_per_N_s", load_mN=np.nan, estimate=joint["kappa_m4_per_N_s"],
             se=joint["kappa_se_m4_per_N_s"], truth=material.kappa),
    ]
    return [dict(r, seed=seed, noise_a_um=noise_a_m * 1e6) for r in rows]


def replicate_chunk(material, loads_N, times_s, *, seeds, noise_levels_m,
                    fit_offset: bool = False) -> list[dict]:
    """`replicate_fits` for several seeds (in the order given) at every noise level: one job's rows.

    Seed s at noise level k uses the stream seed 1000·s + k, whatever the chunk it runs in, so the
    rows do not depend on how the seeds are split into jobs.
    """
    rows = []
    for seed in seeds:
        for k, noise in enumerate(noise_levels_m):
            rows += replicate_fits(material, loads_N, times_s, seed=int(seed) * 1000 + k, noise_a_m=noise,
                                   fit_offset=fit_offset)
    return rows


def write_replicate_rows(rows: list[dict], path) -> None:
    """Write one job's replicate rows (`replicate_chunk`) as CSV, atomically."""
    io.write_csv(pd.DataFrame(rows), path, float_format=REPLICATE_FLOAT_FORMAT)


def collect_replicates(paths, replicates_out, coverage_out) -> pd.DataFrame:
    """Concatenate the chunks' rows (in the order of `paths`), write them and the coverage table.

    Returns the coverage table. The bytes written depend only on the seeds, not on the chunking.
    """
    rows = pd.concat([io.read_result_csv(f, columns=io.REPLICATE_COLUMNS, rule="fit_replicate")
                      for f in paths], ignore_index=True)
    io.write_csv(rows, replicates_out, float_format=REPLICATE_FLOAT_FORMAT)
    table = coverage_table(rows)
    io.write_csv(table, coverage_out)
    return table


#: Replicate rows are written with 12 significant digits (far below their statistical spread).
REPLICATE_FLOAT_FORMAT = "%.12g"


#: Columns of a coverage table (`coverage_table`).
COVERAGE_COLUMNS = ["quantity", "load_mN", "noise_a_um", "n", "truth", "bias_rel", "bias_rel_se",
                    "spread_rel",
                    "mean_se_rel", "z_mean", "z_std", "coverage_68", "coverage_68_se", "coverage_95",
                    "coverage_95_se"]


def coverage_table(replicates: pd.DataFrame) -> pd.DataFrame:
    """Bias, spread and interval coverage (68%, 95%) with binomial standard errors, per quantity,
    load (NaN: joint fit) and noise level, from the rows of `replicate_fits`; no rows (no replicate
    identified anything, e.g. sliding data all below v_c) give the empty table with its columns."""
    out = []
    keys = ["quantity", "load_mN", "noise_a_um"]
    if replicates.empty:
        return pd.DataFrame(columns=COVERAGE_COLUMNS)
    for key, g in replicates.groupby(keys, dropna=False):
        z = (g.estimate - g.truth) / g.se
        n = len(g)
        row = dict(zip(keys, key, strict=True), n=n, truth=float(g.truth.iloc[0]),
                   bias_rel=float(np.mean(g.estimate / g.truth - 1)),
                   bias_rel_se=float(np.std(g.estimate / g.truth, ddof=1) / np.sqrt(n)),
                   spread_rel=float(np.std(g.estimate / g.truth, ddof=1)),
                   mean_se_rel=float(np.mean(g.se / g.truth)), z_mean=float(z.mean()),
                   z_std=float(z.std(ddof=1)))
        for nominal, width in ((0.6827, 1.0), (0.9545, 2.0)):
            cov = float(np.mean(np.abs(z) <= width))
            tag = f"{round(nominal * 100)}"
            row[f"coverage_{tag}"] = cov
            row[f"coverage_{tag}_se"] = float(np.sqrt(nominal * (1 - nominal) / n))
        out.append(row)
    return pd.DataFrame(out, columns=COVERAGE_COLUMNS)


# ---- the figures' tables: what the data show, so that a figure says only that ----------------------------

def incompressible_validity(bounds: pd.DataFrame, R: float, e0: float, E_tilde: float) -> pd.DataFrame:
    """The incompressible-layer bounds of `report_tables.incompressible_bounds` (load_mN, a_over_a0,
    a_um) with their range of validity: a_over_e0 (the thin-layer contact over the film thickness),
    `valid` (a/e0 ≥ `incompressible.VALID_A_OVER_E0`, where the thin-layer limit is within
    `incompressible.TOLERANCE` of the finite layer), and the measurement behind it at each load:
    a_over_a0_finite (`incompressible.finite_ratio`, both contacts solved for the finite layer) and
    thin_error, the thin-layer value's relative excess over it (NaN for contacts wider than
    `incompressible.FINITE_MAX_A_OVER_E0`, where that excess is below 3 %)."""
    from poroslide import incompressible

    out = bounds.copy()
    out["a_over_e0"] = out.a_um * 1e-6 / e0
    out["valid"] = incompressible.is_valid(out.a_um.to_numpy() * 1e-6, e0)
    out["a_over_a0_finite"] = [incompressible.finite_ratio(R, e0, E_tilde, L * 1e-3,
                                                           nu=incompressible.VALID_NU)
                               # wider: thin is within 3 %
                               if x <= incompressible.FINITE_MAX_A_OVER_E0 else np.nan
                               for L, x in zip(out.load_mN, out.a_over_e0, strict=True)]
    out["thin_error"] = out.a_over_a0 / out.a_over_a0_finite - 1
    return out


def zeta_falls(trend: pd.DataFrame, friction: pd.DataFrame, resolution_um: float) -> pd.DataFrame:
    """`report_tables.zeta_trend` with, per load, whether ζ = b/a falls at all in the data: the
    largest fall of ζ below its value at the slowest velocity (largest_fall) against the resolution
    of ζ there, (1 + ζ) · resolution_um / a (`falls`: beyond it). A ζ that stays at 1 within the
    resolution neither falls nor rises: the contacts stayed symmetric."""
    rows = []
    for load, g in friction.groupby("load_mN"):
        g = g.sort_values("v_mm_s")
        zeta = (g.b_um / g.a_um).to_numpy()
        k = int(np.argmin(zeta))
        tol = (1 + zeta[k]) * resolution_um / float(g.a_um.iloc[k])
        rows.append(dict(load_mN=float(load), largest_fall=float(zeta[0] - zeta[k]),
                         fall_resolution=float(tol), falls=bool(zeta[0] - zeta[k] > tol)))
    return trend.merge(pd.DataFrame(rows), on="load_mN", how="left")


def interior_peaks(pe_law: pd.DataFrame, peclet: pd.DataFrame) -> pd.DataFrame:
    """`report_tables.peclet_power_law` with `peak_inside` per row: whether its friction peak (the
    largest Ft/Fn, at Pe_at_peak) lies inside its load's span of Pe (`regimes.peak_inside`), not at
    the end of the data; the row "all" asks it of the load that has the largest Ft/Fn."""
    from poroslide.pipeline.derived.regimes import peak_inside

    inside = {f"{L:g}": peak_inside(g.Pe, g.Ft_over_Fn) for L, g in peclet.groupby("load_mN")}
    top = float(peclet.load_mN.to_numpy()[np.argmax(peclet.Ft_over_Fn.to_numpy())])
    inside["all"] = inside[f"{top:g}"]
    out = pe_law.copy()
    out["peak_inside"] = [inside.get(str(L), False) for L in out.load_mN]
    return out
