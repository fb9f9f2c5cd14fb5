"""Fits of indentation curves a(t) to the creep law (paper, Appendix A).

Model, per load: a(t) = a0 √u((t − t0)/τ), u the inverse creep law
(`indentation.depth_fraction`), with a0 = √(2Rδ∞). Residuals are taken in a,
the measured quantity, with equal weights (homoscedastic noise).

- `fit_load`: τ, a0 (equivalently δ∞) and optionally a loading-time offset t0
  for one load; Ẽ = Fn e0/(π R δ∞²) and κ = a0²/(4τẼ) follow.
- `fit_joint`: Ẽ and κ shared by all loads (the model says they are material
  constants), R and e0 known, with optional per-load offsets.

Standard errors are the usual linearized ones, s² (JᵀJ)⁻¹ with
s² = RSS/(n − p); derived quantities use the delta method. The parameters are
fitted in logarithms (well scaled) and the Jacobian is analytic:
∂u/∂s = (1 − u²)/u².

Health (the failure rule of `poroslide.errors`): bad input raises `ValueError`;
a fit that cannot be computed at all (non-finite residuals, improper input to the
optimizer) raises `FitError`; a fit that ran but is not usable returns
``success=False`` with a `status` from `STATUS` and its `message`:

- the optimizer stopped without converging (status 1);
- τ lies outside the sampled times [min t, max t] (status 2): a flat a(t) is
  fitted by any τ below the first image, so τ, and Ẽ with it, are not measured;
- the parameters are not identified (status 3): a standard error that is not
  finite or ``> MAX_REL_SE`` relative, or ``|corr| > MAX_CORR`` between the
  fitted log-parameters;
- δ∞ = a0²/(2R) ≥ e0 (status 4): deeper than the film, so R, e0 or a are wrong
  (a unit mistake) or the thin-film model does not apply;
- (joint fit) the loads do not share one material (status 5): a curve's rms
  residual under the joint Ẽ, κ exceeds ``MAX_JOINT_RMS_RATIO`` times that of its
  own fit (a0 ∝ Fn^¼ is violated: a load in another unit, a mislabelled curve).
- a fitted value outside what a hydrogel film gives (status 6): Ẽ, κ, δ∞/e0 or
  a0/R outside `PLAUSIBLE`, with the likely unit mistake; ``check_plausible=False``
  accepts any range;
- (joint fit) status 5 where the curve at fault is one that its own fit does not
  fit either (status 7): its rms is ``MAX_OWN_RMS_RATIO`` times the other loads'
  (two runs mixed at one load).

A usable fit whose τ lies within a factor ``TAU_MARGIN`` of an end of the
sampled times, or whose relative standard error of τ exceeds
``DEGRADED_REL_SE``, is returned with ``success=True`` and a
`~poroslide.errors.DegradedResultWarning`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from . import _checks
from . import material as _material_mod
from . import results as _results
from ._lsq import levenberg_marquardt
from .errors import DegradedResultWarning
from .indentation import depth_fraction, material_constants, static_scales
from .material import Material
from .results import Result

#: least_squares tolerances (relative changes of cost, step and gradient).
FTOL = XTOL = GTOL = 1e-15
#: minimum number of points per load (parameters + 2 degrees of freedom).
MIN_POINTS = 5
#: a relative standard error above this (or not finite) means "not identified".
MAX_REL_SE = 1.0
#: |correlation| of two fitted log-parameters above this means "not identified".
MAX_CORR = 0.999
#: a usable fit with relative SE of τ above this is degraded (warning).
DEGRADED_REL_SE = 0.25
#: a usable fit with τ within this factor of the first or last sampled time is degraded.
TAU_MARGIN = 3.0
#: joint fit: a curve's rms under the shared material above this × its own fit's rms fails.
MAX_JOINT_RMS_RATIO = 3.0

#: What a hydrogel film gives (`poroslide.material.PLAUSIBLE`): a fit outside fails with status 6 unless
#: ``check_plausible=False`` (the range intended).
PLAUSIBLE = _material_mod.PLAUSIBLE
#: joint fit: a curve whose own fit's rms is above this × the median of the other curves' is not one
#: creep curve (two runs mixed, a load that changed): it is named as the curve to check (status 7).
MAX_OWN_RMS_RATIO = 3.0

#: status code -> message template (``success`` is True for status 0 only): the table of
#: `poroslide.results.STATUS` for indentation fits.
STATUS = _results.STATUS["LoadFit"]


class FitError(RuntimeError):
    """A fit did not converge or its result is not usable."""


@dataclass(frozen=True, eq=False)
class LoadFit(Result):  # made by fit_load, fields under Attributes: numpydoc ignore=PR01
    """Fit of one indentation curve; SI units; `*_se` are standard errors.

    Made by `fit_load` (and, per load, by `poroslide.api.fit_indentation`); read-only, and
    readable as a mapping (``fit["kappa"]``, ``fit.to_dict()``).

    Attributes
    ----------
    Fn : float
        The load [N].
    tau, tau_se : float
        The poroelastic time τ = a0²/(4κẼ) [s] and its standard error.
    a0, a0_se : float
        The static contact radius a0 = a(t → ∞) [m] and its standard error.
    delta_inf, delta_inf_se : float
        The static indentation depth δ∞ = a0²/(2R) [m] and its standard error.
    t0, t0_se : float
        The loading-time offset [s] (a = 0 up to t0) and its standard error; both 0 unless
        fitted (``fit_offset=True``).
    E_tilde, E_tilde_se : float
        The oedometric modulus Ẽ = Fn e0/(π R δ∞²) [Pa] and its standard error.
    kappa, kappa_se : float
        κ = permeability/viscosity = a0²/(4τẼ) [m⁴/(N s)] and its standard error.
    rms : float
        Root-mean-square residual in a [m].
    dof : int
        Degrees of freedom n − p (points minus fitted parameters).
    status : int
        0 on success; otherwise why the fit is not usable: the table
        `poroslide.results.STATUS` ``["LoadFit"]`` (1 not converged, 2 τ outside the sampled
        times, 3 parameters not identified, 4 deeper than the film, 6 outside what a hydrogel
        film gives; see the module docstring).
    success : bool
        ``status == 0``.
    message : str
        The status's sentence, with the numbers of the case.
    nfev, nit : int
        Residual and Jacobian evaluations (one Jacobian per Levenberg–Marquardt iteration).
    cov : numpy.ndarray
        Covariance matrix of the quantities named in `cov_names`, in their SI units (e.g.
        ``cov[1, 1]`` = ``tau_se**2`` [s²]), by the delta method from the fitted
        log-parameters; singular, since Ẽ and κ follow from a0 and τ.
    cov_names : tuple of str
        ``("a0", "tau", "E_tilde", "kappa")``, and ``"t0"`` when fitted: the rows and columns
        of `cov`.

    See Also
    --------
    fit_load : makes it.
    JointFit : Ẽ and κ shared by several loads.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.indentation import contact_radius, static_scales
    >>> t = np.geomspace(0.05, 200, 40)
    >>> a = contact_radius(t, static_scales(10e-3, 5e-6, 20e6, 2e-17, 0.1))
    >>> fit = fit_load(t, a, R=10e-3, e0=5e-6, Fn=0.1)
    >>> fit.success, round(fit.tau, 4), round(fit.a0 * 1e6, 3), fit.cov_names
    (True, 11.1508, 133.571, ('a0', 'tau', 'E_tilde', 'kappa'))
    """

    kind = "LoadFit"

    Fn: float
    tau: float
    tau_se: float
    a0: float
    a0_se: float
    delta_inf: float
    delta_inf_se: float
    t0: float
    t0_se: float
    E_tilde: float
    E_tilde_se: float
    kappa: float
    kappa_se: float
    rms: float
    dof: int
    status: int
    nfev: int
    nit: int
    cov: np.ndarray = field(default_factory=lambda: np.empty((0, 0)), repr=False)
    cov_names: tuple[str, ...] = ()
    _message: str = ""


@dataclass(frozen=True, eq=False)
class JointFit(Result):  # made by fit_joint, fields under Attributes: numpydoc ignore=PR01
    """Ẽ and κ fitted jointly across loads; per-load τ, a0 and t0 derived.

    Made by `fit_joint` and `poroslide.api.fit_indentation`; read-only, and readable as a
    mapping (``fit["kappa"]``, ``fit.to_dict()``). The per-load arrays follow the order of
    `Fn` (the curves' order; ascending loads from a CSV file).

    Attributes
    ----------
    E_tilde, E_tilde_se : float
        The oedometric modulus Ẽ [Pa] shared by the loads, and its standard error.
    kappa, kappa_se : float
        κ = permeability/viscosity [m⁴/(N s)] shared by the loads, and its standard error.
    corr_E_kappa : float
        The correlation of the estimates of Ẽ and κ.
    Fn : numpy.ndarray
        The loads [N], one per curve.
    tau, tau_se : numpy.ndarray
        Per load, τ = a0²/(4κẼ) [s] of the joint material and its standard error.
    a0, a0_se : numpy.ndarray
        Per load, a0 = (4 R e0 Fn/(π Ẽ))^¼ [m] and its standard error.
    t0, t0_se : numpy.ndarray
        Per load, the loading-time offset [s] and its standard error; 0 unless fitted
        (``fit_offset=True``).
    rms : float
        Root-mean-square residual in a over all curves [m].
    rms_per_load : numpy.ndarray
        The same, per curve [m].
    dof : int
        Degrees of freedom n − p (points minus fitted parameters).
    status : int
        0 on success; otherwise why the fit is not usable: the table
        `poroslide.results.STATUS` ``["JointFit"]`` (that of `LoadFit`, with 5 and 7: the
        loads do not share one material).
    success : bool
        ``status == 0``.
    message : str
        The status's sentence, with the numbers of the case (naming the load at fault).
    nfev, nit : int
        Residual and Jacobian evaluations.
    cov : numpy.ndarray
        The 2×2 covariance matrix of (Ẽ, κ) in SI units (Pa², Pa·m⁴/(N s), (m⁴/(N s))²).
    cov_names : tuple of str
        ``("E_tilde", "kappa")``: the rows and columns of `cov`.
    per_load : tuple of LoadFit
        Each curve's own fit when the fit came through `poroslide.api.fit_indentation`
        (check their ``success`` too), else empty.
    R, e0 : float
        The set-up the fit was given: sphere radius and film thickness [m].
    material : poroslide.material.Material
        The set-up (R, e0) with the joint Ẽ and κ, e.g. for `poroslide.api.predict_sliding`.

    See Also
    --------
    fit_joint, poroslide.api.fit_indentation : make it.
    LoadFit : the fit of one curve.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.indentation import contact_radius, static_scales
    >>> t = np.geomspace(0.05, 200, 40)
    >>> curves = [(F, t, contact_radius(t, static_scales(10e-3, 5e-6, 20e6, 2e-17, F))) for F in (0.03, 0.3)]
    >>> fit = fit_joint(curves, R=10e-3, e0=5e-6)
    >>> fit.success, round(fit.E_tilde / 1e6, 4), round(fit.kappa * 1e17, 4), fit.cov_names
    (True, 20.0, 2.0, ('E_tilde', 'kappa'))
    >>> fit.material
    Material(R=0.01, e0=5e-06, E_tilde=..., kappa=...)
    """

    kind = "JointFit"

    E_tilde: float
    E_tilde_se: float
    kappa: float
    kappa_se: float
    corr_E_kappa: float
    Fn: np.ndarray
    tau: np.ndarray
    tau_se: np.ndarray
    a0: np.ndarray
    a0_se: np.ndarray
    t0: np.ndarray
    t0_se: np.ndarray
    rms: float
    rms_per_load: np.ndarray
    dof: int
    status: int
    nfev: int
    nit: int
    cov: np.ndarray = field(default_factory=lambda: np.empty((0, 0)), repr=False)
    cov_names: tuple[str, ...] = ()
    per_load: tuple[LoadFit, ...] = ()
    R: float = float("nan")
    e0: float = float("nan")
    _message: str = ""

    @property
    def material(self) -> Material:
        """The fitted material: the set-up (R, e0) with the joint Ẽ and κ."""
        return Material(self.R, self.e0, self.E_tilde, self.kappa)


def _model(t, a0, tau, t0):
    """a(t) and ∂a/∂(ln a0, ln τ, t0)."""
    s = (t - t0) / tau
    u = depth_fraction(s)
    a = a0 * np.sqrt(u)
    with np.errstate(divide="ignore", invalid="ignore"):
        dads = np.where(u > 0, 0.5 * a0 * (1 - u * u) / (u * u * np.sqrt(u)), 0.0)
    # ∂a/∂ln a0 = a; ∂a/∂ln τ = dads · (−s); ∂a/∂t0 = dads · (−1/τ)
    return a, np.stack([a, -dads * s, -dads / tau], axis=1)


def _check_curve(t, a, name: str = "curve"):
    """t and a as checked 1-D arrays of at least MIN_POINTS finite positive values."""
    t = _checks.real_array(f"{name} t", t, ndim=1)
    a = _checks.real_array(f"{name} a", a, ndim=1)
    _checks.same_shape(t=t, a=a)
    if len(t) < MIN_POINTS:
        raise ValueError(f"{name} needs at least {MIN_POINTS} points, got {len(t)}")
    if not (np.isfinite(t).all() and (t > 0).all()):
        raise ValueError(f"{name} t must be finite and > 0 (time since loading), got min {t.min()!r}")
    if not (np.isfinite(a).all() and (a > 0).all()):
        raise ValueError(f"{name} a must be finite and > 0, got min {a.min()!r}")
    return t, a


def _offset(p, k, tmin, fitted):
    """t0 = min(t) − e^q (any offset before the first datum) and dt0/dq."""
    if not fitted:
        return 0.0, 0.0
    e = float(np.exp(p[k]))
    return tmin - e, -e


def _least_squares(fun_jac, p0):
    """Levenberg–Marquardt (MINPACK) on the unconstrained log/offset parameters."""
    try:
        res, _ = levenberg_marquardt(fun_jac, p0, ftol=FTOL, xtol=XTOL, gtol=GTOL, max_nfev=4000)
    except ValueError as exc:  # residuals not finite at the start: nothing to fit
        raise FitError(f"indentation fit could not start: {exc}") from None
    if res.status < 0 or not np.isfinite(res.x).all():
        raise FitError(f"indentation fit could not be computed: {res.message}")
    return res


def _identification(cov, names):
    """(3, details) when the log-parameters `names` (first entries of cov) are not identified,
    else (0, {})."""
    se = np.sqrt(np.abs(np.diag(cov)))
    for k, name in enumerate(names):
        if not np.isfinite(cov[k, k]) or se[k] > MAX_REL_SE:
            return 3, dict(what=f"relative standard error of {name} is {se[k]:.3g} (> {MAX_REL_SE:g})")
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            r = cov[i, j] / (se[i] * se[j])
            if abs(r) > MAX_CORR:
                return 3, dict(
                    what=f"correlation of {names[i]} and {names[j]} is {r:.6f} (|r| > {MAX_CORR:g})"
                )
    return 0, {}


def _health(res, checks):
    """(status, message): the optimizer's verdict, then the first of `checks` ((status, details)
    pairs, in order) whose status is not 0."""
    if not res.success:
        return 1, STATUS[1].format(optimizer=_reason(res), nfev=int(res.nfev))
    for code, details in checks:
        if code:
            return code, STATUS[code].format(**details)
    return 0, STATUS[0].format(optimizer=_reason(res))


def _reason(res) -> str:
    """What stopped SciPy's least squares, in the project's words (`results.from_least_squares`)."""
    try:
        return _results.from_least_squares(int(res.status))[1]
    except ValueError:
        return str(res.message)


def _tau_checks(tau, t, where=""):
    """(2, details) when τ lies outside the sampled times, else (0, details)."""
    tmin, tmax = float(t.min()), float(t.max())
    why = ("the curve ends before the creep does (record for longer)" if tau > tmax else
           "the curve starts after the creep is over (a flat a(t)? record from earlier)")
    return (2 if not tmin <= tau <= tmax else 0), dict(where=where, tau=tau, tmin=tmin, tmax=tmax, why=why)


def _degraded(tau, tau_rel_se, t, where, stacklevel):
    """Warn (at `stacklevel` above the caller) when τ is near an end of the sampled times or poorly known."""
    tmin, tmax = float(t.min()), float(t.max())
    if tau < TAU_MARGIN * tmin or tau * TAU_MARGIN > tmax:
        warnings.warn(
            f"{where}τ = {tau:.3g} s is within a factor {TAU_MARGIN:g} of the sampled times' end "
            f"[{tmin:.3g}, {tmax:.3g}] s: τ (or a0) rests on the few points there",
            DegradedResultWarning,
            stacklevel=stacklevel + 1,
        )
    elif tau_rel_se > DEGRADED_REL_SE:
        warnings.warn(f"{where}τ has a relative standard error of {tau_rel_se:.3g} (> {DEGRADED_REL_SE:g})",
                      DegradedResultWarning, stacklevel=stacklevel + 1)


def _covariance(res, n_params):
    """s² (JᵀJ)⁻¹ at the optimum (NaN when singular) and the degrees of freedom n − p."""
    J = res.jac
    dof = len(res.fun) - n_params
    with np.errstate(over="ignore", invalid="ignore"):
        s2 = float(res.fun @ res.fun) / dof if dof > 0 else np.nan
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            cov = np.linalg.inv(J.T @ J) * s2
    except np.linalg.LinAlgError:
        cov = np.full((n_params, n_params), np.nan)
    return cov, dof


def _material(R, e0, Fn, a0, tau):
    """δ∞ = a0²/(2R), Ẽ and κ of one load."""
    E, kappa = material_constants(R, e0, Fn, a0, tau)
    return a0**2 / (2 * R), float(E), float(kappa)


def _plausible_check(values, where="", check=True):
    """(6, details) for the first of `values` ({name in `PLAUSIBLE`: value}) outside its range,
    else (0, {})."""
    for name, x in values.items():
        lo, hi, unit, hint = PLAUSIBLE[name]
        if check and not lo <= x <= hi:
            return 6, dict(
                where=where,
                name=name,
                value=float(x),
                unit=f" {unit}" if unit else "",
                lo=lo,
                hi=hi,
                hint=hint,
            )
    return 0, {}


def _depth_check(delta, e0, where=""):
    """(4, details) when δ∞ reaches the film thickness e0, else (0, details)."""
    return (4 if delta >= e0 else 0), dict(where=where, delta=delta, e0=e0)


def _load_residuals(t, a, fit_offset):
    """Residual a(t) − data and its Jacobian in (ln a0, ln τ[, q]) for one load (t0 = min t − e^q)."""
    n_par = 3 if fit_offset else 2
    tmin = float(t.min())

    def fun_jac(p):
        t0, dt0 = _offset(p, 2, tmin, fit_offset)
        m, J = _model(t, np.exp(p[0]), np.exp(p[1]), t0)
        J = J[:, :n_par].copy()
        if fit_offset:
            J[:, 2] *= dt0
        return m - a, J

    return fun_jac


def fit_load(t, a, *, R, e0, Fn, fit_offset: bool = False, a0_guess=None, tau_guess=None,
             check_plausible: bool = True) -> LoadFit:
    """Fit τ, a0 (δ∞) and optionally t0 to one indentation curve a(t).

    Parameters
    ----------
    t, a : array_like, shape (n,)
        Times since loading [s] (> 0) and contact radii [m] (> 0), n ≥ 5.
    R, e0, Fn : float
        Sphere radius [m], film thickness [m], load [N], all > 0.
    fit_offset : bool
        Also fit a loading-time offset t0 (< min t).
    a0_guess : float, optional
        Starting value of a0 [m], > 0; default 1.02 × max(a).
    tau_guess : float, optional
        Starting value of τ [s], > 0; default from inverting the creep law at the curve's
        median point.
    check_plausible : bool
        Fail (status 6) when Ẽ, κ, δ∞/e0 or a0/R lie outside `PLAUSIBLE` (a unit mistake);
        False accepts any range.

    Returns
    -------
    LoadFit
        With ``success=False`` and the reason in `status`/`message` when the fit ran
        but is not usable (module docstring).

    Raises
    ------
    ValueError
        For a curve with fewer than 5 points, times or radii that are not finite and > 0, or
        R, e0, Fn that are not finite and > 0.
    FitError
        When the fit cannot be computed at all (residuals not finite at the start).

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        When the fit is usable but weak: τ within a factor ``TAU_MARGIN`` of an end of the
        sampled times, or τ's relative standard error above ``DEGRADED_REL_SE``.

    See Also
    --------
    fit_joint : Ẽ and κ shared by several loads.
    poroslide.api.fit_indentation : the same from a CSV file, each load and jointly.
    poroslide.indentation.contact_radius : the model fitted.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.indentation import contact_radius, static_scales
    >>> t = np.geomspace(0.05, 200, 40)
    >>> a = contact_radius(t, static_scales(10e-3, 5e-6, 20e6, 2e-17, 0.1))
    >>> fit = fit_load(t, a, R=10e-3, e0=5e-6, Fn=0.1)
    >>> fit.success, round(fit.E_tilde / 1e6, 4), round(fit.kappa * 1e17, 4)
    (True, 20.0, 2.0)
    >>> fit.message
    'converged: τ inside the sampled times, parameters identified (...)'
    """
    t, a = _check_curve(t, a)
    R, e0, Fn = (_checks.positive_scalar(k, v) for k, v in (("R", R), ("e0", e0), ("Fn", Fn)))
    a0g = float(a0_guess) if a0_guess is not None else float(np.max(a)) * 1.02
    taug = float(tau_guess) if tau_guess is not None else _tau_guess(t, a, a0g)
    n_par = 3 if fit_offset else 2
    tmin = float(t.min())
    p0 = [np.log(a0g), np.log(taug)] + ([np.log(tmin)] if fit_offset else [])
    res = _least_squares(_load_residuals(t, a, fit_offset), p0)
    cov, dof = _covariance(res, n_par)
    a0, tau = float(np.exp(res.x[0])), float(np.exp(res.x[1]))
    t0, dt0 = _offset(res.x, 2, tmin, fit_offset)
    se_ln_a0, se_ln_tau = np.sqrt(np.diag(cov)[:2])
    delta_inf, E, kappa = _material(R, e0, Fn, a0, tau)
    # delta method in logs: ln δ∞ = 2 ln a0 − ln 2R; ln Ẽ = −4 ln a0 + const;
    # ln κ = 2 ln a0 − ln τ − ln Ẽ = 6 ln a0 − ln τ + const
    var_ln_kappa = 36 * cov[0, 0] + cov[1, 1] - 12 * cov[0, 1]
    status, message = _load_health(res, cov, t, tau, delta_inf, e0, _plausible_check(
        {"Ẽ": E, "κ": kappa, "δ∞/e0": delta_inf / e0, "a0/R": a0 / R}, check=check_plausible))
    if status == 0:
        _degraded(tau, float(se_ln_tau), t, f"at Fn = {Fn!r} N: ", stacklevel=2)
    return LoadFit(
        Fn=Fn, tau=tau, tau_se=tau * se_ln_tau, a0=a0, a0_se=a0 * se_ln_a0,
        delta_inf=delta_inf, delta_inf_se=2 * delta_inf * se_ln_a0,
        t0=t0, t0_se=float(abs(dt0) * np.sqrt(cov[2, 2])) if fit_offset else 0.0,
        E_tilde=E, E_tilde_se=4 * E * se_ln_a0, kappa=kappa, kappa_se=kappa * float(np.sqrt(var_ln_kappa)),
        rms=float(np.sqrt(np.mean(res.fun**2))), dof=dof, status=status, _message=message,
        nfev=int(res.nfev), nit=int(res.njev or 0), cov=_load_cov(cov, a0, tau, E, kappa, dt0, fit_offset),
        cov_names=("a0", "tau", "E_tilde", "kappa") + (("t0",) if fit_offset else ()),
    )


def _load_cov(cov, a0, tau, E, kappa, dt0, fit_offset):
    """Covariance of (a0, τ, Ẽ, κ[, t0]) from that of (ln a0, ln τ[, q]): G cov Gᵀ with
    ln Ẽ = −4 ln a0 + c and ln κ = 6 ln a0 − ln τ + c (delta method)."""
    n = cov.shape[0]
    G = np.zeros((4 + (1 if fit_offset else 0), n))
    G[0, 0], G[1, 1], G[2, 0], G[3, 0], G[3, 1] = a0, tau, -4 * E, 6 * kappa, -kappa
    if fit_offset:
        G[4, 2] = dt0
    return G @ cov @ G.T


def _load_health(res, cov, t, tau, delta_inf, e0, plausible=(0, {})):
    """(status, message) of a one-load fit: converged, not deeper than the film, τ sampled, identified,
    and (`plausible`, from `_plausible_check`) within what a hydrogel film gives."""
    return _health(res, [
        _depth_check(delta_inf, e0),
        _tau_checks(tau, t),
        _identification(cov[:2, :2], ["a0", "τ"]),
        plausible,
    ])


def _tau_guess(t, a, a0):
    """τ from the median point of the curve, inverting the creep law there."""
    from .indentation import creep_time

    u = np.clip((a / a0) ** 2, 1e-6, 1 - 1e-6)
    k = len(t) // 2
    s = float(creep_time(u[k]))
    return float(t[k] / s) if s > 0 else float(np.median(t))


def _check_curves(curves):
    """The curves as a list of checked (Fn, t, a), distinct loads."""
    if len(curves) == 0:
        raise ValueError("curves must hold at least one (Fn, t, a) curve, got none")
    data = []
    for k, (Fn, t, a) in enumerate(curves):
        Fn = _checks.positive_scalar(f"curves[{k}] Fn", Fn)
        t, a = _check_curve(t, a, f"curves[{k}]")
        data.append((Fn, t, a))
    loads = [d[0] for d in data]
    if len(set(loads)) != len(loads):
        raise ValueError(f"curves must have distinct loads Fn, got {loads!r}")
    return data


def _single_fits(data, R, e0, fit_offset):
    """`fit_load` of each curve, its degraded-result warnings silenced (starting values only)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegradedResultWarning)
        return [
            fit_load(t, a, R=R, e0=e0, Fn=Fn, fit_offset=fit_offset, check_plausible=False)
            for Fn, t, a in data
        ]


