"""Every notebook rule: run notebooks/<name>.py with the rule's parameters, write .ipynb and .html.

One Python process per notebook; the parameters arrive as a dict (params.parameters), never
through a shell (see poroslide.pipeline.notebook).
"""
from poroslide.pipeline.notebook import run_notebook

run_notebook(snakemake.input.notebook, snakemake.output.ipynb, snakemake.output.html,
             dict(snakemake.params.parameters), log=snakemake.log[0])
