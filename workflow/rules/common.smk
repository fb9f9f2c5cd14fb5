# Validation of the configuration (and, in real-data mode, of the input CSVs) before any
# job runs, and the paths every stage shares.
import os
import sys
import warnings
from pathlib import Path

BASE = Path(workflow.basedir)  # the clone: the workflow's own files (outputs go to the working directory)
SRC = BASE / "src"
# The workflow's own files as job inputs, relative to the working directory: Snakemake records
# the set of each job's input paths, and absolute ones would make a moved or copied project (the
# clone and its results together) rerun every notebook and benchmark as "input files changed".
FILES = Path(os.path.relpath(BASE))
# PYTHONPATH: the jobs' Python processes (the scripts of workflow/scripts/ and the kernels that run
# the notebooks) import poroslide from this checkout's src/. Under --use-conda their environment
# (workflow/envs/poroslide.yaml) does not install it, and where it is installed (e.g. an editable
# install of another checkout) they must still run this checkout's code. They inherit the variable
# (a SLURM job's own reading of this Snakefile sets it again). sys.path: this Snakefile's imports
# below (the validation) come from the same src/.
os.environ.update(PYTHONPATH=str(SRC))
if str(SRC) not in sys.path:
    sys.path.insert(0, str(SRC))

from poroslide.pipeline.workflow.config import (ConfigError, check_data_loads, check_files, input_dirs,
                                                setup_from_config, validate)
from poroslide.pipeline.figures import INDENTATION_CAPTION_COLOURS, describe_palette, load_palette
from poroslide.pipeline.workflow.io import (DataError, DataWarning, partial_files, read_fit, read_friction,
                                   read_indentation, read_inputs, sha256)
from poroslide.pipeline.workflow.notebook import read_registry
from poroslide.pipeline.derived.scene_choice import ROLES as SCENE_ROLES

# small solves: threaded BLAS only adds contention (see README, Tests and benchmarks)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

try:
    # what Snakemake read without a word: a key given twice (YAML keeps the last)
    check_files([BASE / "workflow" / "config.yaml", *(workflow.config_settings.configfiles or [])])
    # the user's own settings (--configfile files, --config), without workflow/config.yaml's defaults;
    # fills in the schema's defaults, so that every key below is read as config[...]
    validate(config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml",
             user=workflow.config_settings.overwrite_config,
             input_dirs=input_dirs(workflow.config_settings.configfiles or [], workflow.config_settings.config))
except ConfigError as err:
    sys.exit(str(err))

SYNTHETIC = config["synthetic"]
DATA = ({k: f"data_synthetic/{k}.csv" for k in ("indentation", "friction")} if SYNTHETIC else
        {k: config["inputs"][k] for k in ("indentation", "friction")})
# the loads of each dataset (for the figure captions): the config's, or read from the user's files
_LOADS = {k: sorted(config["loads_mN"]) for k in DATA} if SYNTHETIC else {}

# Files are read here only to validate them, and only in the process that plans the run (not in
# each job's, e.g. under SLURM, where a job re-reads this Snakefile): the user's input files in
# real-data mode, against the config's set-up, and the fit's outputs if they exist.
if workflow.is_main_process and not SYNTHETIC:
    with warnings.catch_warnings(record=True) as _caught:
        warnings.simplefilter("always", DataWarning)
        _setup = setup_from_config(config)
        try:
            _inputs = read_inputs(DATA["indentation"], DATA["friction"], R=_setup["R_m"], e0=_setup["e0_m"],
                                  plausible=config["check_plausibility"])
        except DataError as err:
            sys.exit(f"input error: {err}")
    for _w in _caught:
        print(f"input warning: {_w.message}", file=sys.stderr)
    _LOADS = {k: sorted(set(d["load_mN"])) for k, d in zip(("indentation", "friction"), _inputs)}
    try:
        check_data_loads(config, workflow.config_settings.overwrite_config, _LOADS["indentation"])
    except ConfigError as err:
        sys.exit(str(err))

