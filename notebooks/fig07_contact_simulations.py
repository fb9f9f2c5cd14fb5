# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% tags=["parameters"]
pe1_grid_csv = "results/model/fields_pe1/grid.csv"
pe1_line_csv = "results/model/fields_pe1/line.csv"
pe1_profile_csv = "results/model/fields_pe1/profile.csv"
pe1_meta_json = "results/model/fields_pe1/meta.json"
pe30_grid_csv = "results/model/fields_pe30/grid.csv"
pe30_line_csv = "results/model/fields_pe30/line.csv"
pe30_profile_csv = "results/model/fields_pe30/profile.csv"
pe30_meta_json = "results/model/fields_pe30/meta.json"
png = "results/figures/fig07_contact_simulations.png"
pdf = "results/figures/fig07_contact_simulations.pdf"
axes_json = "results/figures/fig07_contact_simulations.axes.json"

# %% [markdown]
# # Figure 7: poroelastic contact calculations at Pe = 1 and Pe = 30
#
# **What it shows.** The model's normalized contact stress at two Péclet numbers, with the computed
# contact line, and the pore pressure along the sliding axis: at higher Pe the contact is smaller and
# asymmetric and the pressure piles up at the leading edge.
#
# **The paper's caption**, in a sentence: poroelastic contact calculations for Pe ≥ 1 — contact
# pressure maps at Pe = 1 and Pe = 30 (contact area in white, probe moving left to right) and
# pore-pressure profiles along the sliding direction.
#
# **What differs from the paper:** the paper prints no values for this figure, so the comparison is
# qualitative; each map has its own colour scale (0 to its maximum), so that the Pe = 1 map is not washed
# out by the larger stresses at Pe = 30: compare the colour bars, not the colours.

# %%
import numpy as np
import pandas as pd

from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(pe1_grid_csv=pe1_grid_csv, pe1_line_csv=pe1_line_csv, pe1_profile_csv=pe1_profile_csv,
                       pe1_meta_json=pe1_meta_json, pe30_grid_csv=pe30_grid_csv, pe30_line_csv=pe30_line_csv,
                       pe30_profile_csv=pe30_profile_csv, pe30_meta_json=pe30_meta_json)
cases = {"Pe = 1": run.fields("pe1"), "Pe = 30": run.fields("pe30")}
colours = {"Pe = 1": "red", "Pe = 30": "blue"}

# %%
fig = plt.figure(figsize=(7.0, 6.4))
grid_spec = fig.add_gridspec(2, 5, width_ratios=[1, 0.05, 0.3, 1, 0.05], height_ratios=[1.15, 1],
                             hspace=0.3, wspace=0.08)  # map, its colour bar, a gap, map, its colour bar
for k, (name, c) in enumerate(cases.items()):
    ax = fig.add_subplot(grid_spec[0, 3 * k])
    s = c.sigma
    x, y = s.columns.to_numpy(), s.index.to_numpy()
    image = ax.pcolormesh(x, y, s.to_numpy(), cmap="viridis", vmin=0, vmax=float(s.to_numpy().max()),
                          # one colour scale per map: 0 to its own maximum
                          shading="nearest", rasterized=True)
    line = c.line
    ax.plot(np.r_[line.x, line.x.iloc[0]], np.r_[line.y, line.y.iloc[0]], "w-", lw=1.5)
    ax.set_aspect("equal")
    ax.set_xlim(x.min(), x.max())
    ax.set_ylim(y.min(), y.max())
    ax.set_xlabel(r"$\bar x$")
    if k == 0:
        ax.set_ylabel(r"$\bar y$")
    else:
        ax.tick_params(labelleft=False)  # same ȳ axis as the left map
    colourbar = fig.colorbar(image, cax=fig.add_subplot(grid_spec[0, 3 * k + 1]))
    colourbar.set_label(r"$\bar\sigma$", labelpad=2)
    colourbar.ax.tick_params(labelsize=8)
    meta = c.meta
    ax.set_title(f"{name}: $\\bar a$ = {meta['abar']:.2f}, $\\zeta$ = {meta['zeta']:.2f}", fontsize=9)
    ax.annotate("", xy=(0.95, -0.88), xytext=(0.35, -0.88),
                arrowprops=dict(arrowstyle="-|>", color="white", lw=1.5))
    ax.text(0.65, -0.8, "probe", color="white", ha="center", va="bottom", fontsize=8)

ax = fig.add_subplot(grid_spec[1, :])
for name, c in cases.items():
    prof = c.profile
    ax.plot(prof.x, prof.p, "-", color=colours[name], lw=1.5, label=name)
ax.axhline(0, color="0.5", lw=0.8)
ax.set_xlim(-1.05, 1.05)
ax.set_xlabel(r"$\bar x$ ($\bar y$ = 0)")
ax.set_ylabel(r"$\bar p$")
ax.legend(loc="upper left", frameon=False)
ax.annotate("", xy=(0.98, 0.55), xytext=(0.83, 0.55), xycoords="axes fraction",
            arrowprops=dict(arrowstyle="-|>", color="k", lw=1.2))
ax.text(0.905, 0.58, "probe", transform=ax.transAxes, ha="center", va="bottom", fontsize=8)
nbkit.finish(fig, png, pdf, axes_json, layout=None)  # laid out by its gridspec

# %% [markdown]
# ## Details
#
# Paper's caption: *Poroelastic contact calculations for Pe ≥ 1. Top: normalized contact pressure
# distributions for Pe = 1 and Pe = 30. The white lines delimit the calculated contact area. The
# spherical probe is moving from left to right. Bottom: normalized pore pressure profiles taken
# along the sliding direction in the contact mid-plane for Pe = 1 (red) and Pe = 30 (blue).*
#
# Here the maps are the workflow's model fields: the normalized contact stress
# σ̄ = σ/(2Fₙ/π a₀²) on a grid in x̄ = x/a₀, ȳ = y/a₀ (each map
# on its own colour scale, 0 to its maximum), the computed contact line in white, and the
# normalized pore pressure p̄ along ȳ = 0. The probe moves toward +x̄ (left to right).

# %%
rows = []
for name, c in cases.items():
    prof, meta = c.profile, c.meta
    rows.append(dict(case=name, abar=meta["abar"], zeta=meta["zeta"], p_max=prof.p.max(), p_min=prof.p.min(),
                     x_at_p_max=prof.x[prof.p.idxmax()], lift_over_load=meta.get("lift_over_load"),
                     force_balance=meta.get("force_balance")))
summary = pd.DataFrame(rows)
tables.auto(summary, digits=3)

# %% [markdown]
# **Comparison with the paper.** As the paper describes, the contact at Pe = 1 is the circle ā = 1
# with an antisymmetric pore pressure (p̄ = Pe x̄(1−r̄²), extremes ±0.385, zero net lift), and at
# Pe = 30 it is asymmetric and smaller (ā and ζ in the titles and the table: circular front,
# elliptical rear). Its pore pressure is strongly skewed toward the leading edge (table: p̄ max and
# where, and the small suction p̄ min at the rear), so the pore pressure carries a large share of the
# load (table, `lift_over_load`, from the rule `contact_fields`). The stress integral reproduces the
# imposed load to rounding (`force_balance` = ∫∫σ̄ dĀ − π/2). The paper prints no values for this
# figure, so the comparison is qualitative. Each map has its own colour scale (0 to its own maximum
# σ̄, on its colour bar): with one shared scale the Pe = 1 map, whose stresses are a few times smaller
# than at Pe = 30, would look faint.
