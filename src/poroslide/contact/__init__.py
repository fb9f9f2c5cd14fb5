"""Steady sliding contacts: the circular Pe ≤ 1 solution and the Pe > 1 branch."""

from .branch import ContactResult, branch, contact_at_peclet, contact_at_velocity, contact_at_zeta, zeta_limit
from .lightning import Resolution
from .unit import ContactSolverError, solve_unit

__all__ = [
    "ContactResult",
    "ContactSolverError",
    "branch",
    "contact_at_zeta",
    "Resolution",
    "contact_at_peclet",
    "contact_at_velocity",
    "solve_unit",
    "zeta_limit",
]
