"""J, Ft/Fn and the lift at every documented rtol (1e-13 … 1e-2) and Pe ∈ (1, PE_MAX].

Coarse fits (rtol ≥ 1e-6, misfit up to 3e-7) leave noise near the end of the nodal line that
J's contour form drops (`dissipation._noise_flux`, scaled by the misfit); the sum dropped goes into
`err_J`. Every contact that reports success must give J, Ft/Fn and the lift without raising, and
each within its own error bound of two independent checks: the slice area rule
(`_abs_moment_slices`, n = 24, 60 samples) on the same unit solution (the quadrature), and the
contact at rtol = 1e-13 (the full value: |X − X_t| ≤ e·X + e_t·X_t, each bound against the exact
point). Every tolerance is an error bound of the library. The sweep over 60 Pe × 3 rtol is slow.
"""

import warnings
from functools import cache

import numpy as np
import pytest

import poroslide
from poroslide.contact.branch import PE_MAX, _asymptotic_at_w
from poroslide.contact.dissipation import abs_moment_slices
from poroslide.contact.lightning import Resolution
from poroslide.contact.unit import ContactSolverError, UnitSolution, solve_unit
from poroslide.errors import DegradedResultWarning
from poroslide.friction import friction_ratio, friction_ratio_at_peclet, friction_ratio_error, shear_term

TIGHT = 1e-13
#: 60 Pe from next to the disk to PE_MAX, and three in (1, 1 + 1e-6] (the expansion about the disk)
PE_GRID = [float(p) for p in np.geomspace(1 + 1e-5, PE_MAX, 60)] + [1 + 1e-7, 1 + 5e-7, 1 + 1e-6]
#: Factor of the perturbation that the checks must reject (the bound means something).
PERTURBATION = 3.0


@cache
def _contact(pe: float, rtol: float):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegradedResultWarning)
        return poroslide.contact_at_peclet(pe, rtol=rtol)


def _fields(r):
    """(J, J_error, Ft/Fn, its error, lift, lift_error, shear term); raises what they raise."""
    return (r.J, r.J_error, friction_ratio(r), friction_ratio_error(r), r.lift, r.lift_error, shear_term(r))


def _within(x, e, x_t, e_t):
    """|x − x_t| ≤ e·|x| + e_t·|x_t|: both within their relative bounds of one exact value."""
    return abs(x - x_t) <= e * abs(x) + e_t * abs(x_t)


def _check(pe: float, rtol: float) -> dict:
    """All the checks at one (Pe, rtol); returns which perturbation checks applied and failed."""
    r = _contact(pe, rtol)
    try:
        J, eJ, f, ef, lift, elift, s = _fields(r)
    except ContactSolverError as exc:
        # an honest failure is allowed only for a contact that did not succeed
        assert not r.success, f"Pe={pe!r} rtol={rtol:g}: success=True but {exc}"
        return {}
    assert np.isfinite([J, eJ, f, ef, lift, elift, s]).all() and min(eJ, ef, elift) >= 0
    assert f == float(np.sqrt(s))  # α = 0
    u = r.unit
    if isinstance(u, UnitSolution):
        # the quadrature on the same unit solution (the misfit is common to both rules)
        slices = abs_moment_slices(u, n=24, n_samples=60)
        assert abs(u.J - slices) <= u.err_J, (pe, rtol, u.J - slices, u.err_J)
        J_sl = r.vbar * r.abar**6 * slices
        assert abs(J - J_sl) <= eJ * J, (pe, rtol, J - J_sl, eJ * J)
    t = _contact(pe, TIGHT)
    Jt, eJt, ft, eft, lift_t, elift_t, _ = _fields(t)
    assert _within(J, eJ, Jt, eJt), (pe, rtol, J - Jt, eJ * J, eJt * Jt)
    assert _within(f, ef, ft, eft), (pe, rtol, f - ft, ef * f, eft * ft)
    assert _within(lift, elift, lift_t, elift_t), (pe, rtol, lift - lift_t, elift * lift, elift_t * lift_t)
    # where the reference is ten times tighter, a value off by PERTURBATION times its bound fails
    out = {}
    pairs = (("J", J, eJ, Jt, eJt), ("ratio", f, ef, ft, eft), ("lift", lift, elift, lift_t, elift_t))
    for name, x, e, xt, et in pairs:
        if e > 0 and et * abs(xt) <= 0.1 * e * abs(x):
            sign = 1.0 if x >= xt else -1.0
            out[name] = not _within(x * (1 + sign * PERTURBATION * e), e, xt, et)
    return out