# a real-data run in a folder that holds a synthetic run's products: those are not about the user's data
#: what only a synthetic run writes (the truth, the calibration studies, the paper's peaks, the report's tables)
SYNTHETIC_ONLY = ["data_synthetic/truth.json", "results/fit/sliding_paper.csv", "results/replicates",
                  "results/sliding/coverage.csv", "results/report/claims.csv", "results/report/recovered.csv"]
if workflow.is_main_process and not SYNTHETIC and any(Path(f).exists() for f in SYNTHETIC_ONLY):
    print("note: this folder also holds a synthetic run's products (" + ", ".join(
        f for f in SYNTHETIC_ONLY if Path(f).exists()) + "): they are not about your data; run yours in its own "
        "folder (snakemake -d <folder>) to keep them apart", file=sys.stderr)

# the fit's outputs are read by later rules: a damaged one (truncated, edited) stops the run here
# with the file to delete, instead of being served as up to date (its mtime may still look fine)
if workflow.is_main_process and all(Path(f).exists() for f in ("results/fit/per_load.csv",
                                                               "results/fit/material.json")):
    try:
        read_fit("results/fit/per_load.csv", "results/fit/material.json")
    except DataError as err:
        sys.exit(f"output error: {err}")


def data_digest(*kinds):
    """{kind: SHA-256} of the user's data files `kinds`, a parameter of the rules that read them.
    Snakemake reruns a job whose parameters changed, so a file replaced by another of older mtime
    (cp -p, rsync -a) is analysed again, not served from the old results. Empty in synthetic mode
    (the workflow writes those files itself)."""
    if SYNTHETIC:
        return {}
    return {k: _DIGESTS.setdefault(k, sha256(DATA[k])) for k in kinds}


_DIGESTS = {}


def data_loads(kind):
    """The loads [mN] of the run's dataset `kind` (indentation or friction). In real-data mode a
    job's process (which skips the validation above) reads them from the file when asked."""
    if kind not in _LOADS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DataWarning)  # reported once, by the validation
            reader = read_indentation if kind == "indentation" else read_friction
            _LOADS[kind] = sorted(set(reader(DATA[kind])["load_mN"]))
    return _LOADS[kind]


def legend(kind):
    """The colours of the loads in words, for the report captions (the notebooks draw the same palette)."""
    caption = {"caption": INDENTATION_CAPTION_COLOURS} if kind == "indentation" else {}
    return describe_palette(load_palette(data_loads(kind), **caption))


def remove_partial_files():
    """Temporary files of jobs killed before their atomic rename (kill -9): never outputs. Called by
    the workflow's one `onstart` handler (cluster.smk; Snakemake keeps only the last one defined),
    so it runs when a run starts, never in a dry run."""
    for f in partial_files("results", "data_synthetic"):
        f.unlink(missing_ok=True)


FIELD_PE = [f"{pe:g}" for pe in config["model"]["field_pe"]]

TABLES = {"friction_power_laws_csv": "results/tables/friction_power_laws.csv",
          "friction_guides_csv": "results/tables/friction_guides.csv",
          "incompressible_bounds_csv": "results/tables/incompressible_bounds.csv",
          "zeta_trend_csv": "results/tables/zeta_trend.csv",
          "peclet_power_law_csv": "results/tables/peclet_power_law.csv"}

# the figure notebooks and what each is passed (papermill parameters): data, workflow/notebooks.yaml
NOTEBOOKS = read_registry(Path(workflow.basedir) / "workflow" / "notebooks.yaml")


def _registry_path(path):
    """A registry input: "{indentation}" and "{friction}" stand for the run's datasets."""
    return DATA[path[1:-1]] if path in ("{indentation}", "{friction}") else path


def _config_value(key):
    value = config
    for part in key.split("."):
        value = value[part]
    return value


#: notebook name -> {papermill parameter: input file}
NOTEBOOK_INPUTS = {name: {param: _registry_path(f) for param, f in nb["inputs"].items()}
                   for name, nb in NOTEBOOKS.items()}


