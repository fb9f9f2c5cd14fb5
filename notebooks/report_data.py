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
# # poroslide report on your data
#
# What was given, what was fitted, how well the model describes it, and what these data cannot decide.
#
# Built by the workflow in real-data mode (`synthetic: false`) from your indentation and friction files
# and the set-up of your config file. Nothing here is compared with a truth: the fits are judged by
# their standard errors, their residuals and the agreement of two independent routes to the
# permeability κ. Above Pe = 1 the friction model is **this project's extension of the paper** (the
# paper gives only the Pe ≤ 1 law).

# %% tags=["parameters"]
indentation_csv = "data_synthetic/indentation.csv"
friction_csv = "data_synthetic/friction.csv"
material_json = "results/fit/material.json"
per_load_csv = "results/fit/per_load.csv"
peclet_csv = "results/peclet.csv"
branch_csv = "results/model/branch.csv"
sliding_csv = "results/fit/sliding.csv"
sliding_comparison_csv = "results/fit/sliding_vs_indentation.csv"
bounds_csv = "results/tables/incompressible_bounds.csv"
warnings_csv = "results/report/warnings.csv"
residuals_png = "results/report/residuals.png"
explorer_html = "results/explorer/index.html"
figure_pages = []  # the figure pages' HTML files (links below)

# %%
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from poroslide.pipeline import figures
from poroslide.pipeline.figures import tables
from poroslide.pipeline.report import data as report_data
from poroslide.pipeline.workflow import io

plt = figures.style()
material = json.loads(Path(material_json).read_text())
per_load = pd.read_csv(per_load_csv)
peclet = pd.read_csv(peclet_csv)
sliding = pd.read_csv(sliding_csv)
comparison = pd.read_csv(sliding_comparison_csv)
bounds = pd.read_csv(bounds_csv)
run_warnings = pd.read_csv(warnings_csv).fillna("")
files = report_data.input_files(indentation_csv, friction_csv)
undecided = report_data.undecided(peclet, sliding, per_load, bounds)
pm = report_data.value_with_se

# %% [markdown]
# ## Summary

# %%
joint = comparison[(comparison.fit == "joint") & (comparison.quantity == "kappa_m4_per_N_s")]
lines = [f"- **Set-up** (your config): sphere radius R = {material['R_m'] * 1e3:.4g} mm, film thickness "
         f"e0 = {material['e0_m'] * 1e6:.4g} µm; loads {files.loads_mN.iloc[0]} mN (indentation), "
         f"{files.loads_mN.iloc[1]} mN (friction).",
         f"- **Indentation fit** (one Ẽ, κ over the loads): Ẽ = "
         f"{pm(material['E_tilde_Pa'], material['E_tilde_se_Pa'], 'MPa', 1e-6)}, κ = "
         f"{pm(material['kappa_m4_per_N_s'], material['kappa_se_m4_per_N_s'], 'm⁴ N⁻¹ s⁻¹')}; "
         + (material["message"] if material["success"] else f"did not converge ({material['message']})")
         + "."]
pe = peclet.Pe
if len(joint) and np.isfinite(joint.z.iloc[0]) and not (pe > 1).any():
    lines.append(f"- **κ from sliding**: {pm(joint.sliding.iloc[0], joint.sliding_se.iloc[0])} m⁴ N⁻¹ s⁻¹ (z "
                 f"= {float(joint.z.iloc[0]):+.2f} against the indentation's), but no friction datum lies "
                 "above Pe = 1 by the indentation fit: the contact should keep its static shape, and this "
                 "v_c rests on small deviations of the measured a, b from the disk. These data do not "
                 "identify κ from sliding.")
elif len(joint) and np.isfinite(joint.z.iloc[0]):
    z = float(joint.z.iloc[0])
    verdict = "consistent" if abs(z) <= 2 else "not consistent"
    lines.append(f"- **κ from sliding** (v_c from the contact shape): "
                 f"{pm(joint.sliding.iloc[0], joint.sliding_se.iloc[0])} m⁴ N⁻¹ s⁻¹, {verdict} with the "
                 f"indentation's at z = {z:+.2f} (|z| ≤ 2 counts as consistent).")
else:
    lines.append("- **κ from sliding**: not identified on these data (see below).")
lines.append(f"- **Péclet numbers** of the friction data: {pe.min():.3g} to {pe.max():.3g}; "
             f"{int((pe > 1).sum())} of {len(pe)} data above Pe = 1.")
lines.append(f"- **Warnings of the run:** {len(run_warnings) or 'none'}; **what the data cannot decide:** "
             f"{len(undecided) or 'nothing the analysis asks'}.")