# ---- fast: the points that raised before the drop threshold scaled with the misfit -------------

FAST = [(1000.0, 1e-6), (1000.0, 1e-2), (1.597, 1e-2), (1e8, 1e-2), (1e12, 1e-2), (3000.0, 1e-4),
        (1 + 1e-5, 1e-10), (1 + 5e-7, 1e-2)]


@pytest.mark.filterwarnings("ignore::poroslide.errors.DegradedResultWarning")
@pytest.mark.parametrize("pe,rtol", FAST)
def test_J_ratio_and_lift_within_their_bounds(pe, rtol):
    assert _contact(pe, rtol).success
    perturbed = _check(pe, rtol)
    assert all(perturbed.values()), perturbed
    if rtol >= 1e-6 and pe > 1 + 1e-6:  # the reference is far tighter there: the checks have teeth
        assert set(perturbed) == {"J", "ratio", "lift"}


def test_friction_ratio_at_peclet_1000_at_rtol_1e_6():
    """The case that raised: it returns Ft/Fn within its bound of the tight contact, quietly."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DegradedResultWarning)
        f = friction_ratio_at_peclet(1000.0, rtol=1e-6)
    r, t = _contact(1000.0, 1e-6), _contact(1000.0, TIGHT)
    assert f == friction_ratio(r)
    assert _within(f, friction_ratio_error(r), friction_ratio(t), friction_ratio_error(t))


def test_friction_ratio_at_peclet_says_when_the_contact_failed():
    """A number cannot carry a status: next to ζ∞ at rtol 1e-10 the contact does not succeed,
    and a warning says so with the ratio's error bound."""
    assert not _contact(1e9, 1e-10).success
    with pytest.warns(DegradedResultWarning, match="did not meet rtol"):
        f = friction_ratio_at_peclet(1e9, rtol=1e-10)
    assert f == friction_ratio(_contact(1e9, 1e-10))


@pytest.mark.parametrize("rtol", [1e-2, 1e-10])
def test_J_next_to_the_disk_within_err_J_of_the_expansion(rtol):
    """Next to the disk the misfit term of err_J vanishes with 1 − ζ; the rounding floor keeps
    J within err_J of the expansion π/12 + J_eps ε + J_eps2 ε² (its own bound added)."""
    for eps in np.geomspace(3e-13, 1e-8, 8):
        sol = solve_unit(1.0 - float(eps), Resolution.for_rtol(rtol))
        ref = _asymptotic_at_w(float(np.sqrt(1.0 - sol.zeta))).unit
        assert abs(sol.J - ref.J) <= sol.err_J + ref.err_J, (eps, sol.J - ref.J, sol.err_J, ref.err_J)
        assert abs(sol.J - abs_moment_slices(sol, n=24, n_samples=60)) <= sol.err_J


# ---- slow: 60 Pe × 3 rtol ------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.filterwarnings("ignore::poroslide.errors.DegradedResultWarning")
@pytest.mark.parametrize("rtol", [1e-2, 1e-6, 1e-10])
def test_J_ratio_and_lift_within_their_bounds_on_the_grid(rtol):
    applied = failed = 0
    for pe in PE_GRID:
        for rejected in _check(pe, rtol).values():
            applied += 1
            failed += not rejected
    assert failed == 0
    if rtol >= 1e-6:  # the reference is tighter than the bounds at most points
        assert applied >= len(PE_GRID)
