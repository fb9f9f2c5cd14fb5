"""The workflow and report around the physics: everything that exists for Snakemake and the notebooks.

- `config`: validation of the workflow's configuration (schema and cross-field rules).
- `io`: the dataset schemas (CSV readers with one-line errors) and the one atomic writer.
- `analysis`: the workflow's steps on tables (fits, Péclet numbers, branch and field tables,
  replicates, coverage).
- `claims` (with `claims_checks`), `hardcases`: the report's tables (the paper's claims checked; the solver's hard cases).
- `figures`: the figures' shared look and deterministic saving.

Unlike the physics modules of `poroslide` (numpy and scipy only), this package uses pandas and
matplotlib: install them with the `pipeline` extra (``pip install poroslide[pipeline]``);
`environment.txt` pins them.
"""
