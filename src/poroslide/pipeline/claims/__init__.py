"""The paper's claims checked on a run: the registry, `Run` (the run's products) and the table builder."""

from __future__ import annotations

from importlib import import_module

import pandas as pd

from .registry import COLUMNS, REGISTRY, Claim, claim
from .run import Run
from .verdicts import EXTENSION, NOT_CHECKABLE, VERDICTS, Result

__all__ = ["COLUMNS", "EXTENSION", "NOT_CHECKABLE", "REGISTRY", "SECTIONS", "VERDICTS", "Claim", "Result",
           "Run", "claim", "claims", "claims_table"]

#: The modules of the paper's sections, in the table's order (within one, the order its claims are defined).
SECTIONS = ("experimental", "friction", "shape", "model", "discussion_contact", "discussion_friction",
            "appendix")
for _section in SECTIONS:
    import_module(f"{__name__}.{_section}")  # registers the section's claims


def claims() -> list[Claim]:
    """Every registered claim, in the table's order."""
    order = {f"{__name__}.{s}": k for k, s in enumerate(SECTIONS)}
    unknown = sorted({c.id for c in REGISTRY.values() if c.check.__module__ not in order})
    if unknown:
        raise ValueError(f"claims: {unknown} are defined outside the section modules {SECTIONS}")
    return sorted(REGISTRY.values(), key=lambda c: order[c.check.__module__])


def claims_table(run: Run) -> pd.DataFrame:
    """One row per claim (id, section, statement, paper's value, computed value, verdict, why, check), in
    the table's order; a claim the run's data cannot decide is marked `NOT_CHECKABLE`, with the reason."""
    rows = [c.row(run) for c in claims()]
    return pd.DataFrame(rows, columns=COLUMNS)

