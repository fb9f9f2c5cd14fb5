"""The steady sliding contact for every Pe > 0: circular for Pe ≤ 1, the
asymmetric free-boundary solution of MODEL §3 for 1 < Pe ≤ `PE_MAX`.

The unknown ζ is found by a one-dimensional root find of ln Pe (or ln v̄) in
q = ln(w/(w∞ − w)), w = √(1 − ζ) (`guide`): every real q is a point of the
branch, so the iteration can neither leave it nor underflow. The root find is
Newton's method from the shipped branch guide (start polished to ~1e-13 in q): one
unit solve up to Pe ≈ 3e3 at the default rtol, usually two above; a bisection in q,
bounded in steps, takes over if Newton does not settle. Below Pe − 1 = `PE_ASYMPTOTIC`
the expansion about the disk, Pe = 1 + 2w + c w² + c' w³, ā = 1 − 2w²(1 + 2w)/(3π),
J and the lift to their O(ε²) terms, is used directly (`_asymptotic_at_w`; checked
against direct solves in the tests).

Error estimates (`ContactResult.errors`) are first-order bounds: the boundary
misfit η of the lightning fit bounds the error of P everywhere (maximum
principle) and so of V, IP, J; the root find's distance to the target,
|F|/slope with F = ln(Pe/target) measured at the returned point, is carried to
every field through the slopes of the branch, computed (not extrapolated) in
the guide. They bound the distance of each returned field to the exact branch
point at the target.

The library limits BLAS threads to one around its solves (`_threads`): the
dense problems are small, and threaded BLAS only adds overhead. This makes the
contact package depend on numpy, scipy and threadpoolctl.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import DegradedResultWarning
from . import domain
from . import guide as _guide_mod
from ._args import check_integer, check_real
from ._threads import single_threaded
from .lightning import Resolution
from .result import ContactResult, _disk_result, _errors, _J_error_without_quadrature
from .unit import (
    OFF_AXIS_GRID,
    ContactSolverError,
    ExpansionSolution,
    branch_values,
    off_axis_minimum,
    solve_unit,
)
from .unit import relative_errors as _unit_errors

#: Below this Pe − 1 (or v̄ − 1) the expansion about the disk is used.
PE_ASYMPTOTIC = 1e-6
#: Largest Pe (and v̄) accepted. The branch goes on (ζ → ζ∞, Pe ~ 2e5 (0.01/(ζ − ζ∞))³),
#: but there min P ~ Pe^(−2/3) approaches the misfit of the solver: at 1e12 the error
#: bound is ~1e-6; beyond it the guide ends.
PE_MAX = 1e12
#: Default relative tolerance.
RTOL = 1e-10
#: Finest resolution tried before giving up.
MAX_RESOLUTION = Resolution(48, 48)
#: Newton steps per resolution, then bisection steps, before giving up.
MAX_NEWTON, MAX_BISECT = 8, 80
#: Safety factor on the slopes of the branch in the error bounds.
SLOPE_SAFETY = 1.1
#: Safety factor on the first term left out of the expansion about the disk (`_asymptotic_at_w`).
EXPANSION_SAFETY = 4.0

def _asymptotic_at_w(w: float, value: float | None = None, which: int = 0) -> ContactResult:
    """The expansion about the disk at w = √(1 − ζ) (`guide.expansion_coefficients`):

        Pe − 1 = 2w + c_pe w² + c_pe3 w³,  v̄ − 1 = 2w + c_v w² + c_v3 w³,
        ā = 1 − 2ε/(3π) − 4εw/(3π),  IP = (4/3)ε + IP_eps2 ε²,  J_unit = π/12 + J_eps ε + J_eps2 ε².

    The error of each field is bounded by EXPANSION_SAFETY times the first term left out (w⁴, ε²
    and ε³ with coefficients measured ≤ 11, 1.3 and 1.1 along w ∈ [1e-4, 3e-2]), and by rounding.
    With `value`, Pe (which=0) or v̄ (which=1) is kept exactly.
    """
    g = _guide_mod.load()
    eps = w * w
    rnd = 2 * np.finfo(float).eps
    abar = 1.0 - 2.0 * eps * (1.0 + 2.0 * w) / (3.0 * np.pi)
    pe = 1.0 + 2.0 * w + g.c_pe * eps + g.c_pe3 * eps * w
    vbar = 1.0 + 2.0 * w + g.c_v * eps + g.c_v3 * eps * w
    if value is not None:  # keep the requested value exactly
        pe, vbar = (value, value * abar) if which == 0 else (value / abar, value)
    err = EXPANSION_SAFETY * 11.0 * eps * eps + rnd
    e_a = EXPANSION_SAFETY * 1.0 * eps * eps + rnd
    V = pe * abar**2
    IP = (4.0 / 3.0) * eps + g.IP_eps2 * eps * eps
    J = np.pi / 12.0 + g.J_eps * eps + g.J_eps2 * eps * eps
    unit = ExpansionSolution(zeta=1.0 - eps, V=V, IP=IP, I0=domain.integral_network(1.0 - eps), J=J,
                             err_V=V * (err + 2 * e_a), err_IP=EXPANSION_SAFETY * 1.3 * eps**3 + rnd * IP,
                             err_J=EXPANSION_SAFETY * 1.1 * eps**3 + rnd)
    errs = _errors(pe=err, vbar=err, abar=e_a, zeta=err, V=err + 2 * e_a)
    return ContactResult(
        pe, vbar, abar, 1.0 - eps, V, 0, max(errs.values()), 0.0, 0, unit, method="expansion", errors=errs
    )


def _w_from_value(value: float, which: int) -> float:
    """w where the expansion's Pe (which=0) or v̄ (which=1) equals `value` (fixed point, ≤ 4 steps)."""
    g = _guide_mod.load()
    c2, c3 = (g.c_pe, g.c_pe3) if which == 0 else (g.c_v, g.c_v3)
    t = value - 1.0
    w = 0.5 * t
    for _ in range(4):
        w = 0.5 * (t - c2 * w * w - c3 * w**3)
    return w