Markdown("\n".join(lines))

# %%
here = Path(residuals_png).resolve().parent
explorer_link = os.path.relpath(Path(explorer_html).resolve(), here)
Markdown(f"**Predictions for your gel:** the [explorer page]({explorer_link}) "
         "computes contact and friction in the browser, offline, for any set-up; it opens with your set-up, "
         "loads and velocity range and the material fitted above.")

# %% [markdown]
# ## 1. What was given
# Your files as the workflow read them (columns and units as `data_synthetic/README.md` specifies them),
# with their SHA-256 checksums, so that this report can be tied to the exact files.

# %%
tables.for_people(files,
                  {"kind": "dataset", "file": "file (as given)", "rows": "rows", "loads_mN": "loads (mN)",
                          "columns": "columns [unit]", "sha256": "SHA-256"}, digits={"rows": "int"})

# %% [markdown]
# ## 2. Fits
# Per load, the creep law fitted to a(t) (τ, a0, the depth δ∞); then one Ẽ and κ for all loads
# (standard errors from the linearized least squares; rms: the root-mean-square residual of a).

# %%
tables.for_people(per_load, {"load_mN": "load (mN)", "tau_s": "τ (s)", "tau_se_s": "SE τ (s)",
                             "a0_m": "a0 (µm)", "delta_inf_m": "δ∞ (nm)", "rms_a_m": "rms a (µm)",
                             "success": "converged", "message": "fit"},
                  scale={"a0_m": 1e6, "delta_inf_m": 1e9, "rms_a_m": 1e6}, digits=4)

# %%
Markdown(f"Joint fit over {len(material['per_load'])} load(s), {material['dof']} degrees of freedom: "
         f"Ẽ = {pm(material['E_tilde_Pa'], material['E_tilde_se_Pa'], 'MPa', 1e-6)}, "
         f"κ = {pm(material['kappa_m4_per_N_s'], material['kappa_se_m4_per_N_s'], 'm⁴ N⁻¹ s⁻¹')}, "
         f"correlation of Ẽ and κ {material['corr_E_kappa']:+.2f}, rms residual "
         f"{material['rms_a_m'] * 1e6:.3g} µm, {material['nfev']} model evaluations; {material['message']}.")

# %% [markdown]
# ## 3. Data against the model
# Left: the residual a − a_model of each indentation image against time (the joint fit's Ẽ, κ). Right:
# the friction data's Ft/Fn, a/a0 and ζ relative to the model at their Pe (the computed branch; the
# extension above Pe = 1). A model that describes the data leaves residuals without trend, within
# the measurement's scatter.

# %%
with_ind = io.read_indentation(indentation_csv)
res_i = report_data.indentation_residuals(with_ind, material)
res_f = report_data.friction_residuals(peclet, pd.read_csv(branch_csv))
palette = figures.load_palette(sorted(set(res_i.load_mN) | set(res_f.load_mN)))
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.5, 3.6))
for load, g in res_i.groupby("load_mN"):
    ax1.semilogx(g.t_s, g.residual_um, "o", ms=3, color=figures.load_colour(load, palette),
                 label=f"{load:g} mN")
ax1.axhline(0, color="k", lw=0.8)
ax1.set_xlim(figures.limits(res_i.t_s, log=True))
ax1.set_ylim(figures.limits(res_i.residual_um, include=[0.0]))
ax1.set_xlabel("$t$ (s)")
ax1.set_ylabel(r"$a - a_\mathrm{model}$ (µm)")
ax1.set_title("indentation", fontsize=10)
ax1.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, fontsize=7)
markers = {"Ft_over_Fn": ("o", "$F_t/F_n$"), "a_over_a0": ("s", "$a/a_0$"), "zeta": ("^", r"$\zeta$")}
shown = res_f.dropna(subset=[f"{c}_rel_residual" for c in markers], how="all")
for c, (m, label) in markers.items():
    for load, g in shown.groupby("load_mN"):
        ax2.semilogx(g.Pe, 100 * g[f"{c}_rel_residual"], m, ms=3.5, mfc="none",
                     color=figures.load_colour(load, palette))
    ax2.plot([], [], m, mfc="none", color="0.3", label=label)
ax2.axhline(0, color="k", lw=0.8)
ax2.axvline(1, color="0.6", lw=0.8, ls=":")
values = 100 * shown[[f"{c}_rel_residual" for c in markers]].to_numpy().ravel()
if len(shown):
    ax2.set_xlim(figures.limits(shown.Pe, log=True))
    ax2.set_ylim(figures.limits(values[np.isfinite(values)], include=[0.0]))
