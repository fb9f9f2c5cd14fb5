# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # poroslide report: recovery, calibration, the paper's claims and the cost of accuracy
#
# Does the analysis recover the truth, how sure is it, where does the paper hold, and what does accuracy
# cost?
#
# Built by the workflow from its own products (synthetic data drawn from the model with seeded
# noise, the fits, the replicate study, the model branch and the benchmark tables). Above Pe = 1 the
# friction law used for the synthetic data is **this project's extension of the paper** (MODEL §4:
# dissipation (1/R)∫∫|p x| dA on the computed contact, energy balance with a closure α(ζ), default
# α ≡ 0); the paper gives only the Pe ≤ 1 law.

# %% tags=["parameters"]
truth_json = "data_synthetic/truth.json"
explorer_html = "results/explorer/index.html"
material_json = "results/fit/material.json"
recovered_csv = "results/report/recovered.csv"
peclet_check_csv = "results/report/peclet_check.csv"
coverage_csv = "results/report/coverage.csv"
claims_csv = "results/report/claims.csv"
speed_ratios_csv = "results/report/speed_ratios.csv"
hard_cases_csv = "results/report/hard_cases.csv"
closure_csv = "results/report/closure.csv"
closure_json = "results/report/closure.json"
job_times_csv = "results/report/job_times.csv"
bench_creep_csv = "results/benchmarks/creep.csv"
bench_contact_csv = "results/benchmarks/contact.csv"
bench_baselines_csv = "results/benchmarks/baselines.csv"
bench_fem_csv = "results/benchmarks/fem.csv"
bench_fits_csv = "results/benchmarks/fits.csv"
bench_sliding_fit_csv = "results/benchmarks/sliding_fit.csv"
bench_radii_csv = "results/benchmarks/radii.csv"
bench_predict_csv = "results/benchmarks/predict.csv"
work_precision_png = "results/report/work_precision.png"
coverage_png = "results/report/coverage.png"
closure_png = "results/report/closure.png"
sliding_csv = "results/fit/sliding.csv"
sliding_comparison_csv = "results/fit/sliding_vs_indentation.csv"
sliding_coverage_csv = "results/sliding/coverage.csv"
sliding_paper_csv = "results/fit/sliding_paper.csv"

# %%
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from poroslide import paper
from poroslide.pipeline import figures
from poroslide.pipeline.claims import VERDICTS
from poroslide.pipeline.figures import datanote, nbkit, tables
from poroslide.pipeline.report import summary

plt = figures.style()
truth = json.loads(Path(truth_json).read_text())
print(f"set-up of this run: R = {truth['R_m'] * 1e3:g} mm, e0 = {truth['e0_m'] * 1e6:g} µm, "
      f"Ẽ = {truth['E_tilde_Pa'] / 1e6:g} MPa, κ = {truth['kappa_m4_per_N_s']:.3g} m⁴/N s, loads "
      + ", ".join(f"{row['load_mN']:g}" for row in truth["loads"]) + " mN")

# %% [markdown]
# ## Summary

# %%
recovered = pd.read_csv(recovered_csv)
Markdown(summary.report_summary(recovered,
                                *(pd.read_csv(p) for p in (coverage_csv, claims_csv, speed_ratios_csv,
                                                                      hard_cases_csv))))

# %%
summary.overview_table(recovered)

# %%
here = Path(work_precision_png).resolve().parent
Markdown(f"**Your own gel:** the [explorer page]({os.path.relpath(Path(explorer_html).resolve(), here)}) "
         "computes the contact and friction of any sphere, film, modulus, permeability and loads in the "
         "browser, offline, from the same shipped branch; it opens with this run's set-up.")

# %% [markdown]
# ## Contents
#
# 1. [Recovered against true parameters](#1.-Recovered-against-true-parameters)
# 2. [Calibration over replicates](#2.-Calibration-over-replicates)
# 3. [The paper's claims](#3.-The-paper's-claims)
# 4. [Speed against error](#4.-Speed-against-error)
# 5. [Hard cases](#5.-Hard-cases)
# 6. [The friction closure α(ζ)](#6.-The-friction-closure-%CE%B1(%CE%B6))
# 7. [Permeability from sliding](#7.-Permeability-from-sliding)

