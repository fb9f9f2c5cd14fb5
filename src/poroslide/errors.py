"""The library's warning classes, and the rule for failures.

The rule, applied by every solver and fit of the library (as SciPy does):

- **Bad input** (wrong type, out of range, malformed data) raises at once:
  `TypeError` or `ValueError` (`DataError`, `ConfigError` in the pipeline),
  quoting the argument and what is allowed.
- **A computation that could not be carried out at all** raises an error of its
  own module (`ContactSolverError`, `FitError`, `FrictionClosureError`), with the
  reason.
- **A computation that ran but did not meet its target** returns its result with
  ``success=False``, a ``status`` code and a ``message`` from the result type's
  status table; nothing is raised. Callers check ``success``.
- **A result that met its target but is degraded** (accurate to less than asked,
  an estimate that rests on an extrapolation, a parameter that is barely
  identified) is returned with ``success=True`` and a `DegradedResultWarning`
  issued with ``stacklevel`` pointing at the caller.
"""

from __future__ import annotations


class PoroslideWarning(UserWarning):
    """Base class of the warnings issued by poroslide."""


class DegradedResultWarning(PoroslideWarning):
    """A result is returned and usable, but less reliable than asked for."""
