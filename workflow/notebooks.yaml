# The figure notebooks (notebooks/<name>.py, one rule render_<name> each in workflow/rules/notebooks.smk)
# and what the workflow passes each of them, by papermill parameter. Read by
# poroslide.pipeline.workflow.notebook.read_registry, for the rules and for tests/test_notebooks.py (which checks
# that these are exactly the parameters of each notebook's parameters cell).
#
#   inputs: parameter -> file the notebook reads (a rule input). "{indentation}" and "{friction}" stand
#           for the run's datasets: data_synthetic/<kind>.csv, or the config's inputs.<kind> with
#           synthetic: false.
#   setup:  parameters whose values are the set-up of the run (R_m, e0_m [m]), read from the fit's
#           results/fit/material.json when the notebook runs (that file is then a rule input).
#   config: parameter -> dotted config key whose value is passed.
#
# Every notebook also gets png, pdf and axes_json: the files it writes (the rule's outputs).

fig01_setup:
  setup: [R_m, e0_m]

fig02_friction_velocity:
  inputs:
    friction_csv: "{friction}"
    guides_csv: results/tables/friction_guides.csv
  config:
    synthetic: synthetic

fig03_cavitation:
  inputs:
    scene_npz: results/scenes/cavitation.npz
    friction_csv: "{friction}"

fig04_contact_images:
  inputs:
    scene_low_npz: results/scenes/contact_low.npz
    scene_high_npz: results/scenes/contact_high.npz
  setup: [e0_m]

fig05_contact_shape:
  inputs:
    friction_csv: "{friction}"
    per_load_csv: results/fit/per_load.csv
    guides_csv: results/tables/friction_guides.csv
    scene_npz: results/scenes/shape_inset.npz
    zeta_trend_csv: results/tables/zeta_trend.csv
  config:
    synthetic: synthetic

fig06_peclet_collapse:
  inputs:
    peclet_csv: results/peclet.csv
    branch_csv: results/model/branch.csv
    power_law_csv: results/tables/peclet_power_law.csv
    bounds_csv: results/tables/incompressible_bounds.csv
    guides_csv: results/tables/friction_guides.csv
  config:
    alpha0: friction.alpha0
    synthetic: synthetic

fig07_contact_simulations:
  inputs:
    pe1_grid_csv: results/model/fields_pe1/grid.csv
    pe1_line_csv: results/model/fields_pe1/line.csv
    pe1_profile_csv: results/model/fields_pe1/profile.csv
    pe1_meta_json: results/model/fields_pe1/meta.json
    pe30_grid_csv: results/model/fields_pe30/grid.csv
    pe30_line_csv: results/model/fields_pe30/line.csv
    pe30_profile_csv: results/model/fields_pe30/profile.csv
    pe30_meta_json: results/model/fields_pe30/meta.json

figS1_indentation:
  inputs:
    indentation_csv: "{indentation}"
    per_load_csv: results/fit/per_load.csv
    material_json: results/fit/material.json
  setup: [R_m]

figS2_branch:
  inputs:
    branch_csv: results/model/branch.csv

figS3_stress_map:
  inputs:
    grid_csv: results/model/fields_pe30/grid.csv
    line_csv: results/model/fields_pe30/line.csv
    profile_csv: results/model/fields_pe30/profile.csv
    meta_json: results/model/fields_pe30/meta.json

figS4_profiles:
  inputs:
    grid_csv: results/model/fields_pe30/grid.csv
    line_csv: results/model/fields_pe30/line.csv
    profile_csv: results/model/fields_pe30/profile.csv
    meta_json: results/model/fields_pe30/meta.json

figK_sliding_kappa:
  inputs:
    friction_csv: "{friction}"
    per_load_csv: results/fit/per_load.csv
    material_json: results/fit/material.json
    sliding_csv: results/fit/sliding.csv
    comparison_csv: results/fit/sliding_vs_indentation.csv