# %% [markdown]
# ## 1. Recovered against true parameters
# Standard errors are the linearized least-squares ones (`poroslide.fitting`); z = (estimate − truth)/SE
# (table `recovered.csv`, rule `report_tables`).

# %%
summary.recovered_table(recovered)

# %% [markdown]
# Péclet numbers: Pe from the fitted τ (as the paper does) against Pe from the true τ, both with the
# measured a.

# %%
pe_cmp = pd.read_csv(peclet_check_csv)
print(f"max |Pe_fitted/Pe_true − 1| = {pe_cmp.rel_diff.abs().max():.2e} over {len(pe_cmp)} friction data")
tables.for_people(pe_cmp.groupby("load_mN").rel_diff.agg(["mean", "std", "min", "max"]).reset_index(),
                  {"load_mN": "load (mN)", "mean": "mean", "std": "SD", "min": "min", "max": "max"},
                  digits={"load_mN": "int", "mean": 2, "std": 2, "min": 2, "max": 2},
                  signed=["mean", "min", "max"])

# %% [markdown]
# ## 2. Calibration over replicates
# Each replicate draws a fresh indentation dataset (new seed) and repeats the fits; the table gives
# bias, spread, and the observed coverage of the ±1 SE (nominal 68.3%) and ±2 SE (95.4%) intervals
# with their binomial standard error, and whether each is off by more than 3 SE. Load "joint" is
# the joint fit.

# %%
coverage = pd.read_csv(coverage_csv)
fig, axs = plt.subplots(1, 2, figsize=(9, max(3.6, 0.9 + 0.24 * len(coverage))), sharey=False)
for ax, tag in zip(axs, ("68", "95"), strict=True):
    nominal = coverage[f"nominal_{tag}"].iloc[0]
    labels = [f"{datanote.NAMES.get(p, p)} {load}, σa = {n:g} µm"
              for p, load, n in zip(coverage.parameter, coverage.load, coverage.noise_a_um, strict=True)]
    y = np.arange(len(coverage))
    ax.errorbar(coverage[f"coverage_{tag}"], y, xerr=coverage[f"coverage_{tag}_se"], fmt="o", ms=3, color="k")
    ax.axvline(nominal, color="r", lw=1)
    ax.set_yticks(y, labels, fontsize=8)
    ax.set_xlabel(f"observed coverage (nominal {nominal:.3f})")
fig.tight_layout()
figures.save(fig, coverage_png)
n_bad = int(coverage.off_68.sum() + coverage.off_95.sum())
print(f"{n_bad} of {2 * len(coverage)} coverages differ from nominal by more than 3 binomial SE")
display(tables.auto(coverage.replace({"parameter": datanote.NAMES}), digits=3))

# %% [markdown]
# ## 3. The paper's claims
# One row per quantitative statement of the paper, grouped by the paper's sections ("paper: where":
# section and paragraph). Each verdict is one term of the fixed vocabulary below
# (`poroslide.pipeline.claims.VERDICTS`); the reason, with its numbers, is in the column "why", and the
# computation that decided it in "checked by" (`poroslide.pipeline.claims`, the paper's numbers from
# `poroslide.paper`). Misprints are also listed in `src/poroslide/ERRATA.md`.

# %%
claims = pd.read_csv(claims_csv)
display(Markdown(summary.claims_counts(claims)))
counts = claims.verdict.value_counts()
tables.for_people(pd.DataFrame(dict(verdict=list(VERDICTS), meaning=list(VERDICTS.values()),
                                    rows=[int(counts.get(k, 0)) for k in VERDICTS])),
                  {"verdict": "verdict", "meaning": "meaning", "rows": "rows"}, digits={"rows": "int"})

