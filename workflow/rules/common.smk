# Validation of the configuration (and, in real-data mode, of the input CSVs) before any
# job runs, and the paths every stage shares.
import os
import sys
from pathlib import Path

from poroslide.config import ConfigError, validate
from poroslide.io import DataError, read_friction, read_indentation

# small solves: threaded BLAS only adds contention (see README, Tests and benchmarks)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# jobs import this checkout's poroslide, installed or not (e.g. under --use-conda)
os.environ.update(PYTHONPATH=str(Path(workflow.basedir) / "src"))

try:
    validate(config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
except ConfigError as err:
    sys.exit(str(err))

SYNTHETIC = config["synthetic"]
if SYNTHETIC:
    DATA = {k: f"data_synthetic/{k}.csv" for k in ("indentation", "friction")}
else:
    DATA = {k: config["inputs"][k] for k in ("indentation", "friction")}
    try:
        _loads = set(read_indentation(DATA["indentation"])["load_mN"])
        _missing = sorted(set(read_friction(DATA["friction"])["load_mN"]) - _loads)
    except DataError as err:
        sys.exit(f"input error: {err}")
    if _missing:
        sys.exit(f"input error: {DATA['friction']}: load_mN={_missing[0]:g} has no indentation curve in {DATA['indentation']}")

FIELD_PE = [f"{pe:g}" for pe in config["model"]["field_pe"]]
BENCHMARKS = ["creep", "contact", "baselines", "fem"]


def all_outputs():
    out = [
        "results/fit/per_load.csv",
        "results/fit/material.json",
        "results/peclet.csv",
        "results/model/branch.csv",
    ]
    out += expand("results/model/fields_pe{pe}/{table}.csv", pe=FIELD_PE, table=["grid", "line", "profile"])
    if config["benchmarks"]["enabled"]:
        out += expand("results/benchmarks/{name}.csv", name=BENCHMARKS)
    return out
