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
# # Figure S4: stress and pressure profiles along the sliding direction at Pe = 30
#
# Paper's caption: *Profiles of calculated normalized contact stress $\bar\sigma$ (red), pore pressure
# $\bar p$ (blue) and network stress $\bar\sigma = \bar a^2 - \bar r^2$ (green) along $x$ direction
# ($y$ = 0) for Pe = 30.*
#
# Here the profiles are the workflow's model fields along $\bar y = 0$, normalized by
# $2F_n/\pi a_0^2$ and set to zero outside the contact; $\bar\sigma = (\bar a^2 - \bar x^2) + \bar p$.
# The probe moves toward $+\bar x$.
# (The paper writes the network stress with the symbol $\bar\sigma$ too; here it is labelled
# $\bar a^2 - \bar x^2$.)

# %% tags=["parameters"]
grid_csv = "results/model/fields_pe30/grid.csv"
line_csv = "results/model/fields_pe30/line.csv"
profile_csv = "results/model/fields_pe30/profile.csv"
meta_json = "results/model/fields_pe30/meta.json"
png = "results/figures/figS4_profiles.png"
pdf = "results/figures/figS4_profiles.pdf"
axes_json = "results/figures/figS4_profiles.axes.json"

# %%
import json

import numpy as np
import pandas as pd

from poroslide.pipeline import figures

plt = figures.style()
profile = pd.read_csv(profile_csv)
line = pd.read_csv(line_csv)
with open(meta_json) as f:
    meta = json.load(f)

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
ax.set_xlim(profile.x.min(), profile.x.max())
ax.set_xlabel(r"$\bar x$ ($\bar y$ = 0)")
ax.set_ylabel(r"$\bar\sigma$, $\bar p$, $\bar a^2 - \bar x^2$")
ax.set_title(f"Pe = {meta['pe']:.0f}", fontsize=9)
ax.legend(loc="upper left", frameon=False)
fig.tight_layout()
figures.save(fig, png, pdf)
figures.write_extent(fig, axes_json)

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
pd.DataFrame(rows).round(3)

# %% [markdown]
# **Comparison with the paper.** The three profiles have the paper's structure: the network stress is
# the parabola $\bar a^2 - \bar x^2$ (maximum $\bar a^2$ = 0.494), the pore pressure is large and
# positive toward the leading edge (maximum 3.14 at $\bar x$ ≈ 0.38) with a small suction at the rear
# (−0.40 at $\bar x$ ≈ −0.30), and their sum $\bar\sigma$ (maximum 3.49 at $\bar x$ ≈ 0.36) vanishes
# at the front edge $\bar x = \bar a$ = 0.703. It jumps to 0.32 at the rear edge
# $\bar x = -\zeta\bar a$ = −0.420 and touches zero at $\bar x$ ≈ −0.31, the condition that fixes ζ
# in this project's solution. The identity $\bar\sigma = \bar a^2 - \bar x^2 + \bar p$ holds to 1e-9.
# The paper prints no values for this figure, so the comparison is qualitative.
