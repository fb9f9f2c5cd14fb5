"""The registry of the paper's claims: each claim is one function, registered with a stable id, the paper's
section, the statement and the paper's value; its row of the claims table is built here."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .verdicts import Result, checked, minus

#: Columns of results/report/claims.csv.
COLUMNS = ["id", "section", "claim", "paper_value", "computed_value", "verdict", "why", "check"]


@dataclass(frozen=True)
class Claim:
    """One quantitative statement of the paper and the function that checks it on a run."""

    id: str
    section: str
    statement: str
    paper_value: str
    check: Callable[..., Result | None]

    def row(self, run) -> dict | None:
        """The claim's row of the table, or None when the run lacks what the check needs (it returned
        None)."""
        result = self.check(run)
        if result is None:
            return None
        r = checked(result, self.id)
        return dict(id=self.id, section=self.section, claim=self.statement,
                    paper_value=minus(self.paper_value), computed_value=minus(r.computed), verdict=r.verdict,
                    why=minus(r.why), check=r.check)


#: Every claim by id, as registered (`claims.claims()` lists them in the table's order).
REGISTRY: dict[str, Claim] = {}


def claim(id: str, section: str, statement: str, paper_value: str):
    """Register the decorated function `f(run) -> Result | None` as the check of one claim."""
    def register(check):
        if id in REGISTRY:
            raise ValueError(f"claims: the id {id!r} is registered twice")
        if not section or not statement:
            raise ValueError(f"claims: the claim {id!r} needs a section and a statement")
        REGISTRY[id] = Claim(id, section, statement, paper_value, check)
        return check
    return register
