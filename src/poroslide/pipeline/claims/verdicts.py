"""The verdicts of the claims table and the helpers that turn a claim's check into its verdict and reason.

A claim's function returns a `Result` (what this project computes, the verdict, why, and the check that
decided it); the helpers below build the common kinds: `judged` (reproduced when a condition holds),
`misprint_unless`, `graded` (reproduced, partly, differs), `extension`, `identity` (alternative forms
that must agree to rounding) and `recovered` (an input of the synthetic data found again by a fit).
`about` and `within` are the tolerances of the paper's '≈' and '±'. `fmt` is the one number formatter.
"""

from __future__ import annotations

import re
from typing import NamedTuple

import numpy as np

#: The verdicts, each with its definition (shown above the claims table in the report).
VERDICTS = {
    "input recovered": "a parameter the synthetic data were drawn from, found again by this project's fit "
    "(within 3 standard errors): a check of the analysis, not of the paper's value",
    "reproduced": "this project's model or arithmetic gives the paper's value or behaviour, within the "
    "paper's stated uncertainty (or, for 'about'/'≈', within 10 %)",
    "partly reproduced": "part of the statement holds (e.g. a trend or a scaling) and part does not "
    "(e.g. the values); 'why' says which",
    "differs": "this project's computation contradicts the statement, or the paper contradicts itself; "
    "'why' gives the numbers",
    "misprint": "the paper's formula, value or unit is wrong as printed; the corrected form is reproduced "
    "(src/poroslide/ERRATA.md)",
    "depends on this project's extension": "the check rests on this project's friction law above Pe = 1 "
    "(MODEL §4; default closure α ≡ 0), which the paper does not give; "
    "'why' says what the extension finds",
    "not checkable on these data": "this run's data do not define a number the check needs (e.g. fewer "
    "points in a regime than the fit has parameters): no verdict; a run with more velocities decides it",
}
EXTENSION = "depends on this project's extension"
NOT_CHECKABLE = "not checkable on these data"
#: Relative tolerance of the paper's 'about', '≈', '∼' statements.
ABOUT = 0.1
#: Largest |z| of a recovered input.
Z_RECOVERED = 3.0
#: Largest |a/a0 − 1| (and 1 − ζ) of a contact that counts as the static disk.
DISK_TOL = 0.01
#: Largest relative difference of two forms of one identity that counts as rounding.
IDENTITY_TOL = 1e-12
_NAN = re.compile(r"\bnan\b", re.IGNORECASE)


class Result(NamedTuple):
    """What a claim's check found: the computed value, the verdict (a key of `VERDICTS`), why, and how."""

    computed: str
    verdict: str
    why: str
    check: str


def fmt(values, unit: str = "", digits: int | None = 3) -> str:
    """Numbers joined by ', ' with `digits` significant digits (None: the shortest form, as `:g`), then
    the unit."""
    spec = "g" if digits is None else f".{digits}g"
    return ", ".join(f"{v:{spec}}" for v in np.atleast_1d(values)) + (f" {unit}" if unit else "")


def minus(text: str) -> str:
    """Unicode minus signs before the numbers of a text (not in exponents like 1e-18, nor in words)."""
    return re.sub(r"(?<![\w.])-(?=\.?\d)", "−", text)


def about(x, target, tol: float = ABOUT) -> bool:
    """Every x within the relative tolerance of the paper's 'about' of `target`."""
    return bool(np.all(np.abs(np.asarray(x, float) / target - 1) <= tol))


def within(x, target, tol: float) -> bool:
    """Every x within the absolute tolerance `tol` of `target`."""
    return bool(np.all(np.abs(np.asarray(x, float) - np.asarray(target, float)) <= tol))


def judged(ok: bool, computed: str, whys, check: str, *, yes: str = "reproduced",
           no: str = "differs") -> Result:
    """Verdict `yes` when the check holds, else `no`; `whys` = (reason if it holds, if not), or one reason."""
    why = whys if isinstance(whys, str) else whys[0] if ok else whys[1]
    return Result(computed, yes if ok else no, why, check)


def misprint_unless(ok: bool, computed: str, whys, check: str) -> Result:
    """Reproduced when the printed form holds, else a misprint (the corrected form being the computed one)."""
    return judged(ok, computed, whys, check, no="misprint")


def graded(full: bool, part: bool) -> str:
    """Reproduced when all of a statement holds, partly reproduced when a part does, else differs."""
    return "reproduced" if full else "partly reproduced" if part else "differs"


def extension(computed: str, why: str, check: str) -> Result:
    """A check that rests on this project's friction law above Pe = 1."""
    return Result(computed, EXTENSION, why, check)


def identity(gap: float, where: str, whys, check: str) -> Result:
    """Formulas that must agree (the paper's alternative forms): reproduced when their largest relative
    difference `gap` is rounding (`IDENTITY_TOL`)."""
    return judged(gap < IDENTITY_TOL, f"largest relative difference {gap:.1e} at {where}", whys, check)


def recovered(computed: str, name: str, z: float, check: str) -> Result:
    """A parameter the synthetic data were drawn from: input recovered when the fit's z = (fit − truth)/SE
    is within `Z_RECOVERED`."""
    whys = (f"the joint fit finds the {name} the data were drawn from (z = {z:+.1f})",
            f"the joint fit misses the truth (z = {z:+.1f})")
    return judged(abs(z) <= Z_RECOVERED, computed, whys, check, yes="input recovered")


def checked(result: Result, claim_id: str) -> Result:
    """The result with a verdict of the vocabulary, or no verdict (`NOT_CHECKABLE`) where a number the check
    compares is undefined on the run's data (a 'nan' in the computed value): any verdict drawn from it
    would be the accident of a NaN comparison."""
    if result.verdict not in VERDICTS:
        raise ValueError(f"claims: verdict {result.verdict!r} of the claim {claim_id!r} is not one of "
                         f"{list(VERDICTS)}")
    if _NAN.search(result.computed) and result.verdict != "misprint":
        return result._replace(verdict=NOT_CHECKABLE,
                               why="a number this check needs is undefined on this run's data (nan above)")
    return result
