"""Permeability from sliding: v_c, a0, Ẽ and κ fitted to steady sliding data (MODEL §6).

Model, per load Fn, at sliding velocity v: the contact radii across and along
the sliding direction are

    a = a0 ā(v̄),   b = a0 ā(v̄) ζ(v̄),   v̄ = v/v_c,   v_c = 4Ẽκ/a0,

with ā and ζ the geometry of the steady branch (MODEL §2–3; no friction law
involved), evaluated through the Chebyshev interpolant of `branch_interp`
(error ≤ 1e-10). Residuals are taken in a and b, the measured quantities: weighted by
each radius's own standard error when the data give them (`a_se`, `b_se`: e.g. from
`scenes.measure`, image by image), else with one common variance fitted to the
residuals. Friction is optional (`friction=`):

- ``"none"`` (default): geometry only;
- ``"circular"``: also ln Ft = ln(Fn (√2/3) √v̄) (paper, Pe ≤ 1) at the
  points with v ≤ v_c; the selection is iterated to a fixed point;
- ``"extension"``: also ln Ft = ln(Fn √(S(v̄) − α(ζ))) at every point: this
  project's friction extension above Pe = 1 (MODEL §4), not the paper's.

Each residual group (geometry, friction) has its own variance, estimated from
its residuals (feasible weighted least squares, iterated), except the geometry
group when the radii's standard errors are given: their variances are then
known, and `chi2_ab` (the group's reduced χ²) checks them. Standard errors are
the linearized ones, (JᵀWJ)⁻¹ with W = 1/s²; derived quantities use the
delta method in logarithms. Per load, Ẽ = 4 R e0 Fn/(π a0⁴) and
κ = v_c a0/(4Ẽ); `fit_sliding_joint` fits ln Ẽ and ln κ shared by all loads.

Below v_c the contact is the static disk: a point at v ≤ v_c carries no
information on v_c through its shape. When no point lies above the fitted v_c
and friction is not used, the data cannot identify v_c: `IdentificationError`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _checks
from ._lsq import levenberg_marquardt
from .branch_interp import VBAR_MAX, branch
from .errors import DegradedResultWarning
from .fitting import FitError
from .friction import Closure, FrictionClosureError, alpha_zero
from .indentation import material_constants
from .material import Material
from .results import Result, describe, from_least_squares

#: least_squares tolerances (relative changes of cost, step and gradient).
FTOL = XTOL = GTOL = 1e-14
MAX_NFEV = 2000
#: Friction modes: name → label.
FRICTION = {
    "none": "geometry only (a, b)",
    "circular": "geometry + paper's Pe <= 1 friction Ft/Fn = (sqrt2/3) sqrt(Pe), points at v <= v_c",
    "extension": "geometry + this project's friction extension above Pe = 1 (MODEL §4), not the paper's",
}
#: Fewest points per load.
MIN_POINTS = 3
#: Outer iterations (group variances, friction point selection).
MAX_OUTER = 12
#: Points of the starting grid in ln v_c.
N_GRID = 240
_LN_F0 = float(np.log(np.sqrt(2.0) / 3.0))



#: Δrss/σ² (one parameter, 3σ) that the contact shape must gain over the static disk to identify v_c.
IDENTIFY_CHI2 = 9.0


class IdentificationError(FitError):
    """The data cannot identify v_c (e.g. every point at v ≤ v_c and friction not used)."""


@dataclass(frozen=True, eq=False)
class SlidingFit(Result):  # made by fit_sliding, fields under Attributes: numpydoc ignore=PR01
    """Fit of one load's sliding data; SI units; `*_se` are standard errors.

    Made by `fit_sliding` (and, per load, by `poroslide.api.fit_sliding`); read-only, and
    readable as a mapping (``fit["kappa"]``, ``fit.to_dict()``).

    Attributes
    ----------
    Fn : float
        The load [N].
    v_c, v_c_se : float
        The critical velocity v_c = 4Ẽκ/a0 [m/s] and its standard error.
    a0, a0_se : float
        The static contact radius [m] and its standard error (0 when a0 was given).
    a0_fixed : bool
        True when a0 was given (``a0=``), not fitted.
    corr_vc_a0 : float
        The correlation of the estimates of v_c and a0 (0 when a0 was given).
    tau : float
        The poroelastic time τ = a0/v_c = a0²/(4κẼ) [s].
    E_tilde, E_tilde_se : float
        The oedometric modulus Ẽ = 4 R e0 Fn/(π a0⁴) [Pa] and its standard error.
    kappa, kappa_se : float
        κ = permeability/viscosity = v_c a0/(4Ẽ) [m⁴/(N s)] and its standard error.
    friction : str
        The friction mode of the fit: ``"none"``, ``"circular"`` or ``"extension"``.
    n_points : int
        Points of the data.
    n_above : int
        Points at v > v_c: those whose contact shape carries v_c.
    n_friction : int
        Friction points used (0 with ``friction="none"``).
    vbar_max : float
        The largest v/v_c of the data.
    rms_ab : float
        Root-mean-square residual of the radii a and b [m].
    rms_lnFt : float
        Root-mean-square residual of ln Ft (NaN without friction points).
    chi2_ab : float
        The radii's reduced χ² against their given standard errors (about 1 when those are
        right); 1 by construction when their variance is fitted.
    radius_se : bool
        True when the radii's standard errors were given (``a_se``, ``b_se``) and weight the fit.
    dof : int
        Degrees of freedom: residuals minus fitted parameters.
    status : int
        0 on success; otherwise why the fit is not usable: the table
        `poroslide.results.STATUS` ``["SlidingFit"]`` (1 evaluation limit, 2 the friction point
        selection or the group variances did not settle, 3 not identified).
    success : bool
        ``status == 0``.
    message : str
        The status's sentence.
    nfev, nit : int
        Residual and Jacobian evaluations of Levenberg–Marquardt, over the outer iterations.
    cov : numpy.ndarray
        The 4×4 covariance matrix of the quantities in `cov_names`, in their SI units, by the
        delta method from the fitted log-parameters; a0's rows and columns are zero when a0
        was given.
    cov_names : tuple of str
        ``("v_c", "a0", "E_tilde", "kappa")``: the rows and columns of `cov`.

    See Also
    --------
    fit_sliding : makes it.
    SlidingJointFit : Ẽ and κ shared by several loads.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.api import Material, predict_sliding
    >>> v = np.geomspace(1e-6, 1e-3, 12)
    >>> p = predict_sliding(Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17), 0.1, v)
    >>> fit = fit_sliding(v, p["a_m"], p["b_m"], R=10e-3, e0=5e-6, Fn=0.1)
    >>> fit.success, round(fit.v_c * 1e6, 4), fit.n_above, fit.n_points, fit.cov_names
    (True, 11.9786, 8, 12, ('v_c', 'a0', 'E_tilde', 'kappa'))
    """

    kind = "SlidingFit"

    Fn: float
    v_c: float
    v_c_se: float
    a0: float
    a0_se: float
    a0_fixed: bool
    corr_vc_a0: float
    tau: float
    E_tilde: float
    E_tilde_se: float
    kappa: float
    kappa_se: float
    friction: str
    n_points: int
    n_above: int
    n_friction: int
    vbar_max: float
    rms_ab: float
    rms_lnFt: float
    chi2_ab: float
    radius_se: bool
    dof: int
    status: int
    nfev: int
    nit: int
    cov: np.ndarray = field(default_factory=lambda: np.empty((0, 0)), repr=False)
    cov_names: tuple[str, ...] = ()
    _message: str = ""


@dataclass(frozen=True, eq=False)
class SlidingJointFit(Result):  # made by fit_sliding_joint, fields under Attributes: numpydoc ignore=PR01
    """Ẽ and κ shared by all loads, fitted to their sliding data; per-load a0, v_c derived.

    Made by `fit_sliding_joint` and `poroslide.api.fit_sliding`; read-only, and readable as a
    mapping (``fit["kappa"]``, ``fit.to_dict()``). The per-load arrays follow the order of
    `Fn` (the data's order; ascending loads from a CSV file).

    Attributes
    ----------
    E_tilde, E_tilde_se : float
        The oedometric modulus Ẽ [Pa] shared by the loads, and its standard error.
    kappa, kappa_se : float
        κ = permeability/viscosity [m⁴/(N s)] shared by the loads, and its standard error.
    corr_E_kappa : float
        The correlation of the estimates of Ẽ and κ.
    Fn : numpy.ndarray
        The loads [N].
    a0, a0_se : numpy.ndarray
        Per load, a0 = (4 R e0 Fn/(π Ẽ))^¼ [m] and its standard error.
    v_c, v_c_se : numpy.ndarray
        Per load, v_c = 4Ẽκ/a0 [m/s] and its standard error.
    n_above : numpy.ndarray of int
        Per load, the points at v > v_c.
    n_friction : int
        Friction points used, over all loads.
    friction : str
        The friction mode of the fit: ``"none"``, ``"circular"`` or ``"extension"``.
    vbar_max : float
        The largest v/v_c of the data, over all loads.
    rms_ab, rms_lnFt, chi2_ab : float
        As in `SlidingFit`, over all loads: residual RMS of the radii [m] and of ln Ft, and
        the radii's reduced χ².
    radius_se : bool
        True when the radii's standard errors were given and weight the fit.
    dof : int
        Degrees of freedom: residuals minus fitted parameters.
    status : int
        0 on success; otherwise why the fit is not usable: the table
        `poroslide.results.STATUS` ``["SlidingJointFit"]`` (that of `SlidingFit`).
    success : bool
        ``status == 0``.
    message : str
        The status's sentence.
    nfev, nit : int
        Residual and Jacobian evaluations of Levenberg–Marquardt.
    cov : numpy.ndarray
        The 2×2 covariance matrix of (Ẽ, κ) in SI units (Pa², Pa·m⁴/(N s), (m⁴/(N s))²).
    cov_names : tuple of str
        ``("E_tilde", "kappa")``: the rows and columns of `cov`.
    per_load : tuple of SlidingFit
        Each load's own fit when the fit came through `poroslide.api.fit_sliding` (the loads
        whose data identify v_c on their own), else empty.
    R, e0 : float
        The set-up the fit was given: sphere radius and film thickness [m].
    material : poroslide.material.Material
        The set-up (R, e0) with the joint Ẽ and κ.

    See Also
    --------
    fit_sliding_joint, poroslide.api.fit_sliding : make it.
    SlidingFit : the fit of one load.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.api import Material, predict_sliding
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> v = np.geomspace(1e-6, 1e-3, 12)
    >>> rows = []
    >>> for F in (0.03, 0.12):
    ...     p = predict_sliding(gel, F, v)
    ...     rows.append((F, v, p["a_m"], p["b_m"]))
    >>> fit = fit_sliding_joint(rows, R=10e-3, e0=5e-6)
    >>> fit.success, round(fit.kappa * 1e17, 4), [round(float(x) * 1e6, 3) for x in fit.v_c]
    (True, 2.0, [16.186, 11.445])
    >>> fit.n_above.tolist(), fit.cov_names
    ([7, 8], ('E_tilde', 'kappa'))
    """

    kind = "SlidingJointFit"

    E_tilde: float
    E_tilde_se: float
    kappa: float
    kappa_se: float
    corr_E_kappa: float
    Fn: np.ndarray
    a0: np.ndarray
    a0_se: np.ndarray
    v_c: np.ndarray
    v_c_se: np.ndarray
    n_above: np.ndarray
    n_friction: int
    friction: str
    vbar_max: float
    rms_ab: float
    rms_lnFt: float
    chi2_ab: float
    radius_se: bool
    dof: int
    status: int
    nfev: int
    nit: int
    cov: np.ndarray = field(default_factory=lambda: np.empty((0, 0)), repr=False)
    cov_names: tuple[str, ...] = ()
    per_load: tuple[SlidingFit, ...] = ()
    R: float = float("nan")
    e0: float = float("nan")
    _message: str = ""

    @property
    def material(self) -> Material:
        """The fitted material: the set-up (R, e0) with the joint Ẽ and κ."""
        return Material(self.R, self.e0, self.E_tilde, self.kappa)


@dataclass(frozen=True)
class _Load:
    Fn: float
    v: np.ndarray
    a: np.ndarray
    b: np.ndarray
    lnFt: np.ndarray | None
    sig: np.ndarray | None = None  # standard errors of (a, b), concatenated; None: one fitted variance
    rho: np.ndarray | None = None  # correlation of the errors of a and b at each point (with sig)

    def whiten(self, r, J):
        """Residuals (a then b) and their Jacobian in units of the given errors, decorrelated: a/σa,
        then (b/σb − ρ a/σa)/√(1 − ρ²)."""
        n = len(self.v)
        ua, ub = r[:n] / self.sig[:n], r[n:] / self.sig[n:]
        Ja, Jb = J[:n] / self.sig[:n, None], J[n:] / self.sig[n:, None]
        c = np.sqrt(1 - self.rho**2)
        return (np.concatenate([ua, (ub - self.rho * ua) / c]),
                np.concatenate([Ja, (Jb - self.rho[:, None] * Ja) / c[:, None]]))

    def unwhiten(self, u):
        """The raw residuals (a then b) of whitened ones."""
        n = len(self.v)
        ua = u[:n]
        ub = u[n:] * np.sqrt(1 - self.rho**2) + self.rho * ua
        return np.concatenate([ua * self.sig[:n], ub * self.sig[n:]])


#: |ρ| of the a-b error correlation is capped at this (a disk's b and a rest on the same ring edge).
MAX_AB_CORR = 0.999


def _check_load(name, Fn, v, a, b, Ft, friction, a_se=None, b_se=None, ab_corr=None) -> _Load:
    Fn = _checks.positive_scalar(f"{name} Fn", Fn)
    v = _checks.positive(f"{name} v", v, ndim=1)
    a = _checks.positive(f"{name} a", a, ndim=1)
    b = _checks.positive(f"{name} b", b, ndim=1)
    _checks.same_shape(v=v, a=a, b=b)
    if len(v) < MIN_POINTS:
        raise ValueError(f"{name} needs at least {MIN_POINTS} points, got {len(v)}")
    if (a_se is None) != (b_se is None):
        raise ValueError(f"{name}: give both a_se and b_se (the radii's standard errors), or neither")
    sig = None
    if a_se is not None:
        a_se = _checks.positive(f"{name} a_se", a_se, ndim=1)
        b_se = _checks.positive(f"{name} b_se", b_se, ndim=1)
        _checks.same_shape(v=v, a_se=a_se, b_se=b_se)
        sig = np.concatenate([a_se, b_se])
        rho = np.zeros(len(v)) if ab_corr is None else _checks.real_array(f"{name} ab_corr", ab_corr, ndim=1)
        _checks.same_shape(v=v, ab_corr=rho)
        if (np.abs(rho) > 1).any():
            raise ValueError(f"{name} ab_corr must lie in [-1, 1], got {float(rho[np.abs(rho) > 1][0])!r}")
        rho = np.clip(rho, -MAX_AB_CORR, MAX_AB_CORR)
    elif ab_corr is not None:
        raise ValueError(f"{name}: ab_corr needs a_se and b_se")
    else:
        rho = None
    lnFt = None
    if friction != "none":
        if Ft is None:
            raise ValueError(f"{name} Ft is required with friction={friction!r}")
        Ft = _checks.positive(f"{name} Ft", Ft, ndim=1)
        _checks.same_shape(v=v, Ft=Ft)
        lnFt = np.log(Ft)
    return _Load(Fn, v, a, b, lnFt, sig, rho)


def _check_mode(friction, alpha):
    if friction not in FRICTION:
        raise ValueError(f"friction must be one of {', '.join(map(repr, FRICTION))}, got {friction!r}")
    if not callable(alpha):
        raise TypeError(f"alpha must be a callable alpha(zeta), got {alpha!r}")


def _alpha(alpha, zeta):
    """α(ζ) and dα/dζ (central difference) elementwise."""
    h = 1e-7
    f = np.vectorize(lambda z: float(alpha(float(z))), otypes=[float])
    return f(zeta), (f(np.minimum(zeta + h, 1.0)) - f(zeta - h)) / (np.minimum(zeta + h, 1.0) - (zeta - h))


def _groups(load: _Load, ln_vc, ln_a0, friction, alpha, select):
    """Residuals and d/d(ln v_c, ln a0) of the geometry group and the friction group."""
    vbar = load.v / np.exp(ln_vc)
    br = branch()(vbar)
    a0 = np.exp(ln_a0)
    A, B = a0 * br.abar, a0 * br.abar * br.zeta
    r_geo = np.concatenate([A - load.a, B - load.b])
    J_geo = np.stack(
        [
            np.concatenate([-a0 * br.dabar_du, -a0 * (br.dabar_du * br.zeta + br.abar * br.dzeta_du)]),
            np.concatenate([A, B]),
        ],
        axis=1,
    )
    if friction == "none":
        return r_geo, J_geo, np.zeros(0), np.zeros((0, 2)), br
    lnF0 = np.log(load.Fn)
    if friction == "circular":
        # the circular law's selection of points at v <= v_c; friction data are checked to be given
        assert select is not None and load.lnFt is not None
        k = select
        r_F = lnF0 + _LN_F0 + 0.5 * np.log(vbar[k]) - load.lnFt[k]
        J_F = np.stack([np.full(k.sum(), -0.5), np.zeros(k.sum())], axis=1)
    else:
        al, dal = _alpha(alpha, br.zeta)
        q = br.shear - al
        if (q <= 0).any():
            i = int(np.flatnonzero(q <= 0)[0])
            raise FrictionClosureError(
                f"alpha(zeta)={al[i]:.6g} exceeds the shear term {br.shear[i]:.6g} at "
                f"v/v_c={vbar[i]:.6g}: sigma_f^2 would be negative; choose a smaller closure"
            )
        r_F = lnF0 + 0.5 * np.log(q) - load.lnFt
        J_F = np.stack([-0.5 * (br.dshear_du - dal * br.dzeta_du) / q, np.zeros(len(q))], axis=1)
    return r_geo, J_geo, r_F, J_F, br


def _lm(fun_jac, p0):
    return levenberg_marquardt(fun_jac, p0, ftol=FTOL, xtol=XTOL, gtol=GTOL, max_nfev=MAX_NFEV)


class _Problem:
    """Loads, a map from the parameters p to per-load (ln v_c, ln a0) and its derivative,
    and the weighted least-squares solve with group variances and friction selection."""

    def __init__(self, loads, mapping, friction, alpha):
        self.loads, self.mapping, self.friction, self.alpha = loads, mapping, friction, alpha
        given = [ld.sig is not None for ld in loads]
        if any(given) and not all(given):
            raise ValueError("give the radii's standard errors (a_se, b_se) for every load or for none")
        #: the geometry group's residuals are in units of the radii's standard errors (variance 1)
        self.known = all(given)

    def select(self, p):
        lv = [self.mapping(p, k)[0] for k in range(len(self.loads))]
        return [ld.v <= np.exp(lnv) for ld, lnv in zip(self.loads, lv, strict=True)]

    def evaluate(self, p, select):
        """Concatenated (r_geo, J_geo, r_F, J_F) in the parameters p."""
        out = [[], [], [], []]
        for k, ld in enumerate(self.loads):
            lv, la, dlv, dla = self.mapping(p, k)
            r_g, J_g, r_F, J_F, _ = _groups(
                ld, lv, la, self.friction, self.alpha, select[k] if select else None
            )
            if self.known:
                r_g, J_g = ld.whiten(r_g, J_g)
            out[0].append(r_g)
            out[1].append(np.outer(J_g[:, 0], dlv) + np.outer(J_g[:, 1], dla))
            out[2].append(r_F)
            out[3].append(np.outer(J_F[:, 0], dlv) + np.outer(J_F[:, 1], dla))
        return [np.concatenate(x) for x in out]

    def solve(self, p0):
        p, n_par = np.asarray(p0, float), len(p0)
        nfev = nit = 0
        sel = self.select(p) if self.friction == "circular" else None
        s_g = 1.0 if self.known else max(float(np.median(np.concatenate([ld.a for ld in self.loads]))) * 1e-2,
                                         1e-300)
        s_F = 0.05
        settled = False
        for _ in range(MAX_OUTER):
            # this iteration's selection and group scales, bound now (the closure is used within it)
            def fun_jac(q, sel=sel, s_g=s_g, s_F=s_F):
                r_g, J_g, r_F, J_F = self.evaluate(q, sel)
                return np.concatenate([r_g / s_g, r_F / s_F]), np.concatenate([J_g / s_g, J_F / s_F])

            res, nj = _lm(fun_jac, p)
            p, nfev, nit = res.x, nfev + int(res.nfev), nit + nj
            r_g, J_g, r_F, J_F = self.evaluate(p, sel)
            n_g, n_F = len(r_g), len(r_F)
            n = n_g + n_F
            dof = n - n_par
            # group variances: RSS over the group's share of the degrees of freedom
            new_g = np.sqrt(float(r_g @ r_g) / max(n_g - n_par * n_g / n, 1e-12)) if dof > 0 else s_g
            new_F = np.sqrt(float(r_F @ r_F) / max(n_F - n_par * n_F / n, 1e-12)) if n_F and dof > 0 else s_F
            new_g, new_F = (1.0 if self.known else max(new_g, 1e-300)), max(new_F, 1e-300)
            new_sel = self.select(p) if self.friction == "circular" else None
            same_sel = sel is None or all(np.array_equal(x, y) for x, y in zip(sel, new_sel, strict=True))
            stable = abs(new_g / s_g - 1) < 1e-3 and (n_F == 0 or abs(new_F / s_F - 1) < 1e-3)
            s_g, s_F, sel = new_g, new_F, new_sel
            if same_sel and (stable or n_F == 0):
                settled = True
                if n_F == 0:  # one group: its variance scales out, one more solve is not needed
                    break
                if stable:
                    break
        r_g, J_g, r_F, J_F = self.evaluate(p, sel)
        J = np.concatenate([J_g / s_g, J_F / s_F])
        dof = len(r_g) + len(r_F) - n_par
        try:
            cov = np.linalg.inv(J.T @ J) if dof > 0 else np.full((n_par, n_par), np.nan)
        except np.linalg.LinAlgError:
            cov = np.full((n_par, n_par), np.nan)
        # SciPy's codes stay here: 1–4 converged → 0, 0 evaluation limit → 1; not settled → 2
        status, reason = from_least_squares(max(int(res.status), 0)) if settled else (2, "")
        if self.known:
            cut = np.cumsum([2 * len(ld.v) for ld in self.loads])[:-1]
            parts = zip(self.loads, np.split(r_g, cut), strict=True)
            raw = np.concatenate([ld.unwhiten(u) for ld, u in parts])
        else:
            raw = r_g
        # the geometry group's reduced χ²: against the given SEs, or 1 by construction with a fitted variance
        n_g = len(r_g)
        chi2_ab = float(r_g @ r_g) / max(n_g - n_par * n_g / max(len(r_g) + len(r_F), 1), 1e-12) / s_g**2
        return dict(
            p=p,
            cov=cov,
            dof=dof,
            status=status,
            reason=reason,
            nfev=nfev,
            nit=nit,
            chi2_ab=chi2_ab,
            radius_se=self.known,
            rms_ab=float(np.sqrt(np.mean(raw**2))),
            rms_lnFt=float(np.sqrt(np.mean(r_F**2))) if len(r_F) else float("nan"),
            n_friction=len(r_F),
        )


def _grid_start(load: _Load, a0, friction):
    """ln v_c (and ln a0) minimizing the geometry residual on a grid in ln v_c, a0 profiled.

    Raises IdentificationError when the minimum sits where every point is at v ≤ v_c
    (the residual is flat there) and friction is not used."""
    vmax, vmin = float(load.v.max()), float(load.v.min())
    lv = np.linspace(np.log(vmin / VBAR_MAX), np.log(vmax) + 0.5, N_GRID)
    br = branch()(load.v[None, :] / np.exp(lv)[:, None])
    A, B = br.abar, br.abar * br.zeta
    n = len(load.v)
    wa, wb = (np.ones(n), np.ones(n)) if load.sig is None else (load.sig[:n] ** -2, load.sig[n:] ** -2)
    if a0 is None:
        a0s = (np.sum(wa * load.a * A + wb * load.b * B, axis=1) / np.sum(wa * A * A + wb * B * B, axis=1))
    else:
        a0s = np.full(len(lv), a0)
    rss = np.sum(wa * (a0s[:, None] * A - load.a) ** 2 + wb * (a0s[:, None] * B - load.b) ** 2, axis=1)
    k = int(np.argmin(rss))
    # the disk (v_c above every point, the grid's last node) against the best fit: an F-type test with
    # the residual variance of the best fit; below IDENTIFY_CHI2 the shape change is noise
    dof = max(2 * len(load.v) - (1 if a0 is not None else 2), 1)
    significant = (rss[-1] - rss[k]) > IDENTIFY_CHI2 * rss[k] / dof
    flat = np.exp(lv[k]) >= vmax or np.ptp(rss) <= 1e-14 * rss.max() or not significant
    if flat:
        if friction == "none":
            raise IdentificationError(
                f"Fn={load.Fn:.6g} N: the contact shape does not identify v_c: the best fit puts every point "
                f"at v <= v_c (max v = {vmax:.6g} m/s), or improves on the static disk by less than the "
                "noise "
                f"(Δrss/σ² ≤ {IDENTIFY_CHI2:g}); add faster velocities or use friction='circular'"
            )
        # friction carries v_c: Ft/Fn = (√2/3) √(v/v_c) at v ≤ v_c
        lnvc = float(np.mean(np.log(load.v) + 2 * (np.log(load.Fn) + _LN_F0 - load.lnFt)))
        a0g = float(np.median(load.a)) if a0 is None else a0
        return lnvc, float(np.log(a0g))
    return float(lv[k]), float(np.log(a0s[k]))


def _warn_degraded(vbar_max, n_above, rel_se, friction, where, stacklevel=3):
    import warnings

    if vbar_max > VBAR_MAX:
        warnings.warn(
            f"{where}: v/v_c reaches {vbar_max:.3g} > {VBAR_MAX:g}: the branch is extrapolated there",
            DegradedResultWarning,
            stacklevel=stacklevel,
        )
    if friction == "none" and np.min(n_above) == 1:
        warnings.warn(
            f"{where}: v_c rests on a single point above v_c", DegradedResultWarning, stacklevel=stacklevel
        )
    if not rel_se <= 0.5:
        warnings.warn(f"{where}: v_c is barely identified (relative standard error {rel_se:.3g})",
                      DegradedResultWarning, stacklevel=stacklevel)


def _check_setup(friction, alpha, R, e0):
    """The friction mode and closure checked; R and e0 as checked positive floats."""
    _check_mode(friction, alpha)
    return _checks.positive_scalar("R", R), _checks.positive_scalar("e0", e0)


def _solver_summary(out):
    """The fields of a fit result that report the weighted least-squares solve `out`."""
    return dict(
        rms_ab=out["rms_ab"],
        rms_lnFt=out["rms_lnFt"],
        chi2_ab=out["chi2_ab"],
        radius_se=out["radius_se"],
        dof=out["dof"],
        status=out["status"],
        nfev=out["nfev"],
        nit=out["nit"],
        _message=describe("SlidingFit", out["status"], optimizer=out["reason"]),
    )


def _load_mapping(a0):
    """p → (ln v_c, ln a0) and their derivatives in p for one load: p = (ln v_c, ln a0), or (ln v_c,)
    with a0 given."""
    def mapping(p, k):
        if a0 is not None:
            return p[0], np.log(a0), np.array([1.0]), np.array([0.0])
        return p[0], p[1], np.array([1.0, 0.0]), np.array([0.0, 1.0])

    return mapping


def fit_sliding(v, a, b, *, R, e0, Fn, Ft=None, a0=None, friction: str = "none",
                alpha: Closure = alpha_zero, a_se=None, b_se=None, ab_corr=None) -> SlidingFit:
    """Fit v_c (and a0, unless given) to one load's steady sliding data.

    Parameters
    ----------
    v, a, b : array_like, shape (n,)
        Sliding velocities [m/s], contact radii across (a) and along (b) the
        sliding direction [m]; all > 0, n ≥ 3.
    R, e0, Fn : float
        Sphere radius [m], film thickness [m], load [N], all > 0.
    Ft : array_like, shape (n,), optional
        Friction forces [N]; required unless ``friction="none"``.
    a0 : float, optional
        Static contact radius [m] (e.g. from indentation); fitted when None.
    friction : {"none", "circular", "extension"}
        Which friction law, if any, enters the fit (module docstring). The
        "extension" is this project's, not the paper's.
    alpha : callable
        Closure α(ζ) of the friction extension (only with "extension").
    a_se, b_se : array_like, shape (n,), optional
        Standard errors of a and b [m] (both or neither): the radii's residuals are weighted by
        them and their variance is not fitted; `chi2_ab` of the result checks them.
    ab_corr : array_like, shape (n,), optional
        With a_se, b_se: the correlation of the errors of a and b at each point (e.g.
        `scenes.Measurement.ab_corr`: both rest on one image's fitted centre and a); default 0.

    Returns
    -------
    SlidingFit
        v_c, a0, Ẽ, κ with standard errors and covariance. ``success`` False (with
        ``status``/``message``) when least squares did not converge.

    Raises
    ------
    IdentificationError
        When the data cannot identify v_c (every point at v ≤ v_c, friction not used).
    ValueError
        For arrays that are not finite and > 0 or not of one shape, fewer than 3 points,
        an unknown `friction`, `Ft` missing with friction, or only one of `a_se`, `b_se`.
    TypeError
        If `alpha` is not callable.
    poroslide.friction.FrictionClosureError
        With ``friction="extension"``, when α(ζ) exceeds the shear term at a point.

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        When the data reach beyond the interpolant (v/v_c > 1e5), v_c rests on one point,
        or its relative SE exceeds 0.5.

    See Also
    --------
    fit_sliding_joint : Ẽ and κ shared by several loads.
    poroslide.api.fit_sliding : the same from a CSV file, each load and jointly.
    poroslide.scenes.measure : the radii (and their standard errors) from contact images.

    Examples
    --------
    The contact shape of a gel at one load, computed by `poroslide.api.predict_sliding` at
    velocities on both sides of v_c (12 µm/s here), gives back its v_c and κ:

    >>> import numpy as np
    >>> from poroslide.api import Material, predict_sliding
    >>> v = np.geomspace(1e-6, 1e-3, 12)
    >>> p = predict_sliding(Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17), 0.1, v)
    >>> fit = fit_sliding(v, p["a_m"], p["b_m"], R=10e-3, e0=5e-6, Fn=0.1)
    >>> fit.success, round(fit.v_c * 1e6, 4), round(fit.kappa * 1e17, 4), fit.n_above
    (True, 11.9786, 2.0, 8)

    Below v_c the contact is the static disk, whose shape says nothing of v_c:

    >>> slow = v[v < 1e-5]
    >>> p = predict_sliding(Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17), 0.1, slow)
    >>> fit_sliding(slow, p["a_m"], p["b_m"], R=10e-3, e0=5e-6, Fn=0.1)
    Traceback (most recent call last):
    ...
    poroslide.sliding_fit.IdentificationError: Fn=0.1 N: the contact shape does not identify v_c: ...
    """
    R, e0 = _check_setup(friction, alpha, R, e0)
    load = _check_load("data", Fn, v, a, b, Ft, friction, a_se, b_se, ab_corr)
    a0_fixed = a0 is not None
    if a0_fixed:
        a0 = _checks.positive_scalar("a0", a0)
    lnvc0, lna00 = _grid_start(load, a0, friction)
    out = _Problem([load], _load_mapping(a0), friction, alpha).solve([lnvc0] if a0_fixed else [lnvc0, lna00])
    v_c = float(np.exp(out["p"][0]))
    a0_hat = float(a0 if a0_fixed else np.exp(out["p"][1]))
    n_above = int(np.sum(load.v > v_c))
    if n_above == 0 and friction == "none":
        raise IdentificationError(
            f"Fn={load.Fn:.6g} N: no point lies above the fitted v_c = {v_c:.6g} m/s; the contact "
            "shape does not identify v_c (use friction='circular' or faster velocities)"
        )
    return _sliding_result(load, out, v_c, a0_hat, a0_fixed, n_above, R, e0, friction)


def _sliding_result(load, out, v_c, a0_hat, a0_fixed, n_above, R, e0, friction):
    """The `SlidingFit` of one load's solve `out`: Ẽ, κ and the standard errors (delta method in
    logs); a `DegradedResultWarning` at the caller of `fit_sliding` when the fit is weak."""
    cov = out["cov"]
    V_vv = cov[0, 0]
    V_aa = 0.0 if a0_fixed else cov[1, 1]
    V_va = 0.0 if a0_fixed else cov[0, 1]
    E, kappa = material_constants(R, e0, load.Fn, a0_hat, a0_hat / v_c)
    se_lnk = float(np.sqrt(V_vv + 25 * V_aa + 10 * V_va))
    vbar_max = float(load.v.max() / v_c)
    _warn_degraded(vbar_max, n_above, float(np.sqrt(V_vv)), friction, f"fit_sliding at Fn={load.Fn:.6g} N",
                   stacklevel=4)
    return SlidingFit(
        Fn=load.Fn,
        v_c=v_c,
        v_c_se=v_c * float(np.sqrt(V_vv)),
        a0=a0_hat,
        a0_se=a0_hat * float(np.sqrt(V_aa)),
        a0_fixed=a0_fixed,
        corr_vc_a0=float(V_va / np.sqrt(V_vv * V_aa)) if V_aa > 0 else 0.0,
        tau=a0_hat / v_c,
        E_tilde=float(E),
        E_tilde_se=float(E) * 4 * float(np.sqrt(V_aa)),
        kappa=float(kappa),
        kappa_se=float(kappa) * se_lnk,
        friction=friction,
        n_points=len(load.v),
        n_above=n_above,
        n_friction=out["n_friction"],
        vbar_max=vbar_max,
        **_solver_summary(out),
        cov=_sliding_cov(cov, v_c, a0_hat, float(E), float(kappa), a0_fixed),
        cov_names=("v_c", "a0", "E_tilde", "kappa"),
    )


def _sliding_cov(cov, v_c, a0, E, kappa, a0_fixed):
    """Covariance of (v_c, a0, Ẽ, κ) from that of (ln v_c[, ln a0]): G cov Gᵀ with ln Ẽ = −4 ln a0 + c
    and ln κ = ln v_c + 5 ln a0 + c (delta method)."""
    G = np.array([[v_c, 0.0], [0.0, a0], [0.0, -4 * E], [kappa, 5 * kappa]])
    return G[:, :1] @ cov[:1, :1] @ G[:, :1].T if a0_fixed else G @ cov[:2, :2] @ G.T


def _check_loads(data, friction, radius_se=None):
    """The rows of `fit_sliding_joint` as checked `_Load`s with distinct loads, and the loads Fn."""
    if len(data) == 0:
        raise ValueError("data must hold at least one load, got none")
    if radius_se is not None and len(radius_se) != len(data):
        raise ValueError(
            f"radius_se must have one (a_se, b_se) per load of data ({len(data)}), got {len(radius_se)}"
        )
    loads = []
    for k, row in enumerate(data):
        if len(row) not in (4, 5):
            raise ValueError(f"data[{k}] must be (Fn, v, a, b) or (Fn, v, a, b, Ft), got {len(row)} items")
        Fn, v, a, b, *rest = row
        se = (None, None) if radius_se is None else radius_se[k]
        if len(se) not in (2, 3):
            raise ValueError(
                f"radius_se[{k}] must be (a_se, b_se) or (a_se, b_se, ab_corr), got {len(se)} items"
            )
        loads.append(_check_load(f"data[{k}]", Fn, v, a, b, rest[0] if rest else None, friction, *se))
    Fns = np.array([ld.Fn for ld in loads])
    if len(set(Fns)) != len(Fns):
        raise ValueError(f"data must have distinct loads Fn, got {Fns.tolist()!r}")
    return loads, Fns


def _joint_start(loads, R, e0, friction):
    """(ln Ẽ, ln κ): the mean over the loads whose grid start identifies v_c (at least one must)."""
    starts = []
    for ld in loads:
        try:
            lv, la = _grid_start(ld, None, friction)
        except IdentificationError:
            continue
        E, kappa = material_constants(R, e0, ld.Fn, np.exp(la), np.exp(la - lv))
        starts.append((np.log(E), np.log(kappa)))
    if not starts:
        raise IdentificationError("no load's data identify v_c: every point is at v <= v_c for the best fit")
    return np.mean(starts, axis=0)


def _joint_mapping(c_a0):
    """p = (ln Ẽ, ln κ) → (ln v_c, ln a0) of load k and their derivatives in p:
    ln a0 = c_a0[k] − ¼ ln Ẽ, v_c = 4Ẽκ/a0."""
    def mapping(p, k):
        la = c_a0[k] - 0.25 * p[0]
        return np.log(4.0) + p[0] + p[1] - la, la, np.array([1.25, 1.0]), np.array([-0.25, 0.0])

    return mapping


def fit_sliding_joint(data, *, R, e0, friction: str = "none", alpha: Closure = alpha_zero,
                      radius_se=None) -> SlidingJointFit:
    """Fit Ẽ and κ shared by all loads to their sliding data.

    Parameters
    ----------
    data : sequence of (Fn, v, a, b) or (Fn, v, a, b, Ft)
        Per load: load [N], velocities [m/s], radii a and b [m], friction [N]
        (needed unless ``friction="none"``); distinct loads.
    R, e0 : float
        Sphere radius and film thickness [m].
    friction : {"none", "circular", "extension"}
        Which friction law, if any, enters the fit (as in `fit_sliding`).
    alpha : callable
        Closure α(ζ) of the friction extension (only with "extension").
    radius_se : sequence of (a_se, b_se) or (a_se, b_se, ab_corr), optional
        Per load, the standard errors of its radii [m] and their correlation (as in `fit_sliding`).

    Returns
    -------
    SlidingJointFit
        Ẽ, κ with standard errors and covariance, and the per-load a0 and v_c of the shared
        material; ``per_load`` is empty (`poroslide.api.fit_sliding` fills it). ``success``
        False (with ``status``/``message``) when least squares did not converge.

    Raises
    ------
    IdentificationError
        When no load's data identify v_c (every point at v ≤ v_c, friction not used).
    ValueError
        For no loads, loads that are not distinct, rows that are not (Fn, v, a, b[, Ft]),
        `radius_se` not one entry per load, or any check of `fit_sliding` on a load's data.
    TypeError
        If `alpha` is not callable.
    poroslide.friction.FrictionClosureError
        With ``friction="extension"``, when α(ζ) exceeds the shear term at a point.

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        When the data reach beyond the interpolant (v/v_c > 1e5), v_c rests on one point, or
        κ's relative SE exceeds 0.5.

    See Also
    --------
    fit_sliding : one load on its own.
    poroslide.api.fit_sliding : the same from a CSV file, with each load's own fit.
    poroslide.fitting.fit_joint : Ẽ and κ from indentation curves instead.

    Notes
    -----
    a0_k = (4 R e0 Fn_k/(π Ẽ))^¼ and v_c,k = 4Ẽκ/a0_k. The start is the
    geometric mean of the per-load fits that identify v_c (at least one must).

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.api import Material, predict_sliding
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> v = np.geomspace(1e-6, 1e-3, 12)
    >>> rows = []
    >>> for F in (0.03, 0.12):
    ...     p = predict_sliding(gel, F, v)
    ...     rows.append((F, v, p["a_m"], p["b_m"]))
    >>> fit = fit_sliding_joint(rows, R=10e-3, e0=5e-6)
    >>> fit.success, round(fit.E_tilde / 1e6, 4), round(fit.kappa * 1e17, 4)
    (True, 20.0, 2.0)
    """
    R, e0 = _check_setup(friction, alpha, R, e0)
    loads, Fns = _check_loads(data, friction, radius_se)
    p0 = _joint_start(loads, R, e0, friction)
    c_a0 = 0.25 * np.log(4 * R * e0 * Fns / np.pi)
    mapping = _joint_mapping(c_a0)
    out = _Problem(loads, mapping, friction, alpha).solve(p0)
    p, cov = out["p"], out["cov"]
    E, kappa = float(np.exp(p[0])), float(np.exp(p[1]))
    lv = np.array([mapping(p, k)[0] for k in range(len(loads))])
    a0 = np.exp(c_a0 - 0.25 * p[0])
    v_c = np.exp(lv)
    n_above = np.array([int(np.sum(ld.v > vc)) for ld, vc in zip(loads, v_c, strict=True)])
    if n_above.sum() == 0 and friction == "none":
        raise IdentificationError(
            "no point of any load lies above its fitted v_c: the contact shape does not "
            "identify kappa (use friction='circular' or faster velocities)"
        )
    se_lnvc = np.sqrt(25 / 16 * cov[0, 0] + cov[1, 1] + 2.5 * cov[0, 1])
    vbar_max = float(max(ld.v.max() / vc for ld, vc in zip(loads, v_c, strict=True)))
    _warn_degraded(
        vbar_max, np.array([n_above.sum()]), float(np.sqrt(cov[1, 1])), friction, "fit_sliding_joint"
    )
    return SlidingJointFit(
        E_tilde=E,
        E_tilde_se=E * float(np.sqrt(cov[0, 0])),
        kappa=kappa,
        kappa_se=kappa * float(np.sqrt(cov[1, 1])),
        corr_E_kappa=float(cov[0, 1] / np.sqrt(cov[0, 0] * cov[1, 1])),
        Fn=Fns,
        a0=a0,
        a0_se=a0 * np.sqrt(cov[0, 0] / 16),
        v_c=v_c,
        v_c_se=v_c * se_lnvc,
        n_friction=out["n_friction"],
        n_above=n_above,
        friction=friction,
        vbar_max=vbar_max,
        **_solver_summary(out),
        cov=np.diag([E, kappa]) @ cov[:2, :2] @ np.diag([E, kappa]),
        cov_names=("E_tilde", "kappa"),
        R=R,
        e0=e0,
    )


def kappa_consistency(kappa_1, se_1, kappa_2, se_2):
    """Ratio κ1/κ2 and the z-score of ln κ1 − ln κ2 (independent estimates, SEs combined
    in quadrature): |z| ≫ 2 says the two methods disagree beyond their errors.

    Parameters
    ----------
    kappa_1, se_1 : float or array_like
        The first estimate of κ (e.g. from sliding) [m⁴/(N s)], > 0, and its standard
        error, ≥ 0.
    kappa_2, se_2 : float or array_like
        The second estimate (e.g. from indentation) and its standard error, in the same unit.

    Returns
    -------
    ratio : numpy.ndarray
        κ1/κ2 (elementwise; 0-d for scalars).
    z : numpy.ndarray
        ln(κ1/κ2) divided by `se` (±inf or NaN when both standard errors are 0).
    se : numpy.ndarray
        The standard error of ln(κ1/κ2): √((se_1/κ1)² + (se_2/κ2)²).

    Raises
    ------
    ValueError
        If a κ is not finite and > 0, or a standard error is not finite and ≥ 0.

    See Also
    --------
    kappa_from_peak : κ read from a friction peak, relative to the indentation κ.

    Examples
    --------
    >>> ratio, z, se = kappa_consistency(2.1e-17, 0.1e-17, 2.0e-17, 0.05e-17)
    >>> round(float(ratio), 6), round(float(z), 4), round(float(se), 4)
    (1.05, 0.9072, 0.0538)
    """
    k1, k2 = _checks.positive("kappa_1", kappa_1), _checks.positive("kappa_2", kappa_2)
    s1, s2 = _checks.nonnegative("se_1", se_1), _checks.nonnegative("se_2", se_2)
    ratio = k1 / k2
    se = np.hypot(s1 / k1, s2 / k2)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.log(ratio) / se
    return ratio, z, se


def kappa_from_peak(v_peak, a0, tau):
    """κ implied by reading a friction peak as v_c: v_c = 4Ẽκ/a0 with Ẽ from τ = a0²/(4κẼ)
    gives κ_slide/κ_indent = v_peak τ/a0 (= Pe at the peak with a = a0).

    Parameters
    ----------
    v_peak : float or array_like
        Sliding velocity of the friction peak [m/s], > 0.
    a0 : float or array_like
        Static contact radius at the load [m], > 0 (from indentation).
    tau : float or array_like
        Poroelastic time at the load [s], > 0 (from indentation).

    Returns
    -------
    numpy.ndarray
        The ratio κ_slide/κ_indent = v_peak τ/a0 (elementwise, broadcast; 0-d for scalars):
        multiply by the indentation κ.

    Raises
    ------
    ValueError
        If an argument is not finite and > 0.

    See Also
    --------
    friction_peak_vbar : where the peak lies on the branch, in v/v_c.
    kappa_consistency : whether two estimates of κ agree.

    Examples
    --------
    A peak at 17 µm/s on a contact with a0 = 133.57 µm and τ = 11.15 s:

    >>> round(float(kappa_from_peak(17e-6, 133.57e-6, 11.15)), 4)
    1.4191
    """
    v = _checks.positive("v_peak", v_peak)
    return v * _checks.positive("tau", tau) / _checks.positive("a0", a0)


def friction_peak_vbar(alpha: Closure = alpha_zero) -> float:
    """v̄ = v/v_c at the maximum of Ft/Fn on the branch under this project's friction extension
    with closure α (≈ 1.70 for α ≡ 0), from the interpolant; the paper reads its peaks as Pe ≈ 1.

    Parameters
    ----------
    alpha : callable
        The closure α(ζ) of the friction extension (MODEL §4); default α ≡ 0
        (`poroslide.friction.alpha_zero`).

    Returns
    -------
    float
        v̄ of the maximum of (Ft/Fn)² = S(v̄) − α(ζ(v̄)) over 1 ≤ v̄ ≤ `VBAR_MAX`.

    See Also
    --------
    kappa_from_peak : κ from a friction peak read as v_c.
    poroslide.friction.friction_ratio : the friction coefficient of a contact.

    Examples
    --------
    >>> round(friction_peak_vbar(), 3)
    1.705
    """
    from scipy.optimize import minimize_scalar

    def minus_f(u):
        br = branch()(np.exp(u))
        return -float(br.shear - alpha(float(br.zeta)))

    grid = np.linspace(0.0, np.log(VBAR_MAX), 400)
    k = int(np.argmin([minus_f(u) for u in grid]))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    res = minimize_scalar(minus_f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
    return float(np.exp(res.x))