def notebook_parameters(name, output):
    """The papermill parameters of a figure notebook: its inputs, its config values and the figure
    files it writes (a dict, run by workflow/scripts/run_notebook.py: no shell ever sees these values;
    that script adds the set-up values, read from material.json when the job runs)."""
    values = {param: _config_value(key) for param, key in NOTEBOOKS[name]["config"].items()}
    return dict(NOTEBOOK_INPUTS[name], **values, png=output.png, pdf=output.pdf, axes_json=output.axes)


BENCHMARKS = ["creep", "fits", "contact", "baselines", "fem", "sliding_fit", "radii", "predict"]
#: which benchmark cases run (benchmarks/_common.py): a smoke set, the report's, or every case
BENCHMARK_CASE_SET = "quick" if config["benchmarks"]["quick"] else "full" if config["benchmarks"]["full"] else "report"
# the replicate study's jobs: seeds 0..n-1 in consecutive chunks of replicates.seeds_per_job
_n, _per_job = config["replicates"]["n"], config["replicates"]["seeds_per_job"]
REPLICATE_CHUNKS = [range(first, min(first + _per_job, _n)) for first in range(0, _n, _per_job)]


REPORT_TABLES = ["hard_cases", "claims", "coverage", "recovered", "peclet_check", "speed_ratios", "closure"]

#: the offline explorer page (rule explorer), linked from either report
EXPLORER = "results/explorer/index.html"

REPORT_INPUTS = {
    "truth_json": "data_synthetic/truth.json",
    "explorer_html": EXPLORER,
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


#: the real-data report's inputs (notebooks/report_data.py parameters)
DATA_REPORT_INPUTS = {
    "indentation_csv": DATA["indentation"],
    "friction_csv": DATA["friction"],
    "material_json": "results/fit/material.json",
    "per_load_csv": "results/fit/per_load.csv",
    "peclet_csv": "results/peclet.csv",
    "branch_csv": "results/model/branch.csv",
    "sliding_csv": "results/fit/sliding.csv",
    "sliding_comparison_csv": "results/fit/sliding_vs_indentation.csv",
    "bounds_csv": TABLES["incompressible_bounds_csv"],
    "warnings_csv": "results/report/warnings.csv",
    "explorer_html": EXPLORER,
}


def all_outputs(report=True):
    out = [
        "results/fit/per_load.csv",
        "results/fit/material.json",
        "results/peclet.csv",
        "results/model/branch.csv",
        "results/fit/sliding.csv",
        "results/fit/sliding_vs_indentation.csv",
    ]
    out += expand("results/model/fields_pe{pe}/{table}.csv", pe=FIELD_PE, table=["grid", "line", "profile"])
    # every file a notebook writes (a deleted figure is rebuilt, not only a deleted page)
    out += expand("results/notebooks/{name}.{ext}", name=NOTEBOOKS, ext=["html", "ipynb"])
    out += expand("results/figures/{name}.{ext}", name=NOTEBOOKS, ext=["png", "pdf", "axes.json"])
    out += list(TABLES.values())
    out.append(EXPLORER)
    if SYNTHETIC:  # the calibration studies and the paper's peaks read as v_c belong to the replication
        out.append("results/fit/sliding_paper.csv")
        out += ["results/replicates/coverage.csv", "results/replicates/all.csv"]
        out += ["results/sliding/coverage.csv", "results/sliding/replicates.csv"]
        if report and config["benchmarks"]["run"]:  # the report and its figures (rule all is read last)
            out += list(rules.render_report.output)
    elif report:  # the report on the user's data
        out += list(rules.render_data_report.output)
    if config["benchmarks"]["run"]:
        out += expand("results/benchmarks/{name}.csv", name=BENCHMARKS)
    return out


def where_the_answer_is(report_html, pages):
    """The run's last line (report.smk's onsuccess registers it to print at exit): the report's path."""
    if report_html.exists():
        print(f"poroslide: the report is {report_html}", file=sys.stderr)
    elif pages.is_dir():
        print(f"poroslide: no report in this run (benchmarks.run: false); the figures are in {pages}",
              file=sys.stderr)