ax2.set_xlabel("Pe")
ax2.set_ylabel("data / model − 1 (%)")
ax2.set_title("friction", fontsize=10)
ax2.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, fontsize=7)
fig.tight_layout()
figures.save(fig, residuals_png)

# %%
rms_i = res_i.groupby("load_mN").residual_um.agg(lambda r: float(np.sqrt(np.mean(r**2))))
outside = int(res_f.model_Ft_over_Fn.isna().sum())
text = ("Indentation: rms residual " + ", ".join(f"{v:.3g} µm at {k:g} mN" for k, v in rms_i.items()) + ". ")
if res_f.Ft_over_Fn_rel_residual.notna().any():
    r = 100 * res_f.Ft_over_Fn_rel_residual.dropna()
    text += (f"Friction: Ft/Fn within {r.abs().max():.2g} % of the model (rms {np.sqrt(np.mean(r**2)):.2g} "
             f"%), a/a0 within {100 * res_f.a_over_a0_rel_residual.abs().max():.2g} %, ζ within "
             f"{100 * res_f.zeta_rel_residual.abs().max():.2g} %")
    text += (f"; {outside} datum(s) beyond the computed branch's Pe range are not compared." if outside
             else ".")
else:
    text += "Friction: no datum inside the computed branch's Pe range."
Markdown(text)

# %% [markdown]
# ## 4. Péclet numbers
# Pe = τv/a with each load's fitted τ and the measured a (as the paper does), per datum.

# %%
tables.for_people(peclet, {"load_mN": "load (mN)", "v_mm_s": "v (mm/s)", "Ft_mN": "Ft (mN)", "a_um": "a (µm)",
                           "zeta": "ζ = b/a", "tau_s": "τ (s)", "Pe": "Pe", "a_over_a0": "a/a0",
                           "Ft_over_Fn": "Ft/Fn"}, digits=3)

# %% [markdown]
# ## 5. Two routes to the permeability
# From indentation, κ = a0²/(4τẼ); from sliding, v_c = 4Ẽκ/a0 read from where the contact starts to
# shrink (per load and jointly). z = (sliding − indentation)/√(SE² + SE²).

# %%
if len(comparison):
    display(tables.for_people(comparison, {"fit": "fit", "load_mN": "load (mN)", "quantity": "quantity",
                                           "indentation": "indentation", "indentation_se": "SE",
                                           "sliding": "sliding", "sliding_se": "SE ", "z": "z"},
                              digits=3, missing={"load_mN": "all"}, signed=["z"]))
else:
    print("no sliding fit on these data")
failed = sliding[~sliding.success.astype(bool)]
fitted = sliding[sliding.success.astype(bool)]
if fitted.empty:
    weights = ""
elif fitted.radius_se.astype(bool).all():
    chi2 = fitted.chi2_ab
    weights = (" Each radius is weighted by its own standard error (columns a_se_um, b_se_um of the friction "
               f"file); against them the radii's reduced χ² is {chi2.min():.2f} to {chi2.max():.2f} over the "
               "fits (about 1 when the standard errors are the radii's real scatter).")
else:
    weights = (" The friction file gives no standard errors of the radii (columns a_se_um, b_se_um), so one "
               "common variance of a and b is fitted to the residuals of each fit.")
Markdown(("Every sliding fit converged." if failed.empty else
          "Sliding fits that did not identify v_c: " + "; ".join(
              f"{r.fit} {'' if pd.isna(r.load_mN) else f'{r.load_mN:g} mN '}({r.message})"
              for _, r in failed.iterrows()) + ".") + weights)

# %% [markdown]
# ## 6. What these data cannot decide

# %%
Markdown("\n".join(f"- {s}" for s in undecided) if undecided else
         "These data decide every quantity the analysis asks for (both regimes of Pe, several loads, "
         "both routes to κ).")

# %% [markdown]
# ## 7. Warnings of the run
# The input checks' warnings (run again here on your files) and every Python warning in the jobs' logs.

# %%
if run_warnings.empty:
    display(Markdown("No warning."))
else:
    display(tables.for_people(run_warnings, {"source": "where", "category": "kind", "message": "warning"}))

# %% [markdown]
# ## 8. The figures
# The paper's figures redrawn from your data (each page says what it shows and how it differs from the
# paper's):

# %%
Markdown("\n".join(f"- [{Path(p).stem}]({os.path.relpath(Path(p).resolve(), here)})" for p in figure_pages))
