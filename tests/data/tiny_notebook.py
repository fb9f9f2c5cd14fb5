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
# # A tiny notebook
#
# Used by tests/test_run_notebook.py: it records the modules its kernel starts with, echoes its
# parameters into a JSON file and saves one figure.

# %%
import sys

modules_at_start = sorted(sys.modules)

# %% tags=["parameters"]
out_json = "results/tiny.json"
png = "results/tiny.png"
label = "tiny"

# %%
import json
from pathlib import Path

from poroslide.pipeline import figures

plt = figures.style()
fig, ax = plt.subplots(figsize=(2.0, 1.5))
ax.plot([0, 1], [0, 1])
ax.set_title(label)
figures.save(fig, png)
Path(out_json).write_text(json.dumps({"out_json": out_json, "png": png, "label": label,
                                      "modules_at_start": modules_at_start}), encoding="utf-8")
print("parameters received")
