"""The workflow and report around the physics: everything that exists for Snakemake and the notebooks.

One folder per concern:

- `workflow`: the plumbing of Snakemake and the rules' scripts: the configuration and its schema
  defaults (`config`), the dataset files, their validation and the one atomic writer (`io`),
  notebook execution (`notebook`), the jobs' times and critical path (`jobs`).
- `derived`: the run's derived tables, each written by a rule: fits, Péclet numbers, branch and
  field tables, replicates (`analysis`), sliding fits (`sliding`), friction regimes (`regimes`),
  the scenes chosen from the data (`scene_choice`), the tables figures and report show
  (`report_tables`).
- `figures`: the figures' look, palette, axes records and deterministic saving; the notebooks'
  shared preamble and finish (`nbkit`) and their displayed tables (`tables`).
- `report`: the report's first screen (`summary`) and the solver's hard cases (`hardcases`).
- `claims`: the paper's claims, one registered function each, checked against the run.

Unlike the physics modules of `poroslide` (numpy and scipy only), this package uses pandas and
matplotlib: install them with the `pipeline` extra (``pip install poroslide[pipeline]``);
`environment.txt` pins them.
"""
