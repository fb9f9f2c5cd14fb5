# Validation of the configuration (and, in real-data mode, of the input CSVs) before any
# job runs, and the paths every stage shares.
import os
import sys
import warnings
from pathlib import Path

from poroslide.pipeline.config import ConfigError, validate
from poroslide.pipeline.figures import INDENTATION_CAPTION_COLOURS, describe_palette, load_palette
from poroslide.pipeline.io import DataError, DataWarning, partial_files, read_fit, read_inputs
from poroslide.pipeline.scene_choice import ROLES as SCENE_ROLES

# small solves: threaded BLAS only adds contention (see README, Tests and benchmarks)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# jobs import this checkout's poroslide, installed or not (e.g. under --use-conda)
os.environ.update(PYTHONPATH=str(Path(workflow.basedir) / "src"))

try:
    # the user's own settings (--configfile files, --config), without workflow/config.yaml's defaults
    validate(config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml",
             user=workflow.config_settings.overwrite_config)
except ConfigError as err:
    sys.exit(str(err))

SYNTHETIC = config["synthetic"]
if SYNTHETIC:
    DATA = {k: f"data_synthetic/{k}.csv" for k in ("indentation", "friction")}
    _loads = None
    LOADS = {k: sorted(config["loads_mN"]) for k in DATA}
else:
    DATA = {k: config["inputs"][k] for k in ("indentation", "friction")}
    with warnings.catch_warnings(record=True) as _caught:
        warnings.simplefilter("always", DataWarning)
        try:
            _inputs = read_inputs(DATA["indentation"], DATA["friction"], R=config["material"]["R_m"],
                                  e0=config["material"]["e0_m"])
            _loads = _inputs[0]["load_mN"]
            LOADS = {k: sorted(set(d["load_mN"])) for k, d in zip(("indentation", "friction"), _inputs)}
        except DataError as err:
            sys.exit(f"input error: {err}")
    if workflow.is_main_process:
        for _w in _caught:
            print(f"input warning: {_w.message}", file=sys.stderr)

# the fit's outputs are read by later rules: a damaged one (truncated, edited) stops the run here
# with the file to delete, instead of being served as up to date (its mtime may still look fine)
if all(Path(f).exists() for f in ("results/fit/per_load.csv", "results/fit/material.json")):
    try:
        read_fit("results/fit/per_load.csv", "results/fit/material.json")
    except DataError as err:
        sys.exit(f"output error: {err}")


def remove_partial_files():
    """Temporary files of jobs killed before their atomic rename (kill -9): never outputs. Called by
    the workflow's one `onstart` handler (cluster.smk; Snakemake keeps only the last one defined),
    so it runs when a run starts, never in a dry run."""
    for f in partial_files("results", "data_synthetic"):
        f.unlink(missing_ok=True)


FIELD_PE = [f"{pe:g}" for pe in config["model"]["field_pe"]]
# permeability from sliding (issue 15); the section is optional
SLIDING = {"friction": "none", "noise_ab_um": [0.5, 2.0], **config.get("sliding", {})}

# notebook name -> {papermill parameter: input path}; outputs png/pdf are added by notebook_parameters
FIT = {"per_load_csv": "results/fit/per_load.csv", "material_json": "results/fit/material.json"}


def _fields(pe, prefix=""):
    d = f"results/model/fields_pe{pe:g}"
    return {f"{prefix}{t}_{ext}": f"{d}/{t}.{ext}" for t, ext in
            (("grid", "csv"), ("line", "csv"), ("profile", "csv"), ("meta", "json"))}


SCENES = {role: f"results/scenes/{role}.npz" for role in SCENE_ROLES}
TABLES = {"friction_power_laws_csv": "results/tables/friction_power_laws.csv",
          "friction_guides_csv": "results/tables/friction_guides.csv",
          "incompressible_bounds_csv": "results/tables/incompressible_bounds.csv",
          "zeta_trend_csv": "results/tables/zeta_trend.csv",
          "peclet_power_law_csv": "results/tables/peclet_power_law.csv"}

