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
branch_csv = "results/model/branch.csv"
png = "results/figures/figS2_branch.png"
pdf = "results/figures/figS2_branch.pdf"
axes_json = "results/figures/figS2_branch.axes.json"

# %% [markdown]
# # Figure S2: computed contact radius and asymmetry against the Péclet number
#
# **What it shows.** The model's contact radius a/a₀ and asymmetry ζ against the Péclet number: both
# start from 1 at Pe = 1 and decrease.
#
# **The paper's caption**, in a sentence: calculated relative changes in contact radius (red) and in
# asymmetry parameter ζ (blue) against Pe.
#
# **What differs from the paper:** the paper's one quoted value (ζ at Pe = 50) is checked in the
# figure; the model has no incompressible limit, so it cannot give the paper's lower bound on a/a₀ or
# the rise of the measured ζ.

# %%
import numpy as np

from poroslide import paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(branch_csv=branch_csv)
branch = run.branch.sort_values("pe")
failed = branch[~branch.success.astype(bool)]
branch = branch[branch.success.astype(bool)]
print(f"{len(branch)} solved points, {len(failed)} failed; largest error {branch.error.max():.1e}")

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
ax.semilogx(branch.pe, branch.abar, "-", color="red", lw=1.5, label=r"$a/a_0$")
ax.semilogx(branch.pe, branch.zeta, "-", color="blue", lw=1.5, label=r"$\zeta$")
ax.semilogx([50], [paper.ZETA_AT_PE50], "s", mfc="none", mec="blue", ms=7,
            label=rf"paper: $\zeta$ = {paper.ZETA_AT_PE50:g} at Pe = 50")
ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
ax.set_xlim(0.1, branch.pe.max())
ax.set_ylim(figures.limits(branch.abar, branch.zeta, include=[paper.ZETA_AT_PE50, 1.0]))
ax.set_xlabel("Pe")
ax.set_ylabel(r"$a/a_0$, $\zeta$")
ax.legend(loc="lower left", frameon=False)
nbkit.finish(fig, png, pdf, axes_json)

# %% [markdown]
# ## Details
#
# Paper's caption: *Calculated relative changes in contact radius a/a₀ (red) and in asymmetry
# parameter ζ (blue) as a function of Pe number. a₀ is the equilibrium contact radius achieved
# for Pe ≤ 1.*
#
# Here the curves are the workflow's model branch: for Pe > 1 the asymmetric steady contact (circular
# front of radius ā, elliptical rear of semi-axis ζā) solved at each Pe; for Pe ≤ 1
# the circular contact ā = ζ = 1, drawn as the plateau that precedes it (left of the
# dotted line). The open square is the paper's check value ζ = 0.56 at Pe = 50.

# %%
targets = [t for t in (1, 2, 5, 10, 30, 50, 100, 300, 1000) if t < 0.9 * branch.pe.max()] + [branch.pe.max()]
# each point once, up to the end
rows = sorted({int((np.log(branch.pe) - np.log(t)).abs().argmin()) for t in targets})
tables.auto(branch.iloc[rows][["pe", "abar", "zeta", "vbar", "error"]].reset_index(drop=True))

# %%
log_pe = np.log(branch.pe)
zeta50, abar50 = (float(np.interp(np.log(50), log_pe, branch[c])) for c in ("zeta", "abar"))
print(f"Pe = 50: zeta = {zeta50:.3f} (paper {paper.ZETA_AT_PE50:g}), a/a0 = {abar50:.3f}")

# %% [markdown]
# **Comparison with the paper.** Both curves start from 1 at Pe = 1 and decrease monotonically, ζ
# faster than a/a₀ at first, as in the paper's figure. The paper's one quoted value, ζ = 0.56 at
# Pe = 50, is checked against the branch above. Going further than the paper quotes, the table gives
# a/a₀ and ζ up to the branch's largest Pe; ζ levels off toward its limit while a/a₀ keeps falling,
# so the two curves cross where the branch reaches far enough (near Pe ≈ 330). The foundation model
# has no incompressible limit, so it cannot reproduce the paper's bound a/a₀ ≈ 0.50–0.60 or the rise
# of the measured ζ at high velocity.