def _asymptotic_result(pe: float) -> ContactResult:
    return _asymptotic_at_w(_w_from_value(pe, 0), pe, 0)


def _assemble(sol, q: float, dq: float, nfev: int, nit: int, rtol: float, converged: bool = True,
              target: float | None = None, which: int = 0) -> ContactResult:
    """The result at one unit solution at q.

    Without `target` (contact_at_zeta, trace_branch): the fields of the solve and their
    errors against the exact point at this ζ. With the `target` Pe (which=0) or v̄
    (which=1) of a root find: that field is the target itself, V and the other follow
    from ā by V = Pe ā², v̄ = Pe ā (as for the exact point), and the errors are against
    the exact point at the target, where dq bounds |q − q*| (the solve's own value
    missed the target by `miss`, included in dq).
    """
    abar, pe, vbar = branch_values(sol)
    V = sol.V
    if target is not None:
        pe, vbar = (target, target * abar) if which == 0 else (target / abar, target)
        V = vbar * abar
    eV, da, dpe, dv = _unit_errors(sol)
    g = _guide_mod.load()
    s_a = g.dlna(q)
    s_z = 2 * (1.0 - sol.zeta) * float(_guide_mod.dlnw_dq(q)) / sol.zeta
    k = SLOPE_SAFETY * dq
    if target is None:
        errs = _errors(pe=dpe, vbar=dv, abar=da, zeta=0.0, V=eV)
    else:
        e_a = da + abs(s_a) * k
        rnd = 2 * np.finfo(float).eps
        e_pe, e_v = (rnd, e_a + rnd) if which == 0 else (e_a + rnd, rnd)
        errs = _errors(pe=e_pe, vbar=e_v, abar=e_a, zeta=s_z * k, V=(2 if which == 0 else 1) * e_a + rnd)
    error = max(errs.values())
    om, _ = off_axis_minimum(sol, OFF_AXIS_GRID)
    if om < sol.V * (1 - 1e-9):
        status = 2  # the minimiser is off the axis
    elif error > rtol:
        status = 1 if converged else 3  # the bound exceeds rtol at the finest resolution / iteration limit
    else:
        status = 0
    return ContactResult(pe=pe, vbar=vbar, abar=abar, zeta=sol.zeta, V=V, status=status,
                         error=float(error), residual=sol.residual, nfev=nfev, unit=sol,
                         nit=nit, errors=errs, _dq=float(k) if target is not None else 0.0, _q=float(q),
                         _which=which)