def _joint_scales(p, R, e0, Fn):
    """Per-load a0 and τ of the shared material p = (ln Ẽ, ln κ, ...)."""
    E, kappa = np.exp(p[0]), np.exp(p[1])
    sc = static_scales(R, e0, E, kappa, Fn)
    return sc.a0, sc.tau


def _joint_residuals(data, R, e0, Fn, fit_offset):
    """Residuals of all curves and their Jacobian in (ln Ẽ, ln κ[, q_k per curve])."""
    n_par = 2 + (len(data) if fit_offset else 0)

    def fun_jac(p):
        a0, tau = _joint_scales(p, R, e0, Fn)
        r, rows = [], []
        for k, (_, t, a) in enumerate(data):
            t0, dt0 = _offset(p, 2 + k, float(t.min()), fit_offset)
            mdl, J = _model(t, a0[k], tau[k], t0)
            # ln a0 = −¼ ln Ẽ + c; ln τ = 2 ln a0 − ln κ − ln Ẽ = −3/2 ln Ẽ − ln κ + c
            Jk = np.zeros((len(t), n_par))
            Jk[:, 0] = -0.25 * J[:, 0] - 1.5 * J[:, 1]
            Jk[:, 1] = -J[:, 1]
            if fit_offset:
                Jk[:, 2 + k] = J[:, 2] * dt0
            r.append(mdl - a)
            rows.append(Jk)
        return np.concatenate(r), np.concatenate(rows)

    return fun_jac


