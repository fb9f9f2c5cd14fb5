"""Every notebook rule: run notebooks/<name>.py with the rule's parameters, write .ipynb and .html.

One Python process per notebook; the parameters arrive as a dict (params.parameters), never
through a shell (see poroslide.pipeline.workflow.notebook). The set-up parameters a figure notebook takes
(params.setup: R_m, e0_m) are read from the fit's material.json (input.setup) here, when it runs.
"""
from poroslide.pipeline.workflow.notebook import run_notebook, setup_parameters

parameters = dict(snakemake.params.parameters)
if snakemake.params.get("setup"):
    parameters.update(setup_parameters(snakemake.input.setup, snakemake.params.setup))
run_notebook(snakemake.input.notebook, snakemake.output.ipynb, snakemake.output.html, parameters,
             log=snakemake.log[0])