class _Branch:
    """Unit solves along the branch at one resolution, indexed by q (with a cache)."""

    def __init__(self, resolution: Resolution, which: int, target: float):
        self.resolution, self.which, self.target = resolution, which, target
        self.guide = g = _guide_mod.load()
        self.w_inf = g.w_inf
        self.cache: dict[float, object] = {}
        self.nfev = 0

    def solve(self, q: float):
        if q not in self.cache:
            w = float(_guide_mod.q_to_w(q, self.w_inf))
            self.nfev += 1
            try:
                self.cache[q] = solve_unit(1.0 - w * w, self.resolution)
            except ContactSolverError as exc:
                self.cache[q] = exc
        return self.cache[q]

    def F(self, q: float) -> tuple[float, float]:
        """(ln(value(q)/target), its error bound: the solve's, and the representation of ζ).

        ζ is a double: next to the disk the target's exact ζ lies between two of them, and the
        value moves by |d ln value/dζ|·spacing(ζ)/2 ≈ 2⁻⁵³/w between neighbours (2e-10 at
        Pe − 1 = 1e-6), a floor no root find can go below.
        """
        sol = self.solve(q)
        if isinstance(sol, Exception):
            raise sol
        _, pe, vbar = branch_values(sol)
        _, _, dpe, dv = _unit_errors(sol)
        value, err = (pe, dpe) if self.which == 0 else (vbar, dv)
        dzeta_dq = 2.0 * (1.0 - sol.zeta) * float(_guide_mod.dlnw_dq(q))  # −dζ/dq
        # (0 only where e^−q underflows, far past PE_MAX, where a bisection may probe)
        representation = (0.5 * float(np.spacing(sol.zeta)) * self.guide.slope(q, self.which) / dzeta_dq
                          if dzeta_dq > 0 else 0.0)
        return float(np.log(value / self.target)), err + representation


def _solve_on_branch(target: float, which: int, rtol: float) -> ContactResult:
    """Root find q so that Pe (which=0) or v̄ (which=1) equals target; see the module notes."""
    g = _guide_mod.load()
    q = g.start(target, which)
    resolution = Resolution.for_rtol(rtol)
    nfev = nit = 0
    while True:
        br = _Branch(resolution, which, target)
        try:
            q, dq, converged, its = _newton(br, q, g, rtol)
        except ContactSolverError:
            # a coarse fit next to ζ∞ (v̄ ~ 1e12 at rtol 1e-2) can leave P ≥ 0 on the whole trailing
            # axis around the target: no branch to bracket at this resolution, so refine
            if resolution.degree >= MAX_RESOLUTION.degree:
                raise
            nfev += br.nfev
            resolution = resolution.refined()
            continue
        nfev, nit = nfev + br.nfev, nit + its
        result = _assemble(br.solve(q), q, dq, nfev, nit, rtol, converged, target=target, which=which)
        if max(result.error, _J_error_without_quadrature(result)) <= rtol:
            return result
        if resolution.degree >= MAX_RESOLUTION.degree:
            if result.error <= rtol:  # the fields meet rtol, J does not: degraded, not failed
                warnings.warn(f"contact at {'Pe' if which == 0 else 'vbar'}={target!r}: the error bound of J "
                              f"({_J_error_without_quadrature(result):.1e}) exceeds rtol={rtol:g}",
                              DegradedResultWarning, stacklevel=4)
            return result
        resolution = resolution.refined()


def _q_tolerance(g, q: float, rtol: float) -> float:
    """|Δq| that moves ā, ζ and J (at the target) by at most rtol/10 (relative), from the
    branch's slopes."""
    w2 = float(_guide_mod.q_to_w(q, g.w_inf)) ** 2
    s_a = g.dlna(q)
    s_J = g.dlnJ(q) - g.slope(q, 0)  # d ln J/dq at fixed Pe (J = Pe ā⁷ J_unit)
    sens = max(abs(s_a), 2 * w2 * float(_guide_mod.dlnw_dq(q)) / (1 - w2), abs(s_J), 1e-300)
    return 0.1 * rtol / (SLOPE_SAFETY * sens)


