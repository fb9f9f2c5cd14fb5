"""The paper's claims checked on a run: the registry, the table builder and `claims_from_files`."""

from __future__ import annotations

from importlib import import_module

import pandas as pd

from .registry import COLUMNS, REGISTRY, Claim, claim
from .run import Run
from .verdicts import EXTENSION, NOT_CHECKABLE, VERDICTS, Result

__all__ = ["COLUMNS", "EXTENSION", "NOT_CHECKABLE", "REGISTRY", "SECTIONS", "VERDICTS", "Claim", "Result",
           "Run", "claim", "claims", "claims_from_files", "claims_table"]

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
    the table's order; a claim whose check needs a product the run lacks gives no row."""
    rows = [row for c in claims() if (row := c.row(run)) is not None]
    return pd.DataFrame(rows, columns=COLUMNS)


def claims_from_files(*, truth, per_load, material, friction, peclet, branch, sliding_paper, guides, pe_law,
                      contact_bench=None) -> pd.DataFrame:
    """The claims table of the run whose products are at these paths (`Run.from_files`)."""
    return claims_table(Run.from_files(truth=truth, per_load=per_load, material=material, friction=friction,
                                       peclet=peclet, branch=branch, sliding_paper=sliding_paper,
                                       guides=guides, pe_law=pe_law, contact_bench=contact_bench))