NOTEBOOKS = {
    "fig01_setup": {},
    "fig02_friction_velocity": {"friction_csv": DATA["friction"],
                                "guides_csv": TABLES["friction_guides_csv"]},
    "fig03_cavitation": {"scene_npz": SCENES["cavitation"]},
    "fig04_contact_images": {"scene_low_npz": SCENES["contact_low"], "scene_high_npz": SCENES["contact_high"]},
    "fig05_contact_shape": {"friction_csv": DATA["friction"], "per_load_csv": FIT["per_load_csv"],
                            "power_laws_csv": TABLES["friction_power_laws_csv"], "scene_npz": SCENES["shape_inset"],
                            "zeta_trend_csv": TABLES["zeta_trend_csv"]},
    "fig06_peclet_collapse": {"peclet_csv": "results/peclet.csv", "branch_csv": "results/model/branch.csv",
                              "power_law_csv": TABLES["peclet_power_law_csv"],
                              "bounds_csv": TABLES["incompressible_bounds_csv"]},
    "fig07_contact_simulations": {**_fields(1.0, "pe1_"), **_fields(30.0, "pe30_")},
    "figS1_indentation": {"indentation_csv": DATA["indentation"], **FIT},
    "figS2_branch": {"branch_csv": "results/model/branch.csv"},
    "figS3_stress_map": _fields(30.0),
    "figS4_profiles": _fields(30.0),
    "figK_sliding_kappa": {"friction_csv": DATA["friction"], **FIT, "sliding_csv": "results/fit/sliding.csv", "comparison_csv": "results/fit/sliding_vs_indentation.csv"},
}

# notebook name -> {papermill parameter: set-up value from the config} (not files: no rule input)
_material = {"R_m": config["material"]["R_m"], "e0_m": config["material"]["e0_m"]}
NOTEBOOK_VALUES = {
    "fig01_setup": _material,
    "fig06_peclet_collapse": {"alpha0": config["friction"]["alpha0"], "synthetic": config["synthetic"]},
    "figS1_indentation": {"R_m": config["material"]["R_m"]},
}

# the colours of the loads in words, for the report captions (the notebooks draw the same palette)
LEGEND = {"friction": describe_palette(load_palette(LOADS["friction"])),
          "indentation": describe_palette(load_palette(LOADS["indentation"], caption=INDENTATION_CAPTION_COLOURS))}


def notebook_parameters(name, output):
    """The papermill parameters of a figure notebook: its inputs and the figure files it writes
    (a dict, run by workflow/scripts/run_notebook.py: no shell ever sees these values)."""
    return dict(NOTEBOOKS[name], **NOTEBOOK_VALUES.get(name, {}), png=output.png, pdf=output.pdf,
                axes_json=output.axes)


BENCHMARKS = ["creep", "fits", "contact", "baselines", "fem", "sliding_fit"]
#: which benchmark cases run (benchmarks/_common.py): a smoke set, the report's, or every case
BENCHMARK_CASE_SET = "quick" if config["benchmarks"]["quick"] else "full" if config["benchmarks"]["full"] else "report"
# the replicate study's jobs: seeds 0..n-1 in consecutive chunks of replicates.seeds_per_job
_n, _per_job = config["replicates"]["n"], config["replicates"]["seeds_per_job"]
REPLICATE_CHUNKS = [range(first, min(first + _per_job, _n)) for first in range(0, _n, _per_job)]


REPORT_TABLES = ["hard_cases", "claims", "coverage", "recovered", "peclet_check", "speed_ratios", "closure"]

REPORT_INPUTS = {
    "truth_json": "data_synthetic/truth.json",
    "material_json": "results/fit/material.json",
    "sliding_csv": "results/fit/sliding.csv",
    "sliding_comparison_csv": "results/fit/sliding_vs_indentation.csv",
    "sliding_coverage_csv": "results/sliding/coverage.csv",
    "sliding_paper_csv": "results/fit/sliding_paper.csv",
    **{f"{t}_csv": f"results/report/{t}.csv" for t in REPORT_TABLES},
    "closure_json": "results/report/closure.json",
    "job_times_csv": "results/report/job_times.csv",
    **{f"bench_{b}_csv": f"results/benchmarks/{b}.csv" for b in BENCHMARKS},
}


def all_outputs(report=True):
    out = [
        "results/fit/per_load.csv",
        "results/fit/material.json",
        "results/peclet.csv",
        "results/model/branch.csv",
        "results/fit/sliding.csv",
        "results/fit/sliding_vs_indentation.csv",
        "results/fit/sliding_paper.csv",
    ]
    out += expand("results/model/fields_pe{pe}/{table}.csv", pe=FIELD_PE, table=["grid", "line", "profile"])
    out += expand("results/notebooks/{name}.html", name=NOTEBOOKS)
    out += list(TABLES.values())
    if SYNTHETIC:  # the calibration study and the report need the truth
        out.append("results/replicates/coverage.csv")
        out.append("results/sliding/coverage.csv")
        if report and config["benchmarks"]["enabled"]:
            out.append("results/report/report.html")
    if config["benchmarks"]["enabled"]:
        out += expand("results/benchmarks/{name}.csv", name=BENCHMARKS)
    return out
