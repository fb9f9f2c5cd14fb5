"""The registry of the paper's claims: each claim is one function, registered with a stable id, the paper's
section, the statement and the paper's value; its row of the claims table is built here."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from .verdicts import NOT_CHECKABLE, Result, checked, minus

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
    #: what the run must have for the check to decide (`Run.lacks` names each: e.g. "pe_above_1")
    needs: tuple[str, ...] = ()

    def row(self, run) -> dict:
        """The claim's row of the table. Where the run lacks what the check needs (one of `needs`, or a
        product: the check returned None), the row says so (`NOT_CHECKABLE`, with the reason) instead of
        a verdict."""
        missing = [why for need in self.needs if (why := run.lacks(need))]
        result = None if missing else self.check(run)
        if result is None:
            why = ("; ".join(missing) or run.lacks("product:" + self.id)
                   or "this run lacks a product the check reads")
            result = Result("—", NOT_CHECKABLE, why,
                            "not evaluated (needs " + (", ".join(self.needs) or "a product")
                            + ": Run.lacks)")
        r = checked(result, self.id)
        return dict(id=self.id, section=self.section, claim=self.statement,
                    paper_value=minus(self.paper_value), computed_value=minus(r.computed), verdict=r.verdict,
                    why=minus(r.why), check=r.check)


#: Every claim by id, as registered (`claims.claims()` lists them in the table's order).
REGISTRY: dict[str, Claim] = {}


def claim(id: str, section: str, statement: str, paper_value: str, needs: tuple[str, ...] = ()):
    """Register the decorated function `f(run) -> Result | None` as the check of one claim; `needs`: what
    the run must have for it to decide (`Run.lacks`), else its row is `NOT_CHECKABLE` with the reason."""
    def register(check):
        if id in REGISTRY:
            raise ValueError(f"claims: the id {id!r} is registered twice")
        if not section or not statement:
            raise ValueError(f"claims: the claim {id!r} needs a section and a statement")
        REGISTRY[id] = Claim(id, section, statement, paper_value, check, tuple(needs))
        return check
    return register
