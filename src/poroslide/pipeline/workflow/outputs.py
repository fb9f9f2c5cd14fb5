"""What a job needs to write its outputs and read the fit's set-up back, without pandas or numpy:
the atomic writer every output goes through (`atomic_path`), the leftovers of a killed job
(`partial_files`), and the checked read of a rule's JSON output (`read_result_json`, `read_material`).

The notebook runner imports only this (`poroslide.pipeline.workflow.notebook`), so that each notebook
job's own process does not load pandas and numpy that only its kernel uses.
`poroslide.pipeline.workflow.io`, the dataset readers, exports the same names.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path


class DataError(ValueError):
    """A dataset file (or a rule output read back) does not follow its schema."""


# its documented name, in tracebacks too (as numpy's set_module does): the dataset readers' module
# exports it, and defines the other errors of its files
DataError.__module__ = "poroslide.pipeline.workflow.io"


#: The set-up [m] in the fit's material.json: the sphere radius and the film thickness the fit used.
SETUP_KEYS = ("R_m", "e0_m")
#: What the fit writes in material.json and the rules after it read: the set-up and the joint fit.
FIT_MATERIAL_KEYS = SETUP_KEYS + ("E_tilde_Pa", "E_tilde_se_Pa", "kappa_m4_per_N_s", "kappa_se_m4_per_N_s")


def _rebuild(path, rule) -> str:
    return f"delete it and run snakemake again to rebuild it (rule {rule})"


def read_result_json(path, *, keys, rule) -> dict:
    """A JSON rule output with the numeric `keys` (finite); `DataError` naming the rule otherwise."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
        obj = json.loads(text)
    except FileNotFoundError:
        raise DataError(f"{path}: file not found (output of rule {rule})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataError(f"{path}: damaged output of rule {rule} (not valid JSON: "
                        f"{str(exc).splitlines()[0]}); {_rebuild(path, rule)}") from None
    if not isinstance(obj, dict):
        raise DataError(f"{path}: damaged output of rule {rule} (not a JSON object); {_rebuild(path, rule)}")
    for k in keys:
        if k not in obj:
            raise DataError(f"{path}: damaged or stale output of rule {rule} (no {k}); "
                            f"{_rebuild(path, rule)}")
        v = obj[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise DataError(f"{path}: damaged output of rule {rule} ({k} is {v!r}, not a finite number); "
                            f"{_rebuild(path, rule)}")
    return obj


def read_material(path) -> dict:
    """The fit's material.json, checked (`FIT_MATERIAL_KEYS`): the set-up R_m, e0_m and the joint fit
    (Ẽ, κ, their errors, diagnostics); `poroslide.material.Material.from_config` takes it as it is."""
    return read_result_json(path, keys=FIT_MATERIAL_KEYS, rule="fit_indentation")


def partial_files(*roots):
    """Temporary files that `atomic_path` left behind (a job killed with kill -9) under `roots`."""
    return sorted(f for r in roots if Path(r).is_dir() for f in Path(r).rglob(f".*{PARTIAL}*") if f.is_file())


#: Marker in the names of `atomic_path`'s temporary files (see `partial_files`).
PARTIAL = ".partial-"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path, suffix: str | None = None):
    """The one way outputs are written: yields a temporary path beside `path`, renamed onto
    `path` when the block succeeds and removed when it fails.

    The temporary file is hidden (``.<name>.partial-<random><suffix>``), in the same folder (so
    the rename is atomic) and gets the usual permissions (mkstemp alone makes 0600). A job
    killed before the rename leaves it behind; the workflow removes such files when it starts
    (`partial_files`).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}{PARTIAL}",
                                suffix=suffix or path.suffix or ".tmp")
    os.close(fd)
    tmp = Path(name)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