def _newton(br: _Branch, q: float, g, rtol: float):
    """Newton in q from the guide; bisection if it does not settle. Returns (q, dq, converged, nit)."""
    tol = _q_tolerance(g, q, rtol)
    nit = 0
    best = None

    def probe(x):
        """F and the guide's slope at x, the bound dq on |x − q*|, and whether x meets the tolerance;
        keeps the point of smallest dq seen."""
        nonlocal best
        F, eF = br.F(x)
        s = g.slope(x, br.which)
        dq = (abs(F) + eF) / s
        if best is None or dq < best[1]:
            best = (x, dq)
        return F, s, dq, abs(F) / s <= tol or abs(F) <= eF

    for nit in range(1, MAX_NEWTON + 1):
        try:
            F, s, dq, done = probe(q)
        except ContactSolverError:
            break
        if done:
            return q, dq, True, nit
        q = q - F / s
    # bisection in q: F is increasing in q on the branch
    lo, hi = _bisect_bracket(br, best[0] if best else q)
    for k in range(MAX_BISECT):
        mid = 0.5 * (lo + hi)
        try:
            F, s, dq, done = probe(mid)
        except ContactSolverError:
            hi = mid
            continue
        if done:
            return mid, dq, True, nit + k + 1
        if hi - lo <= 4 * np.finfo(float).eps * max(1.0, abs(mid)):
            break
        lo, hi = (mid, hi) if F < 0 else (lo, mid)
    if best is None:
        raise ContactSolverError(f"no unit solution found near the target {br.target!r}")
    q, dq = best
    return q, dq, False, nit + k + 1


def _bisect_bracket(br: _Branch, q: float, step: float = 0.5, max_steps: int = 60):
    """[lo, hi] in q with F(lo) < 0 < F(hi) (a solve that fails counts as F > 0)."""
    def F(qq):
        try:
            return br.F(qq)[0]
        except ContactSolverError:
            return np.inf

    lo, hi = q - step, q + step
    for _ in range(max_steps):
        if F(lo) < 0:
            break
        lo -= step
        step *= 2
    else:
        raise ContactSolverError(f"could not bracket the target {br.target!r} on the branch")
    step = 0.5
    for _ in range(max_steps):
        if F(hi) > 0:
            break
        hi += step
        step *= 2
    else:
        raise ContactSolverError(f"could not bracket the target {br.target!r} on the branch")
    return lo, hi


def zeta_limit() -> float:
    """ζ∞ = 0.391530144779 (12 digits): where min P on the trailing axis reaches 0 at the rear
    apex (∂P/∂x = 0 there) and Pe → ∞. Solved from that condition at development time
    (`guide.zeta_inf_by_condition`; converged to 1e-15 between resolutions 40, 48, 56) and
    shipped with the package.

    Returns
    -------
    float
        ζ∞, the asymmetry b/a the branch tends to as Pe → ∞: every contact of the branch has
        ζ∞ < ζ ≤ 1.

    See Also
    --------
    contact_at_zeta : the contact at a given ζ in (ζ∞, 1].

    Examples
    --------
    >>> round(zeta_limit(), 12)
    0.391530144779
    """
    return _guide_mod.load().zeta_inf


@single_threaded
def contact_at_zeta(zeta, *, rtol: float = RTOL) -> ContactResult:
    """The contact on the branch with asymmetry ζ ∈ (ζ∞, 1]: one unit solve, no root find.

    The fastest way along the branch: ζ is the branch's own parameter, so the result is the
    exact branch point at this ζ, and its Pe, v̄ and ā follow.

    Parameters
    ----------
    zeta : float
        The asymmetry ζ = b/a, in (ζ∞, 1] (`zeta_limit`); ζ = 1 is the circular contact at
        Pe = 1.
    rtol : float
        Target relative error of every field, in [1e-13, 1e-2]; the resolution is refined
        until the error bound meets it or the finest one has been tried.

    Returns
    -------
    ContactResult
        `errors` bound the relative error of every field (ζ is exact); ``nit`` is 0. For
        1 − ζ below (PE_ASYMPTOTIC/2)², the expansion about the disk is used (method
        "expansion").

    Raises
    ------
    TypeError
        If `zeta` or `rtol` is not a real number.
    ValueError
        If `zeta` is not in (0, 1], or `rtol` is out of range.
    ContactSolverError
        For 0 < ζ ≤ ζ∞: no sliding contact has that asymmetry.

    See Also
    --------
    contact_at_peclet : the contact at a given Pe (a root find in ζ).
    trace_branch : many points along the branch.

    Examples
    --------
    >>> r = contact_at_zeta(0.6)
    >>> r.success, r.errors["zeta"], round(r.pe, 4), round(r.vbar, 4), round(r.abar, 4)
    (True, 0.0, 28.9914, 20.4877, 0.7067)
    """
    zeta = check_real("zeta", zeta)
    if not 0.0 < zeta <= 1.0:
        raise ValueError(f"zeta must be in (0, 1], got {zeta!r}")
    rtol = _check_rtol(rtol)
    if zeta == 1.0:
        return _disk_result(1.0)
    w = float(np.sqrt(1.0 - zeta))
    if w < 0.5 * PE_ASYMPTOTIC:
        return _asymptotic_at_w(w)
    g = _guide_mod.load()
    if zeta <= g.zeta_inf:
        raise ContactSolverError(
            f"zeta={zeta!r} is at or below zeta_inf={g.zeta_inf!r}: no sliding contact exists"
        )
    return _at_zeta(zeta, float(np.log(w / (g.w_inf - w))), rtol)


