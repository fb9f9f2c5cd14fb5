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
grid_csv = "results/model/fields_pe30/grid.csv"
line_csv = "results/model/fields_pe30/line.csv"
profile_csv = "results/model/fields_pe30/profile.csv"
meta_json = "results/model/fields_pe30/meta.json"
png = "results/figures/figS4_profiles.png"
pdf = "results/figures/figS4_profiles.pdf"
axes_json = "results/figures/figS4_profiles.axes.json"

# %% [markdown]
# # Figure S4: stress and pressure profiles along the sliding direction at Pe = 30
#
# **What it shows.** The model's normalized contact stress σ̄, pore pressure p̄ and network stress
# along the sliding axis at one Péclet number above 1.
#
# **The paper's caption**, in a sentence: profiles of the calculated normalized contact stress (red),
# pore pressure (blue) and network stress (green) along x at y = 0 for Pe = 30.
#
# **What differs from the paper:** the paper writes the network stress with the same symbol σ̄ as the
# contact stress; here it is labelled ā² − x̄².

# %%
import numpy as np
import pandas as pd

from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(grid_csv=grid_csv, line_csv=line_csv, profile_csv=profile_csv, meta_json=meta_json)
fields = run.fields()
profile, line, meta = fields.profile, fields.line, fields.meta

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
ax.plot(profile.x, profile.sigma, "-", color="red", lw=1.5, label=r"contact stress $\bar\sigma$")
ax.plot(profile.x, profile.p, "-", color="blue", lw=1.5, label=r"pore pressure $\bar p$")
ax.plot(profile.x, profile.network, "-", color="green", lw=1.5,
        label=r"network stress $\bar a^2 - \bar x^2$")
ax.axhline(0, color="0.5", lw=0.8)
ax.annotate("", xy=(0.98, 0.45), xytext=(0.85, 0.45), xycoords="axes fraction",
            arrowprops=dict(arrowstyle="-|>", color="k", lw=1.2))
ax.text(0.915, 0.48, "probe", transform=ax.transAxes, ha="center", va="bottom", fontsize=8)
edge = profile[profile.network > 0].x.idxmin()  # the rear contact edge on the axis: σ̄ steps to 0 behind it
ax.annotate("step at the rear edge:\n" + r"$\bar p$ = 0 on the contact line," + "\n" + r"$\bar\sigma = \bar "
                                                                                       r"a^2(1-\zeta^2)$ > 0",
            xy=(profile.x[edge], 0.5 * profile.sigma[edge]), xytext=(-0.98, 1.2), fontsize=7, ha="left",
            va="center",
            arrowprops=dict(arrowstyle="-|>", color="0.3", lw=0.8))
ax.set_xlim(profile.x.min(), profile.x.max())
ax.set_xlabel(r"$\bar x$ ($\bar y$ = 0)")
ax.set_ylabel(r"$\bar\sigma$, $\bar p$, $\bar a^2 - \bar x^2$")
ax.set_title(f"Pe = {meta['pe']:.0f}", fontsize=9)
ax.legend(loc="upper left", frameon=False)
nbkit.finish(fig, png, pdf, axes_json)

# %% [markdown]
# ## Details
#
# Paper's caption: *Profiles of calculated normalized contact stress σ̄ (red), pore pressure
# p̄ (blue) and network stress σ̄ = ā² − r̄² (green) along x direction
# (y = 0) for Pe = 30.*
#
# Here the profiles are the workflow's model fields along ȳ = 0, normalized by
# 2Fₙ/π a₀² and set to zero outside the contact; σ̄ = (ā² − x̄²) + p̄.
# The probe moves toward +x̄.
# (The paper writes the network stress with the symbol σ̄ too; here it is labelled
# ā² − x̄².)

# %%
inside = profile[profile.network > 0]
rows = []
for name in ("sigma", "p", "network"):
    k = inside[name].idxmax()
    rows.append(dict(profile=name, max=inside[name].max(), x_at_max=inside.x[k], min=inside[name].min(),
                     x_at_min=inside.x[inside[name].idxmin()]))
print(f"contact along y = 0: x from {inside.x.min():.4f} to {inside.x.max():.4f} "
      f"(line: {line.x.min():.4f} to {line.x.max():.4f}); "
      f"max |sigma - network - p| = {np.abs(inside.sigma - inside.network - inside.p).max():.1e}")
tables.auto(pd.DataFrame(rows), digits=3)

# %% [markdown]
# **Comparison with the paper.** The three profiles have the paper's structure (table: each profile's
# maximum and minimum and where): the network stress is the parabola ā² − x̄² (maximum ā²), the pore
# pressure is large and positive toward the leading edge with a small suction at the rear, and their
# sum σ̄ vanishes at the front edge x̄ = ā. It jumps to ā²(1 − ζ²) at the rear edge x̄ = −ζā and touches
# zero just inside it (printed at the end), the condition that fixes ζ in this project's solution. The
# identity σ̄ = ā² − x̄² + p̄ holds to the residual printed above. The paper prints no values for this
# figure, so the comparison is qualitative.

# %% [markdown]
# **Why σ̄ jumps at the rear edge.** On the whole contact line the pore pressure is zero (p̄ = 0 is
# its boundary condition), so σ̄ there equals the network stress ā² − r̄². At the front edge the line
# is the circle r̄ = ā, where the sphere's indentation of the film vanishes, so σ̄ falls continuously to
# zero. The rear edge is the half-ellipse x̄ = −ζā cos t, which lies *inside* that circle: there the
# sphere still indents the film (ā² − r̄² > 0), and on the sliding axis σ̄ = ā²(1 − ζ²) at the edge.
# Behind it, in the lost-contact crescent, the model takes the film out of contact and σ̄ is 0, so the
# profile steps from ā²(1 − ζ²) to 0. Nothing in the model forbids this: the network stress of the
# thin film is local (each point responds to its own indentation, MODEL §3), so σ̄ need not be
# continuous at a contact line. What fixes ζ is that σ̄ just touches zero at an *interior* point of the
# trailing half (the dip of the red curve), not at the edge: the rear edge is pulled inward until σ̄ ≥ 0
# holds everywhere inside, and the suction near the rear leaves the step behind. From the data:

# %%
rear = inside.loc[inside.x.idxmin()]
print(f"rear edge on the axis: x = {rear.x:.4f}; sigma there = {rear.sigma:.4f} (the step to 0 behind it); "
      f"abar^2 (1 - zeta^2) = {meta['abar'] ** 2 * (1 - meta['zeta'] ** 2):.4f}; "
      f"sigma's interior minimum {inside.sigma.min():.2e} at x = {inside.x[inside.sigma.idxmin()]:.3f}")
