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
png = "results/figures/figS3_stress_map.png"
pdf = "results/figures/figS3_stress_map.pdf"
axes_json = "results/figures/figS3_stress_map.axes.json"

# %% [markdown]
# # Figure S3: computed contact stress at Pe = 30
#
# **What it shows.** The model's normalized contact stress over the contact at one Péclet number above
# 1, with the computed contact line: circular front, elliptical rear.
#
# **The paper's caption**, in a sentence: calculated normalized contact stress distribution for Pe =
# 30; the white line is the contact line where p̄ = 0.
#
# **What differs from the paper:** the paper prints no values for this figure, so the comparison is
# qualitative.

# %%
import numpy as np

from poroslide.pipeline.figures import nbkit

plt, run = nbkit.start(grid_csv=grid_csv, line_csv=line_csv, profile_csv=profile_csv, meta_json=meta_json)
fields = run.fields()
grid, sigma, line, meta = fields.grid, fields.sigma, fields.line, fields.meta

# %%
fig, ax = plt.subplots(figsize=(4.8, 3.9))
x, y = sigma.columns.to_numpy(), sigma.index.to_numpy()
image = ax.pcolormesh(x, y, sigma.to_numpy(), cmap="viridis", vmin=0, shading="nearest", rasterized=True)
ax.plot(np.r_[line.x, line.x.iloc[0]], np.r_[line.y, line.y.iloc[0]], "w-", lw=1.5)
ax.annotate("", xy=(0.95, -0.88), xytext=(0.35, -0.88),
            arrowprops=dict(arrowstyle="-|>", color="white", lw=1.5))
ax.text(0.65, -0.8, "probe", color="white", ha="center", va="bottom", fontsize=8)
ax.set_aspect("equal")
ax.set_xlim(x.min(), x.max())
ax.set_ylim(y.min(), y.max())
ax.set_xlabel(r"$\bar x$")
ax.set_ylabel(r"$\bar y$")
ax.set_title(f"Pe = {meta['pe']:.0f}: $\\bar a$ = {meta['abar']:.3f}, $\\zeta$ = {meta['zeta']:.3f}",
             fontsize=9)
fig.colorbar(image, ax=ax, label=r"$\bar\sigma$")
nbkit.finish(fig, png, pdf, axes_json)

# %% [markdown]
# ## Details
#
# Paper's caption: *Calculated normalized contact stress distribution for Pe = 30. The white line
# represents the contact line where p̄ = 0.*
#
# Here the map is the workflow's model field σ̄ = σ/(2Fₙ/π a₀²) on a grid in
# x̄ = x/a₀, ȳ = y/a₀, with the computed contact line (circular front of radius
# ā, elliptical rear of semi-axis ζā) in white. The probe moves toward +x̄.

# %%
k = int(np.argmax(grid.sigma.to_numpy()))
print(f"max sigma = {grid.sigma.iloc[k]:.3f} at x = {grid.x.iloc[k]:.3f}, y = {grid.y.iloc[k]:.3f}; "
      f"contact line spans x in [{line.x.min():.3f}, {line.x.max():.3f}], "
      f"y in [{line.y.min():.3f}, {line.y.max():.3f}]")
print(f"rear semi-axis zeta*abar = {meta['zeta'] * meta['abar']:.3f}; "
      f"front radius abar = {meta['abar']:.3f}; "
      f"solver error {meta['error']:.1e}")

# %% [markdown]
# **Comparison with the paper.** The map has the paper's features: a smaller, asymmetric contact
# (ā and the rear semi-axis ζā printed above) and stress piled up toward the leading edge (its
# largest value on the grid printed above). The white line is where p̄ = 0, imposed as the
# pore-pressure boundary condition. σ̄ goes to zero continuously on the circular front, but on the
# elliptical rear it jumps to the network stress ā² − r̄² (ā²(1 − ζ²) on the axis). The dark band just
# inside the rear edge is where σ̄ touches zero, which is this project's condition that fixes ζ
# (MODEL §3; Fig. S4 gives where). The paper prints no values for this figure, so the comparison is
# qualitative.