# %%
tables.for_people(claims, {"section": "paper: where", "claim": "claim", "paper_value": "paper",
                           "computed_value": "this project", "verdict": "verdict", "why": "why",
                           "check": "checked by"})

# %% [markdown]
# ## 4. Speed against error
# Work-precision from the benchmark tables (single-threaded BLAS; the machine is named below).
# The workflow runs the cases behind every statement of this section by default; `benchmarks.full:
# true` runs every case of the scripts in benchmarks/ (the line below says which set this is).

# %%
contact = pd.read_csv(bench_contact_csv)
base = pd.read_csv(bench_baselines_csv)
creep = pd.read_csv(bench_creep_csv)
fem = pd.read_csv(bench_fem_csv)
sliding_fit = pd.read_csv(bench_sliding_fit_csv)
fits_bench = pd.read_csv(bench_fits_csv)
bench_all = pd.concat([contact, base, creep, fem, sliding_fit, fits_bench])
print(f"benchmark case set: {', '.join(sorted(bench_all.case_set.unique()))}; measured on "
      f"{', '.join(sorted(bench_all.machine.unique()))}")
unit = contact[contact.table == "unit"]
# the benchmarked ζ nearest the paper's
zeta0 = float(unit.zeta.iloc[int(np.argmin(np.abs(unit.zeta - paper.ZETA_AT_PE50)))])
fig, axs = plt.subplots(1, 3, figsize=(13, 4))
ax = axs[0]
u = unit[np.isclose(unit.zeta, zeta0)]
ax.loglog(u.time_s, u.err_V.clip(lower=1e-16), "o-", label="lightning (n = 8…48)")
s = base[(base.table == "unit") & np.isclose(base.zeta, zeta0)]
ax.loglog(s.time_s, s.err_V, "s-", label="plain series (N = 5…320)")
for method, g in fem[np.isclose(fem.zeta, zeta0)].groupby("method"):
    ax.loglog(g.time_s, g.err_V, "^-", label=method)
ax.set_xlabel("time per unit solve (s)")
ax.set_ylabel("relative error of V")
ax.set_title(f"unit problem, ζ = {zeta0:g}")
ax.legend(fontsize=7)
ax = axs[1]
for vb, g in base[base.table == "velocity"].groupby("vbar"):
    for method, h in g.groupby("method"):
        ax.loglog(h.time_s, h.err_abar.clip(lower=1e-16), "o-" if method == "lightning" else "s--",
                  label=f"{method}, v̄ = {vb:g}")
ax.set_xlabel("time per contact (s)")
ax.set_ylabel("relative error of ā")
ax.set_title("one contact at given v̄")
ax.legend(fontsize=7)
ax = axs[2]
for method, g in creep[creep.s_range != "1e-12..300, 1e5 points"].groupby("method"):
    ax.loglog(g.time_per_point_s, np.maximum(g.max_rel_err_u, 1e-17), "o", label=method)
ax.set_xlabel("time per point (s)")
ax.set_ylabel("max relative error of u")
ax.set_title("creep-law inversion")
ax.legend(fontsize=7)
fig.tight_layout()
figures.save(fig, work_precision_png)

# %%
ratios = pd.read_csv(speed_ratios_csv)
print(f"at equal (or better) accuracy the lightning solver is {ratios.speed_ratio.min():.0f}–"
      f"{ratios.speed_ratio.max():.0f} times faster than the paper's procedure")
tables.for_people(ratios, {"vbar": "v̄", "paper_step": "paper's step", "paper_err_abar": "paper: error of ā",
                           "paper_time_s": "paper: time (s)", "lightning_err_abar": "lightning: error of ā",
                           "lightning_time_s": "lightning: time (s)", "speed_ratio": "speed-up"},
                  digits={"vbar": 3, "paper_step": 3, "paper_err_abar": 2, "paper_time_s": 2,
                          "lightning_err_abar": 2, "lightning_time_s": 2, "speed_ratio": 2})

