"""The report of a real-data run (``synthetic: false``): what was given, what was fitted, how well the
model describes the data, and what these data cannot decide. Nothing here reads a truth.

`input_files` describes the user's files (names, rows, loads, SHA-256); `run_warnings` gathers every
warning of the run (the input checks, re-run here, and the Python warnings in the jobs' logs);
`indentation_residuals` and `friction_residuals` compare the data with the fitted model;
`undecided` lists, in words computed from the data, what the run cannot tell.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from ...indentation import contact_radius, static_scales
from ..workflow import io
from ..workflow.io import sha256

#: The columns of the user's files and their units (data_synthetic/README.md).
UNITS = {kind: {c: io.UNITS[c] for c in columns}
         for kind, columns in (("indentation", io.INDENTATION_COLUMNS), ("friction", io.FRICTION_COLUMNS))}
#: A Python warning as the jobs' logs print it: "<file>:<line>: <Category>Warning: <message>".
_WARNING = re.compile(r"^(?P<where>\S+?):(?P<line>\d+): (?P<category>\w*Warning): (?P<message>.*)$")
#: Log lines of the tools, not of the analysis (the notebook kernel's transport notice).
_TOOL_NOISE = ("[IPKernelApp]",)


def value_with_se(x: float, se: float, unit: str = "", scale: float = 1.0) -> str:
    """"x ± se unit" of `figures.tables.with_se` (the SE to 2 significant digits, never "± 0.00"), in the
    unit that `scale` converts to."""
    from ..figures.tables import with_se

    return with_se(x * scale, se * scale) + (f" {unit}" if unit else "")


def input_files(indentation_path, friction_path) -> pd.DataFrame:
    """One row per input file: kind, file name as given, rows, loads [mN], columns with units, SHA-256."""
    rows = []
    for kind, path, reader in (("indentation", indentation_path, io.read_indentation),
                               ("friction", friction_path, io.read_friction)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", io.DataWarning)  # gathered by run_warnings
            df = reader(path)
        rows.append(dict(kind=kind, file=str(path), rows=len(df),
                         loads_mN=", ".join(f"{x:g}" for x in sorted(set(df.load_mN))),
                         columns=", ".join(f"{c} [{u}]" for c, u in UNITS[kind].items()),
                         sha256=sha256(path)))
    return pd.DataFrame(rows)


def input_warnings(indentation_path, friction_path, *, R: float, e0: float,
                   plausible: bool = True) -> list[dict]:
    """The warnings of the input checks (the same `read_inputs` the workflow runs before any job;
    `plausible`: the config's check_plausibility)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        io.read_inputs(indentation_path, friction_path, R=R, e0=e0, plausible=plausible)
    return [dict(source="input files", category=type(w.message).__name__, message=str(w.message))
            for w in caught]


def log_warnings(log_dir) -> list[dict]:
    """The Python warnings printed in the jobs' logs under `log_dir`, once each (per source and message)."""
    seen, out = set(), []
    for log in sorted(Path(log_dir).rglob("*.log")):
        for line in log.read_text(errors="replace").splitlines():
            m = _WARNING.match(line.strip())
            if not m or any(n in line for n in _TOOL_NOISE):
                continue
            key = (log.stem, m["category"], m["message"])
            if key not in seen:
                seen.add(key)
                out.append(dict(source=f"job {log.relative_to(log_dir).with_suffix('')}",
                                category=m["category"],
                                message=m["message"]))
    return out


def run_warnings(indentation_path, friction_path, log_dir, *, R: float, e0: float,
                 plausible: bool = True) -> pd.DataFrame:
    """Every warning of the run: the input checks' and the jobs' (columns source, category, message)."""
    rows = (input_warnings(indentation_path, friction_path, R=R, e0=e0, plausible=plausible)
            + log_warnings(log_dir))
    return pd.DataFrame(rows, columns=["source", "category", "message"])


def indentation_residuals(indentation: pd.DataFrame, material: dict) -> pd.DataFrame:
    """a(t) of the data against the joint fit's model (one Ẽ, κ; each load's offset t0): columns load_mN,
    t_s, a_um, model_um, residual_um."""
    t0 = {float(p["load_mN"]): float(p.get("t0_s", 0.0)) for p in material["per_load"]}
    out = []
    for load, g in indentation.groupby("load_mN"):
        sc = static_scales(material["R_m"], material["e0_m"], material["E_tilde_Pa"],
                           material["kappa_m4_per_N_s"], load * 1e-3)
        model = 1e6 * np.asarray(contact_radius(g.t_s.to_numpy(float), sc, t0.get(float(load), 0.0)))
        out.append(g.assign(model_um=model, residual_um=g.a_um.to_numpy(float) - model))
    return pd.concat(out, ignore_index=True)[["load_mN", "t_s", "a_um", "model_um", "residual_um"]]


def friction_residuals(peclet: pd.DataFrame, branch: pd.DataFrame) -> pd.DataFrame:
    """Each friction datum against the model at its Pe (the computed branch, interpolated in log Pe):
    a/a0, ζ and Ft/Fn, their model values and the relative residuals; NaN beyond the branch's Pe range."""
    b = branch[branch.success.astype(bool)].sort_values("pe")
    x, lo, hi = np.log(peclet.Pe.to_numpy(float)), np.log(b.pe.min()), np.log(b.pe.max())
    inside = (x >= lo) & (x <= hi)

    def model(column, log=False):
        y = np.log(b[column]) if log else b[column]
        v = np.interp(x, np.log(b.pe), y)
        return np.where(inside, np.exp(v) if log else v, np.nan)

    out = peclet[["load_mN", "v_mm_s", "Pe", "a_over_a0", "zeta", "Ft_over_Fn"]].copy()
    out["model_a_over_a0"], out["model_zeta"] = model("abar"), model("zeta")
    out["model_Ft_over_Fn"] = model("Ft_over_Fn", log=True)
    for c in ("a_over_a0", "zeta", "Ft_over_Fn"):
        out[f"{c}_rel_residual"] = out[c] / out[f"model_{c}"] - 1
    return out


def undecided(peclet: pd.DataFrame, sliding: pd.DataFrame, per_load: pd.DataFrame,
              bounds: pd.DataFrame | None = None) -> list[str]:
    """What these data cannot decide, each as a sentence computed from them (empty when they decide all
    that the analysis asks)."""
    pe, loads = peclet.Pe.to_numpy(float), sorted(set(peclet.load_mN))
    out = []
    n_above, n_below = int(np.sum(pe > 1)), int(np.sum(pe < 1))
    span = f"the friction data span Pe {pe.min():.3g}–{pe.max():.3g}"
    if n_above == 0:
        out.append(f"The contact above Pe = 1 (shrinking, asymmetric, ζ < 1) and the friction peak: {span}, "
                   f"every datum below Pe = 1; faster sliding would test them.")
    elif n_above < 3:
        out.append(f"The shape of the contact above Pe = 1 rests on {n_above} datum(s) ({span}).")
    if n_below < 3:
        out.append(f"The Pe < 1 friction law Ft/Fn ∝ Pe^½: {n_below} datum(s) below Pe = 1 ({span}).")
    if len(loads) < 2:
        out.append(f"Whether τ and v_c scale with the load as one material predicts: one load "
                   f"({loads[0]:g} mN) in the friction data.")
    joint = sliding[sliding.fit == "joint"]
    if n_above == 0 and len(joint) and bool(joint.success.iloc[0]):
        out.append("κ from sliding: the sliding fit returned a v_c although no datum lies above Pe = 1 by "
                   "the indentation fit; with the contact at its static shape it rests on small deviations "
                   "of the measured a, b from the disk, not on the shrinking contact.")
    elif len(joint) == 0 or not bool(joint.success.iloc[0]):
        why = "" if len(joint) == 0 else f" ({joint.message.iloc[0]})"
        out.append(f"κ from sliding (v_c from the contact shape): not identified on these data{why}.")
    bad = per_load[~per_load.success.astype(bool)]
    for _, r in bad.iterrows():
        out.append(f"τ at {r.load_mN:g} mN: the indentation fit did not converge ({r.message}).")
    if bounds is not None and "valid" in bounds and not bounds.valid.astype(bool).all():
        bad_loads = ", ".join(f"{x:g}" for x in bounds[~bounds.valid.astype(bool)].load_mN)
        out.append(f"The incompressible-layer bound on a/a0 at {bad_loads} mN: outside its range of validity "
                   f"on this set-up (not drawn).")
    return out
