# poroslide: the end-to-end replication of Delavoipière et al. (Langmuir 2018).
# Wiring only: configuration, its validation (workflow/rules/common.smk), one .smk per stage.
# Runs from any directory: `snakemake -s <clone>/Snakefile -d <dir> --configfile mine.yaml` writes
# every output under <dir>; the workflow's own files are found from this file's folder.

import os

configfile: os.path.join(workflow.basedir, "workflow", "config.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/cluster.smk"
include: "workflow/rules/data.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/peclet.smk"
include: "workflow/rules/model.smk"
include: "workflow/rules/scenes.smk"
include: "workflow/rules/replicates.smk"
include: "workflow/rules/sliding.smk"
include: "workflow/rules/benchmarks.smk"
include: "workflow/rules/notebooks.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        all_outputs(),
    default_target: True