# %%
pe_rows = contact[contact.table == "peclet"]
br = contact[contact.table == "branch"].iloc[0]
print(f"whole branch, {int(br.param)} points for Pe in [1, {br.pe:.0f}]: {br.time_s:.1f} s; "
      "one point at rtol = 1e-10:")
tables.for_people(pe_rows[np.isclose(pe_rows.param, 1e-10)],
                  {"pe": "Pe", "time_s": "time (s)", "nfev": "evaluations", "err_abar": "error of ā",
                   "err_zeta": "error of ζ", "est_error": "estimated error"},
                  digits={"pe": 3, "time_s": 2, "nfev": "int", "err_abar": 2, "err_zeta": 2, "est_error": 2})

# %% [markdown]
# The solver as a user calls it: time per point in a default environment (no threading variables
# set; the solver limits BLAS threads around its small solves itself) against single-threaded BLAS,
# unit solves per point, and the first call in a fresh process against a later one
# (`bench_contact.py`'s `speed` table).

# %%
speed = contact[contact.table == "speed"]
per_point = speed[speed.method == "lightning"]
tables.for_people(per_point.assign(ratio=per_point.ms_default / per_point.ms_single),
                  {"pe": "Pe", "param": "rtol", "ms_default": "default env (ms)",
                   "ms_single": "single thread (ms)",
                   "ratio": "default ÷ single", "nfev": "unit solves"},
                  digits={"pe": 4, "param": 2, "ms_default": 3, "ms_single": 3, "ratio": 3, "nfev": "int"})

# %%
first = speed[speed.method == "first_call"]
if len(first):
    f = first.iloc[0]
    print(f"first call in a fresh process at Pe = {f.pe:g}: {f.ms_default:.1f} ms (default env), "
          f"{f.ms_single:.1f} ms (single thread), against {f.later_ms_default:.1f} and "
          f"{f.later_ms_single:.1f} ms for a later call: {f.ms_default / f.later_ms_default:.2f}× and "
          f"{f.ms_single / f.later_ms_single:.2f}×; loading the module poroslide.contact takes "
          f"{f.import_ms_single:.0f} ms")

# %% [markdown]
# The fits on noise-free curves: time against recovery error (analytic Jacobian against scipy's
# finite-difference one; the joint fit includes the per-load fits that give its starting values).

# %%
tables.for_people(fits_bench,
                  {"method": "method", "param": "points", "time_s": "time (s)", "err_tau": "error of τ",
                   "err_E": "error of Ẽ", "err_kappa": "error of κ", "nfev": "function evaluations"},
                  digits={"param": "int", "time_s": 2, "err_tau": 2, "err_E": 2, "err_kappa": 2,
                          "nfev": "int"})

# %% [markdown]
# The sliding fit (section 7) evaluates the branch through a Chebyshev interpolant instead of the
# solver: its error against the solver between the interpolation nodes (where it is largest), one
# vectorised evaluation of many points against one solver call, and the fits' time and recovery
# error (relative on noise-free data; in units of the fit's SE with 1 µm noise on a and b).

# %%
interp = sliding_fit[sliding_fit.method == "interpolant"]
points = interp[interp.err_zeta.notna()]
vec = interp[interp.err_zeta.isna()].iloc[0]
print(f"interpolant against the solver at {len(points)} points between nodes: max |Δζ| = "
      f"{points.err_zeta.max():.1e}, max |Δā|/ā = {points.err_abar.max():.1e} (solver's own error ≤ "
      f"{points.solver_error.max():.1e}); {int(vec.param)} points in {vec.time_s * 1e3:.2f} ms, one solver "
      f"call {points.time_s.median() * 1e3:.0f} ms (median)")
fits = sliding_fit[sliding_fit.method != "interpolant"]
tables.for_people(fits,
                  {"method": "method", "case": "data", "param": "velocities per load", "time_s": "time (s)",
                         "err_vc": "error of v_c", "err_kappa": "error of κ", "nfev": "function evaluations"},
                  digits={"param": "int", "time_s": 2, "err_vc": 2, "err_kappa": 2, "nfev": "int"},
                  missing={"err_vc": "—", "err_kappa": "—"})