def _at_zeta(zeta: float, q: float, rtol: float) -> ContactResult:
    """The exact branch point at ζ (its q given): unit solves from `Resolution.for_rtol`, refined
    until the error bound meets rtol or the finest resolution has been tried."""
    resolution, nfev = Resolution.for_rtol(rtol), 0
    while True:
        nfev += 1
        result = _assemble(solve_unit(zeta, resolution), q, 0.0, nfev, 0, rtol)
        if result.error <= rtol or resolution.degree >= MAX_RESOLUTION.degree:
            return result
        resolution = resolution.refined()


@single_threaded
def trace_branch(pe_max: float = 1e3, n: int = 200, *, rtol: float = RTOL) -> list[ContactResult]:
    """`n` contacts along the branch from Pe = 1 to `pe_max` (≤ PE_MAX), one unit solve each.

    The points are parametrized by q (so by ζ), placed by the shipped guide at Pe
    values evenly spaced in log Pe: each is an exact point of the branch with its
    own error estimate, and its Pe is within ~1e-8 of the target (use
    `contact_at_peclet` for exact Pe values). The branch is monotone in q, so the
    points are monotone in Pe, ζ and ā.

    Parameters
    ----------
    pe_max : float, optional
        Péclet number of the last point, in (1, PE_MAX] (default 1e3).
    n : int, optional
        Number of points, ≥ 2 (default 200).
    rtol : float
        Target relative error of every field of each point, in [1e-13, 1e-2].

    Returns
    -------
    list of ContactResult
        `n` results in increasing Pe, the first the circular contact at Pe = 1 (ζ = ā = 1);
        check each one's ``success``.

    Raises
    ------
    TypeError
        If `pe_max` or `rtol` is not a real number, or `n` not an integer.
    ValueError
        If `pe_max` is not in (1, PE_MAX], `n` < 2, or `rtol` is out of range.

    See Also
    --------
    contact_at_peclet : one point at an exact Pe.
    contact_at_zeta : one point at a given ζ.
    poroslide.branch_interp.branch : the branch as an interpolant in v̄ (~1 µs per point).

    Examples
    --------
    >>> points = trace_branch(100.0, 5)
    >>> [round(r.pe, 4) for r in points]
    [1.0, 3.1623, 10.0, 31.6228, 100.0]
    >>> [round(r.zeta, 4) for r in points]
    [1.0, 0.8559, 0.6985, 0.5936, 0.5258]
    """
    pe_max = _check_pe("pe_max", pe_max)
    n = check_integer("n", n, minimum=2)
    if pe_max <= 1:
        raise ValueError(f"pe_max must be > 1, got {pe_max!r}")
    g = _guide_mod.load()
    targets = np.geomspace(1.0, pe_max, n)[1:]
    out = [_disk_result(1.0)]
    for t in targets:
        if t - 1.0 < PE_ASYMPTOTIC:
            out.append(_asymptotic_result(float(t)))
            continue
        q = g.start(float(t), 0)
        w = float(_guide_mod.q_to_w(q, g.w_inf))
        out.append(_at_zeta(1.0 - w * w, q, rtol))
    return out