def _joint_offsets(x, cov, data, fit_offset):
    """Per-curve t0 and its standard error from the fitted parameters x."""
    offsets = [_offset(x, 2 + k, float(t.min()), fit_offset) for k, (_, t, _) in enumerate(data)]
    t0 = np.array([o[0] for o in offsets])
    t0_se = np.array([abs(o[1]) for o in offsets]) * (np.sqrt(np.diag(cov)[2:]) if fit_offset else 0.0)
    return t0, t0_se


def _joint_health(res, cov, data, singles, a0, tau, rms_k, R, e0, where, material, check_plausible=True):
    """(status, message) of a joint fit: converged, each load not deeper than the film and its τ
    sampled, Ẽ and κ identified, each curve about as well fitted as by its own fit, and (with
    `check_plausible`) the material (Ẽ, κ) and each load's δ∞/e0, a0/R within `PLAUSIBLE`."""
    m, Fn = len(data), [d[0] for d in data]
    delta = a0**2 / (2 * R)
    checks = [_depth_check(float(delta[k]), e0, where[k]) for k in range(m)]
    checks += [_tau_checks(float(tau[k]), t, where[k]) for k, (_, t, _) in enumerate(data)]
    checks.append(_identification(cov[:2, :2], ["Ẽ", "κ"]))
    checks.append(_shared_material_check(singles, rms_k, data, Fn))
    checks.append(_plausible_check(dict(zip(("Ẽ", "κ"), material, strict=True)), check=check_plausible))
    checks += [
        _plausible_check({"δ∞/e0": float(delta[k]) / e0, "a0/R": float(a0[k]) / R}, where[k], check_plausible)
        for k in range(m)
    ]
    return _health(res, checks)