# %% [markdown]
# The sliding fit's radii are measured on contact images (`poroslide.scenes.measure`, a fit of the
# image's forward model). Its accuracy over a grid of rear aspect ratios ζ, front radii a (pixels),
# pixel sizes and cameras (noise-free: rounding only; the default camera over several noise draws),
# with the crescent's grey fitted on each image or given (calibrated on resolved crescents, as the
# synthetic friction data do): the largest |mean error| of a and of b on resolved crescents, the
# largest error of a resolved b on crescents 1-3 px wide, the share of crescents unresolved (b then
# a bound), and the time per image. Every case is in results/benchmarks/radii.csv.

# %%
radii = pd.read_csv(bench_radii_csv)
ok = radii[(radii.size_rule != "fixed") & radii.skipped.isna() & (radii.n_ok > 0)]
narrow = ok.crescent_px.between(1.0, 3.0)
rows = []
for (cam, grey), g in ok.groupby(["camera", "crescent_grey"]):
    n = narrow.loc[g.index]
    rows.append({"camera": cam, "crescent grey": grey, "cases": len(g), "images": int(g.n_ok.sum()),
                 "max |bias a| (px)": g.bias_a_px.abs().max(),
                 "max |bias b| resolved (px)": g.loc[g.crescent_px >= 1.0, "bias_b_resolved_px"].abs().max(),
                 "max |err b| 1-3 px, resolved (px)": g.loc[n, "max_abs_err_b_resolved_px"].max(),
                 "unresolved, 1-3 px": 1 - g.loc[n, "resolved_fraction"].mean(),
                 "unresolved, < 1 px": 1 - g.loc[g.crescent_px < 1.0, "resolved_fraction"].mean(),
                 "render (s/image)": g.time_render_s.median(),
                 "measure (s/image)": g.time_measure_s.median()})
radii_summary = pd.DataFrame(rows)
spheres = sorted(ok.R_m.unique())
sphere = ", ".join(f"{r * 1e3:g}" for r in spheres) + " mm" + (
    ", the paper's sphere" if spheres == [paper.R] else "")
print(f"{len(ok)} cases: ζ {ok.zeta.min():.3g} to {ok.zeta.max():.3g}, a {ok.a_px.min():g} to "
      f"{ok.a_px.max():g} px, pixels {', '.join(f'{p:g}' for p in sorted(ok.pixel_um.unique()))} µm, R "
      f"{sphere}; images whose fringes reach the "
      f"border (outside the measurement's conditions): {int((radii.size_rule == 'fixed').sum())} cases, "
      f"{int(radii.error.notna().sum())} refused with their reason")
tables.auto(radii_summary, digits=3)

# %% [markdown]
# Predictions for your own gel (`poroslide.api.predict_sliding`, the `poroslide predict` command):
# the wall time for log-spaced velocities at the benchmark's loads, in-process and as a whole
# command-line process (start-up, imports, computing, writing the CSV), through the shipped
# interpolant and through the contact solver at every point above v_c; and the interpolant
# path's largest difference from the solver path at the solver's velocities, against the bounds
# the table states (every difference within the sum of both paths' bounds: "within bounds").
# Every case is in results/benchmarks/predict.csv.

# %%
predict = pd.read_csv(bench_predict_csv)


def _seconds(x):
    return f"{x * 1e3:.3g} ms" if x < 1 else f"{x:.3g} s"


for r in predict.itertuples():
    spread = (f" (median of {r.runs}, {_seconds(r.wall_min_s)} to {_seconds(r.wall_max_s)})"
              if r.runs > 1 else "")
    per = r.per_point_s * 1e6
    per = f"{per:.3g} µs" if per < 1000 else f"{per / 1e3:.3g} ms"
    solver = f", {int(r.solver_points)} points solved" if r.path == "solver" else ""
    print(f"{r.path}, {r.interface}: {r.n_velocities} velocities × {r.n_loads} loads in {_seconds(r.wall_s)}"
          f"{spread}; {per} per point{solver}")