@single_threaded
def contact_at_peclet(pe, *, rtol: float = RTOL) -> ContactResult:
    """The steady sliding contact at Péclet number `pe` = τv/a.

    Parameters
    ----------
    pe : float
        Péclet number, a real number in (0, PE_MAX].
    rtol : float
        Target relative error of every field, in [1e-13, 1e-2].

    Returns
    -------
    ContactResult
        Circular (ζ = 1, ā = 1) for pe ≤ 1. `success` is False, with a status
        and message, when the estimated error exceeds `rtol` at the finest
        resolution (ζ so close to ζ∞ that min P is of the order of the misfit:
        measured on 61 Pe per range: from Pe ≈ 6e6 at rtol 1e-10, every point above
        1.2e7; from Pe ≈ 3e9 at rtol 1e-8, every point above 7.1e9; none up to PE_MAX at
        rtol 1e-6).

    Raises
    ------
    TypeError
        If pe or rtol is not a real number (bool, str, None, complex, arrays).
    ValueError
        If pe is not finite, ≤ 0, or > PE_MAX, or rtol is out of range.
    ContactSolverError
        If no unit solution can be found near the target (not expected in range).

    See Also
    --------
    contact_at_velocity : the same at a normalized velocity v̄ = v/v_c.
    contact_at_zeta : the contact at a given asymmetry, without a root find.
    poroslide.friction.friction_ratio_at_peclet : the friction of the contact.
    poroslide.api.predict_sliding : contacts and friction in SI units, over many velocities.

    Examples
    --------
    >>> r = contact_at_peclet(50.0)
    >>> round(r.zeta, 2), r.success
    (0.56, True)
    """
    pe = _check_pe("pe", pe)
    rtol = _check_rtol(rtol)
    if pe <= 1.0:
        return _disk_result(pe)
    if pe - 1.0 < PE_ASYMPTOTIC:
        return _asymptotic_result(pe)
    return _solve_on_branch(pe, 0, rtol)


@single_threaded
def contact_at_velocity(vbar, *, rtol: float = RTOL) -> ContactResult:
    """The steady sliding contact at normalized velocity v̄ = v/v_c, in (0, PE_MAX].

    Same result and conventions as `contact_at_peclet`; for v̄ ≤ 1 the
    contact is circular and Pe = v̄. This is the variable of an experiment: v_c = 4Ẽκ/a0 is
    fixed by the gel and the load, while Pe = v̄/ā depends on the contact itself.

    Parameters
    ----------
    vbar : float
        v̄ = v/v_c, a real number in (0, PE_MAX].
    rtol : float
        Target relative error of every field, in [1e-13, 1e-2].

    Returns
    -------
    ContactResult
        Circular (ζ = 1, ā = 1, Pe = v̄) for v̄ ≤ 1; above, the branch point with this v̄
        (kept exactly) and the error bounds of the other fields. `success` is False, with a
        status and message, when the estimated error exceeds `rtol` at the finest resolution
        (as in `contact_at_peclet`).

    Raises
    ------
    TypeError
        If vbar or rtol is not a real number (bool, str, None, complex, arrays).
    ValueError
        If vbar is not finite, ≤ 0, or > PE_MAX, or rtol is out of range.
    ContactSolverError
        If no unit solution can be found near the target (not expected in range).

    See Also
    --------
    contact_at_peclet : the same at a Péclet number.
    poroslide.friction.friction_ratio : the friction coefficient of the contact.
    poroslide.api.predict_sliding : contacts and friction in SI units, over many velocities.

    Examples
    --------
    >>> r = contact_at_velocity(10.0)
    >>> r.success, round(r.pe, 4), round(r.abar, 4), round(r.zeta, 4)
    (True, 12.5369, 0.7976, 0.6741)
    >>> contact_at_velocity(0.5).method  # below v_c: the static disk
    'disk'
    """
    vbar = _check_pe("vbar", vbar)
    rtol = _check_rtol(rtol)
    if vbar <= 1.0:
        return _disk_result(vbar)
    if vbar - 1.0 < PE_ASYMPTOTIC:
        return _asymptotic_at_w(_w_from_value(vbar, 1), vbar, 1)
    return _solve_on_branch(vbar, 1, rtol)


def _check_pe(name: str, value) -> float:
    x = check_real(name, value)
    if not (np.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be finite and > 0, got {x!r}")
    if x > PE_MAX:
        raise ValueError(
            f"{name} must be <= PE_MAX = {PE_MAX:g}, got {x!r}: the branch goes on (zeta -> zeta_inf) "
            "but there min P is of the order of the solver's misfit"
        )
    return x


def _check_rtol(rtol) -> float:
    rtol = check_real("rtol", rtol)
    if not 1e-13 <= rtol <= 1e-2:
        raise ValueError(f"rtol must be in [1e-13, 1e-2], got {rtol!r}")
    return rtol