def _shared_material_check(singles, rms_k, data, Fn):
    """(5 or 7, details) when a curve is fitted much worse under the joint material than by its own fit,
    naming the curve at fault: one whose own fit is much worse than the others' (status 7), else the
    one whose rms grew most (status 5); (0, {}) when every curve shares the material."""
    m = len(data)
    amax = max(float(np.max(a)) for _, _, a in data)
    own = np.maximum([f.rms for f in singles], 1e-9 * amax)
    ratios = rms_k / own
    worst = int(np.argmax(ratios))
    if not (ratios[worst] > MAX_JOINT_RMS_RATIO and m > 1):
        return 0, {}
    if m > 2:
        others = [float(np.median(np.delete(own, k))) for k in range(m)]
        own_ratio = own / np.array(others)
        bad = int(np.argmax(own_ratio))
        if own_ratio[bad] > MAX_OWN_RMS_RATIO:
            return 7, dict(Fn=float(Fn[bad]), ratio=float(own_ratio[bad]))
    return 5, dict(Fn=float(Fn[worst]), ratio=float(ratios[worst]))


def fit_joint(curves, *, R, e0, fit_offset: bool = False, check_plausible: bool = True) -> JointFit:
    """Fit Ẽ and κ shared across loads to several indentation curves.

    Parameters
    ----------
    curves : sequence of (Fn, t, a)
        Load [N], times [s] and radii [m] of each curve; distinct loads.
    R, e0 : float
        Sphere radius and film thickness [m].
    fit_offset : bool
        Fit one loading-time offset per curve.
    check_plausible : bool
        Fail (status 6) when Ẽ, κ or a load's δ∞/e0, a0/R lie outside `PLAUSIBLE`.

    Returns
    -------
    JointFit
        Ẽ, κ with their standard errors and covariance, and the per-load τ, a0 (and t0)
        of the shared material; ``per_load`` is empty (`poroslide.api.fit_indentation`
        fills it). ``success=False`` with the reason in `status`/`message` when the fit ran
        but is not usable, e.g. the loads do not share one material (status 5 or 7).

    Raises
    ------
    ValueError
        For no curves, loads that are not distinct, a curve with fewer than 5 points or
        values that are not finite and > 0, or R, e0 that are not finite and > 0.
    FitError
        When the fit cannot be computed at all.

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        When the fit is usable but a load's τ is near an end of its sampled times or poorly
        known.

    See Also
    --------
    fit_load : one curve on its own.
    poroslide.api.fit_indentation : the same from a CSV file, with each curve's own fit.
    poroslide.synthetic.indentation_dataset : synthetic curves to try it on.

    Notes
    -----
    Starting values come from `fit_load` on each curve (geometric means of
    its Ẽ and κ), so the joint fit starts close to its optimum.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.material import Material
    >>> from poroslide.synthetic import indentation_dataset
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> d = indentation_dataset(gel, [0.03, 0.1, 0.3], np.geomspace(0.05, 200, 40), noise_a_m=0.2e-6, seed=3)
    >>> curves = []
    >>> for load_mN in np.unique(d["load_mN"]):  # the columns in SI units, load by load
    ...     k = d["load_mN"] == load_mN
    ...     curves.append((1e-3 * load_mN, d["t_s"][k], 1e-6 * d["a_um"][k]))
    >>> fit = fit_joint(curves, R=10e-3, e0=5e-6)
    >>> fit.success, f"{fit.E_tilde:.3e} ± {fit.E_tilde_se:.1e} Pa", f"{fit.kappa:.3e} ± {fit.kappa_se:.1e}"
    (True, '2.003e+07 ± 1.9e+04 Pa', '2.009e-17 ± 3.7e-20')
    """
    R, e0 = _checks.positive_scalar("R", R), _checks.positive_scalar("e0", e0)
    data = _check_curves(curves)
    singles = _single_fits(data, R, e0, fit_offset)
    E0 = np.exp(np.mean([np.log(f.E_tilde) for f in singles]))
    k0 = np.exp(np.mean([np.log(f.kappa) for f in singles]))
    m = len(data)
    Fn = np.array([d[0] for d in data])
    q0 = [np.log(t.min() - f.t0) for f, (_, t, _) in zip(singles, data, strict=True)] if fit_offset else []
    p0 = np.concatenate([[np.log(E0), np.log(k0)], q0])
    res = _least_squares(_joint_residuals(data, R, e0, Fn, fit_offset), p0)
    cov, dof = _covariance(res, 2 + (m if fit_offset else 0))
    E, kappa = float(np.exp(res.x[0])), float(np.exp(res.x[1]))
    a0, tau = _joint_scales(res.x, R, e0, Fn)
    var_ln_a0 = cov[0, 0] / 16
    var_ln_tau = 2.25 * cov[0, 0] + cov[1, 1] + 3 * cov[0, 1]
    sizes = np.cumsum([0] + [len(t) for _, t, _ in data])
    bounds = zip(sizes[:-1], sizes[1:], strict=True)
    rms_k = np.array([np.sqrt(np.mean(res.fun[i:j] ** 2)) for i, j in bounds])
    t0, t0_se = _joint_offsets(res.x, cov, data, fit_offset)
    where = [f"at Fn = {float(F)!r} N: " for F in Fn]
    status, message = _joint_health(res, cov, data, singles, a0, tau, rms_k, R, e0, where, (E, kappa),
                                    check_plausible)
    if status == 0:
        rel = np.broadcast_to(np.sqrt(var_ln_tau), (m,))
        for k, (_, t, _) in enumerate(data):
            _degraded(float(tau[k]), float(rel[k]), t, where[k], stacklevel=2)
    return JointFit(
        E_tilde=E,
        E_tilde_se=E * float(np.sqrt(cov[0, 0])),
        kappa=kappa,
        kappa_se=kappa * float(np.sqrt(cov[1, 1])),
        corr_E_kappa=float(cov[0, 1] / np.sqrt(cov[0, 0] * cov[1, 1])),
        Fn=Fn,
        tau=tau,
        tau_se=tau * np.sqrt(var_ln_tau),
        a0=a0,
        a0_se=a0 * np.sqrt(var_ln_a0),
        t0=np.asarray(t0, float),
        t0_se=np.asarray(t0_se, float),
        rms=float(np.sqrt(np.mean(res.fun**2))),
        rms_per_load=rms_k,
        dof=dof,
        status=status,
        _message=message,
        nfev=int(res.nfev),
        nit=int(res.njev or 0),
        cov=np.diag([E, kappa]) @ cov[:2, :2] @ np.diag([E, kappa]),
        cov_names=("E_tilde", "kappa"),
        R=R,
        e0=e0,
    )