cmp = predict.dropna(subset=["within_bounds"]).iloc[0]
print(f"interpolant against solver, {int(cmp.solver_points)} points: largest relative difference of a "
      f"{cmp.max_diff_a_m:.1e} (bound {cmp.max_bound_a_m:.1e}), of Ft {cmp.max_diff_Ft_N:.1e} (bound "
      f"{cmp.max_bound_Ft_N:.1e}); largest difference of ζ {cmp.max_diff_zeta:.1e} (bound "
      f"{cmp.max_bound_zeta:.1e}); within bounds: {'yes' if bool(cmp.within_bounds) else 'NO'}")

# %% [markdown]
# The workflow's own cost. Every job of the DAG with its wall time in this run (Snakemake
# `benchmark:` files; rule `rule_times`), and the critical path: the chain of dependent jobs with
# the largest total time, which no number of cores can shorten. The report's own two rules run
# after these tables and are not in them; a job that did not run in this run (its output was up
# to date) shows the time of the run that made it.

# %%
jobs = pd.read_csv(job_times_csv)
path = jobs[jobs.critical].sort_values("critical_order")
print(f"{len(jobs)} jobs, {jobs.s.sum():.0f} s of job time in all; critical path {path.s.sum():.0f} s: "
      + " → ".join(f"{j} ({s:.1f} s)" for j, s in zip(path.job, path.s, strict=True)))
by_rule = (jobs[jobs.rule != "all"].groupby("rule")
           .agg(jobs=("job", "size"), total_s=("s", lambda s: s.sum(min_count=1)), max_s=("s", "max"),
                max_rss_MB=("max_rss_MB", "max"), critical=("critical", "any"))
           .sort_values("total_s", ascending=False, na_position="last").reset_index())
tables.for_people(by_rule, {"rule": "rule", "jobs": "jobs", "total_s": "job time, all jobs (s)",
                            "max_s": "longest job (s)", "max_rss_MB": "peak memory (MB)",
                            "critical": "on the critical path"},
                  digits={"jobs": "int", "total_s": 3, "max_s": 3, "max_rss_MB": 3},
                  missing={"total_s": "after this table", "max_s": "—", "max_rss_MB": "—"})

# %% [markdown]
# ## 5. Hard cases
# What the code returns at the edges of its range: the value, the error it estimates for itself,
# `success`, and the message or the exception raised.

# %%
tables.for_people(pd.read_csv(hard_cases_csv), {"case": "case", "value": "value returned", "estimated_error":
                                                "estimated error", "success": "success",
                                                "outcome": "outcome"},
                  digits={"estimated_error": 2}, missing={"value": "none (raised)", "estimated_error": "—"})

# %% [markdown]
# ## 6. The friction closure α(ζ)
# The line below says how this run's extension decays above the peak against the paper's measured
# exponent, from the sign of the α(ζ) that would give exactly that exponent. That α follows from the energy
# balance, (Ft/Fn)² = 2J(1+ζ)²ā³/(3π) − α(ζ), with the target Ft/Fn = (Ft/Fn)_peak (v̄/v̄_peak)^k at fixed
# load (v ∝ v̄), k = `poroslide.paper.FT_EXPONENT_HIGH` (tables `closure.csv`, `closure.json`).

