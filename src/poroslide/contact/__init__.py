"""Steady sliding contacts: the circular Pe ≤ 1 solution and the Pe > 1 branch.

Depends on numpy, scipy and threadpoolctl (one BLAS thread around the solves, see `_threads`);
the branch guide and ζ∞ ship as package data (`guide`, `branch_guide.json`).
"""

from ._threads import _get_controller
from .branch import PE_MAX, contact_at_peclet, contact_at_velocity, contact_at_zeta, trace_branch, zeta_limit
from .guide import load as _load_guide
from .lightning import Resolution
from .result import ContactResult
from .unit import ContactSolverError, solve_unit

_get_controller()  # find the BLAS/OpenMP pools now (~10 ms), not in the first solve
_load_guide()  # and read the shipped guide (~2 ms)

__all__ = [
    "PE_MAX",
    "ContactResult",
    "ContactSolverError",
    "trace_branch",
    "contact_at_zeta",
    "Resolution",
    "contact_at_peclet",
    "contact_at_velocity",
    "solve_unit",
    "zeta_limit",
]