# %%
closure = pd.read_csv(closure_csv)
c = json.loads(Path(closure_json).read_text())
display(Markdown(nbkit.closure_intro(closure, c, truth.get("alpha0", 0.0))))
fig, ax = plt.subplots(figsize=(5.2, 3.6))
ax.plot(closure.zeta, closure.alpha, "k-", label=f"α(ζ) giving Ft ∝ v$^{{{paper.FT_EXPONENT_HIGH:g}}}$")
ax2 = ax.twinx()
ax2.plot(closure.zeta, closure.share, "b--", label="α / shear term (share of G_poro)")
ax2.set_ylabel("α / (2J(1+ζ)²ā³/3π)", color="b")
ax.axvline(1.0, color="0.6", lw=0.8)
ax.set_xlabel("ζ")
ax.set_ylabel("α")
ax.invert_xaxis()
h1, l1 = ax.get_legend_handles_labels()
h2, l2 = ax2.get_legend_handles_labels()
ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="lower center")
fig.tight_layout()
figures.save(fig, closure_png)
print(f"α = 0 at the model's friction peak, Pe = {c['pe_start']:.2f} (ζ = {c['zeta_start']:.3f}); α peaks at "
      f"{c['alpha_max']:.3f} at ζ = {c['zeta_at_alpha_max']:.3f} (Pe = {c['pe_at_alpha_max']:.1f}) and falls "
      f"to {c['alpha_end']:.3f} at ζ = {c['zeta_end']:.3f}; its share of the shear term rises "
      f"{'monotonically' if c['share_monotone'] else 'non-monotonically'} from 0 to {c['share_end']:.2f}")

# %%
# what the closure table shows, in words that follow it (`poroslide.pipeline.figures.nbkit.closure_reading`)
Markdown(nbkit.closure_reading(closure, c, truth.get("alpha0", 0.0)))

# %% [markdown]
# ## 7. Permeability from sliding
# The steady contact shape gives a second κ, independent of the indentation creep:
# a/a0 = ā(v/v_c) and b/a = ζ(v/v_c) are pure geometry of the branch, so fitting v_c and a0 per
# load (`poroslide.sliding_fit`, on a Chebyshev interpolant of the branch) gives
# Ẽ = 4Re0Fn/(πa0⁴) and κ = v_c a0/(4Ẽ); the joint fit shares Ẽ and κ across loads. The table
# compares the two routes (ratio sliding/indentation, z-score of the difference of the logarithms),
# then the coverage of the sliding fit over replicate datasets: noisy copies of one clean dataset
# (radii = model + Gaussian noise, σ as listed) and datasets whose radii are measured on rendered
# contact images (`poroslide.scenes.measure`, each image's standard errors weighting the fit) at the
# listed camera noise levels; then the paper's own friction peaks read as v_c (ratio = v_peak τ/a0).

# %%
sliding_comparison = pd.read_csv(sliding_comparison_csv)
tables.auto(sliding_comparison, digits=3)

# %%
cov_s = pd.read_csv(sliding_coverage_csv)
tables.auto(cov_s[["quantity", "load_mN", "radii", "noise", "n", "bias_rel", "spread_rel", "mean_se_rel",
                   "z_std", "coverage_68", "coverage_68_se", "coverage_95", "coverage_95_se"]]
            .replace({"quantity": datanote.NAMES}),
            digits=3, missing={"load_mN": "joint"})

# %%
paper_peaks = pd.read_csv(sliding_paper_csv)[["load_mN", "reading", "v_peak_m_s", "tau_s", "a0_m",
                                              "vbar_peak", "kappa_indentation_m4_per_N_s",
                                              "kappa_sliding_m4_per_N_s", "ratio"]]
tables.for_people(paper_peaks, {c: ("the paper's load (mN)" if c == "load_mN" else tables.header(c))
                                for c in paper_peaks.columns}, digits=3)

# %%
joint_k = sliding_comparison[(sliding_comparison.fit == "joint")
                             & (sliding_comparison.quantity == "kappa_m4_per_N_s")]
if len(joint_k):
    r = joint_k.iloc[0]
    print(f"joint κ: sliding {r.sliding:.4g} ± {r.sliding_se:.2g}, indentation {r.indentation:.4g} "
          f"± {r.indentation_se:.2g} (truth {truth['kappa_m4_per_N_s']:.4g}); ratio {r.ratio:.4f}, "
          f"z = {r.z:.2f}")

# %%
# what the three tables show, in words that follow them (`poroslide.pipeline.figures.nbkit.sliding_reading`)
Markdown(nbkit.sliding_reading(sliding_comparison, cov_s, pd.read_csv(sliding_paper_csv),
                               radii=truth.get("friction_radii", "noise")))
