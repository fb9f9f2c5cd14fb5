"""J = ∫∫_D |P x| dA on the unit domain (the dissipation of MODEL §4), with its error bound.

P changes sign on the nodal line, which runs from the symmetry axis to ∂D at the polar angle θ_c
(`nodal_angle`). |P x| has a kink there, so J is split as ∫∫_D |x| P + 2 ∫∫_{D−} x P (D− = {P < 0}
in x < 0) and both parts are written as boundary integrals by Green's identities (`abs_moments`):
the first on ∂D, the second on the rear arc and the nodal line, found slice by slice
(`_first_zero`). `abs_moment_error` bounds the error from the fit's misfit, the quadrature and
the cuts dropped as noise at the end of the nodal line; `abs_moment_slices` integrates D− as an
area, the independent check of the tests.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import domain, quadrature
from .unit import RESIDUAL_SAFETY, ContactSolverError, UnitSolution, disk_part


def _radial_derivative(sol, th, grad=None):
    """∂P/∂r on ∂D at polar angles th (from ∇P there, if given)."""
    th = np.atleast_1d(np.asarray(th, dtype=float))
    e = np.exp(1j * th)
    gx, gy = sol.grad_P(domain.polar_radius(th, sol.zeta) * e) if grad is None else grad
    return gx * e.real + gy * e.imag


@lru_cache(maxsize=1)
def _nodal_scan_angles() -> np.ndarray:
    half = 0.5 * np.pi
    d = np.logspace(-15, np.log10(half) - 1e-9, 90)
    th = np.unique(np.concatenate([half - d[::-1], [half], half + d]))
    th = th[(th > 0) & (th < np.pi)]
    th.setflags(write=False)
    return th


def _nodal_scan_points(zeta: float) -> np.ndarray:
    th = _nodal_scan_angles()
    return domain.polar_radius(th, zeta) * np.exp(1j * th)


#: Tolerance of θ_c (`nodal_angle`): J moves by ≤ its rounding when θ_c moves by 1e-8 (measured
#: at ζ = 0.95, 0.8, 0.6, 0.45), so 1e-12 leaves a margin of 10⁴.
THETA_C_XTOL = 1e-12


def nodal_angle(sol, scan_grad=None) -> float | None:
    """Polar angle θ_c ∈ (0, π) where the nodal line of P (P = 0 inside) meets ∂D, upper half.

    On ∂D P = 0, so ∇P is normal there; the nodal line ends where the radial
    derivative of P on the boundary changes sign (negative on the front, where
    P > 0 inside; positive at the rear apex, where P < 0). None if no sign change.
    A scan graded toward the junction (`_nodal_scan_points`; `scan_grad` gives ∇P there if
    already evaluated) brackets it, Brent's method finds it to THETA_C_XTOL.
    """
    th = _nodal_scan_angles()
    gs = _radial_derivative(sol, th, scan_grad)
    k = np.nonzero((gs[:-1] < 0) & (gs[1:] >= 0))[0]
    if len(k) == 0:
        return None
    from scipy.optimize import brentq  # imported on first use: scipy.optimize costs ~0.15 s to import

    i = int(k[-1])
    return float(brentq(lambda t: float(_radial_derivative(sol, t)[0]), th[i], th[i + 1], xtol=THETA_C_XTOL,
                        rtol=4 * np.finfo(float).eps))


#: Bound on what the bracket of a cut may still change in one slice integral of
#: `abs_moment_slices` (absolute; J ≈ 0.15–0.26). In the contour form of `abs_moments` the cut
#: enters to first order: there this early stop moves J by ≤ 3e-17 (measured along the branch
#: against iterating every cut to a step of 1e-15).
CUT_TOLERANCE = 1e-18
#: Geometric samples (ratio 1/4) below the first even sample of a slice.
GEOMETRIC_SAMPLES = 12


def _first_zero(sol, a, b, n_samples, n_iter=60):
    """On segments z = a + u (b − a), u ∈ (0, 1], with P < 0 just after a: the first
    zero of P (u = 1 if P < 0 up to b). Vectorised safeguarded Newton–bisection on P(u)/u.

    A segment stops iterating when its step or its bracket [lo, hi] reaches 1e-15, or when
    the bracket can no longer move the slice integral of `abs_moment_slices` (|x P| ≤ |P| on the
    bracket, |P| ≤ |f| + |f'|(hi − lo), |x|, |b − a| ≤ 1): (|f| + |f'|(hi − lo))(hi − lo) ≤
    `CUT_TOLERANCE`. Slices that graze the end of the nodal line on ∂D, where two zeros
    nearly meet and P is at rounding level, stop by that test instead of iterating on noise.
    """
    d = b - a
    has, lo, hi, start = _bracket_first_zero(sol, a, d, n_samples)
    x = np.where(has, start, 1.0)
    idx = np.nonzero(has)[0]
    lo, hi = lo[idx], hi[idx]
    ui = start[idx]
    for _ in range(n_iter):
        if len(idx) == 0:
            break
        ai, di = a[idx], d[idx]
        z = ai + ui * di
        f, (gx, gy) = _P_and_grad(sol, z)
        df = gx * di.real + gy * di.imag
        neg = f < 0
        lo, hi = np.where(neg, ui, lo), np.where(neg, hi, ui)
        with np.errstate(divide="ignore", invalid="ignore"):
            # Newton on P(u)/u: P = 0 at u = 0 (the boundary), and where the cut u₀ is close to
            # it, P ≈ c u (u − u₀) makes plain Newton halve its distance per step
            step = ui - f * ui / (df * ui - f)
        ok = np.isfinite(step) & (step >= lo) & (step <= hi)
        new = np.where(ok, step, 0.5 * (lo + hi))
        width = hi - lo
        done = ((np.abs(new - ui) <= 1e-15) | (width <= 1e-15)
                | ((np.abs(f) + np.abs(df) * width) * width <= CUT_TOLERANCE))
        x[idx] = new
        keep = ~done
        idx, lo, hi, ui = idx[keep], lo[keep], hi[keep], new[keep]
    return x


def _bracket_first_zero(sol, a, d, n_samples):
    """The start of `_first_zero`: n_samples even samples per segment bracket its first zero of P
    (geometric ones below the first sample where P ≥ 0 there already); returns (has a zero,
    lo, hi, start), the start being the secant of P(u)/u through the bracket (its midpoint
    where that fails or lo = 0)."""
    u = np.linspace(0, 1, n_samples + 1)[1:]
    Ps = sol.P(a[:, None] + u[None, :] * d[:, None])
    pos = Ps >= 0
    has = pos.any(axis=1)
    k = np.argmax(pos, axis=1)
    lo = np.where(k > 0, u[np.maximum(k - 1, 0)], 0.0)
    hi = np.where(has, u[k], 1.0)
    # start: the secant of P(u)/u through the bracketing samples (the midpoint where lo = 0)
    rows = np.arange(len(a))
    g_lo = Ps[rows, np.maximum(k - 1, 0)] / np.where(k > 0, lo, 1.0)
    g_hi = Ps[rows, k] / hi
    with np.errstate(divide="ignore", invalid="ignore"):
        start = lo + (hi - lo) * g_lo / (g_lo - g_hi)
    start = np.where((k > 0) & np.isfinite(start) & (start > lo) & (start < hi), start, 0.5 * (lo + hi))
    first = np.nonzero(has & (k == 0))[0]
    if len(first):
        # P ≥ 0 from the first sample on: the zero lies in (0, u[0]), often very close to 0
        # (slices near the end of the nodal line). Geometric samples down from u[0] find the
        # largest one with P < 0, which brackets it within a factor 4.
        ug = u[0] * 0.25 ** np.arange(1, GEOMETRIC_SAMPLES + 1)
        neg = sol.P(a[first, None] + ug[None, :] * d[first, None]) < 0
        j = np.argmax(neg, axis=1)
        found = neg.any(axis=1)
        lo[first] = np.where(found, ug[j], 0.0)
        hi[first] = np.where(found, np.where(j > 0, ug[np.maximum(j - 1, 0)], u[0]), ug[-1])
        start[first] = 0.5 * (lo[first] + hi[first])
    return has, lo, hi, start


#: Gauss points per panel of the |P x| rule (`abs_moments`, and `abs_moment_slices`, which
#: checks it), and of the coarser rule for its error estimate.
J_NODES, J_NODES_CHECK = 14, 12
#: Largest flux of one cut of `abs_moments` that may be dropped as rounding at the end of the
#: nodal line, for a fit whose misfit is at rounding level (measured along the branch at rtol
#: 1e-8 … 1e-13: ≤ 2e-15; the sum dropped goes into `err_J`). For coarser fits see `NOISE_MISFIT`.
NOISE_FLUX = 1e-14
#: The same threshold in units of the misfit bound η' = RESIDUAL_SAFETY·η (`_noise_flux`). Within
#: δ ~ √(η/|∇²P|) of the end of the nodal line the fit's misfit decides the sign of P; a cut there
#: has |∇P| ≲ √(η|∇²P|) and, on the rule graded toward y_c, a weight ≲ δ, so its flux
#: (2/3) wy |x|³ |∇P| is O(η) whatever the curvature. Measured on 60 Pe from 1 + 1e-5 to 1e12 at
#: 23 rtol from 1e-2 to 1e-13 (both rules; misfit up to 3e-7): the largest dropped cut is 0.35 η'
#: (≤ 0.04 η' among the 367 cases where it exceeds NOISE_FLUX), the sum per rule ≤ 0.74 η'. With
#: NOISE_FLUX alone, 34, 18 and 6 of 63 contacts at rtol 1e-2, 1e-4, 1e-6 raised from J.
NOISE_MISFIT = 1.0


def _whole_moment_polar(sol, n: int = J_NODES) -> float:
    """∫∫_D |x| P dA by a polar Gauss rule split at θ = π/2, where |x| has its kink, graded
    toward the junctions in θ and toward the boundary in r (about 40 000 points at n = 14):
    the independent check of `_whole_moment` (tests)."""
    zeta = sol.zeta
    half = 0.5 * np.pi
    g, wt = quadrature.panel_rule(quadrature.graded_panels(half, grading=0.15, smallest=1e-9), n)
    th, wt = np.concatenate([g, np.pi - g]), np.concatenate([wt, wt])
    rho = domain.polar_radius(th, zeta)
    g, wr = quadrature.panel_rule(quadrature.graded_panels(1.0, grading=0.15, smallest=1e-5), n)
    r = rho[:, None] * g[None, :]
    zz = r * np.exp(1j * th)[:, None]
    w = wt[:, None] * rho[:, None] * wr[None, :] * r
    return 2.0 * float(np.sum(w * np.abs(zz.real) * sol.P(zz)))


def _whole_moment_nodes(zeta: float, n: int):
    """Upper-half nodes and dz-weights of `_whole_moment`'s rule."""
    z, dz = quadrature.boundary_rule(zeta, n)
    up = z.imag > 0
    return z[up], dz[up]


def _whole_moment(sol, n: int = quadrature.NODES_PER_PANEL, values=None) -> float:
    """∫∫_D |x| P dA with P = −x|s|² + h, h harmonic, as a boundary integral.

    The polynomial part is exact: −∫∫ x|x||s|² dA = −π/12 + πζ³(3ζ² + 1)/48. For h, Green's
    second identity with ψ = |x|³/6 (Δψ = |x|, ψ ∈ C²) gives
    ∫∫ |x| h dA = ∮ (h ∂ₙψ − ψ ∂ₙh) ds, with ∂ₙψ ds = (x|x|/2) Im dz and
    ∂ₙh ds = hₓ Im dz − h_y Re dz, on `quadrature.boundary_rule(ζ, n)` (graded toward the
    junctions, where the weight |x|³ also vanishes). h and ∇h come from P and ∇P (any
    solution with `P` and `grad_P`; `values` = (P, (P_x, P_y)) at `_whole_moment_nodes` if
    already evaluated); the rule's lower half mirrors the upper half (h even in y).
    """
    zeta = sol.zeta
    poly = -np.pi / 12.0 + np.pi * zeta**3 * (3.0 * zeta**2 + 1.0) / 48.0
    z, dz = _whole_moment_nodes(zeta, n)
    x, y = z.real, z.imag
    if values is None:
        fit = getattr(sol, "fit", None)
        if fit is not None and n == quadrature.NODES_PER_PANEL and fit.boundary_f is not None:
            Pz = disk_part(z) + fit.boundary_f.real  # the fit kept f at these nodes
        else:
            Pz = sol.P(z)
        gx, gy = sol.grad_P(z)
    else:
        Pz, (gx, gy) = values
    h = Pz + x * (x * x + y * y)
    hx, hy = gx + 3.0 * x * x + y * y, gy + 2.0 * x * y
    ax = np.abs(x)
    integrand = h * (0.5 * x * ax) * dz.imag - (ax**3 / 6.0) * (hx * dz.imag - hy * dz.real)
    return float(poly + 2.0 * np.sum(integrand))


def _P_and_grad(sol, z):
    if hasattr(sol, "P_and_grad"):
        return sol.P_and_grad(z)
    return sol.P(z), sol.grad_P(z)


@lru_cache(maxsize=8)
def _unit_graded_rule(n: int):
    """Gauss rule of n points per panel on [0, 1], panels graded toward 1 (ratio 0.15, smallest
    1e-9): scaled to [0, L] for the y- and t-rules of `abs_moments` (read-only; cached)."""
    g, w = quadrature.panel_rule(quadrature.graded_panels(1.0, grading=0.15, smallest=1e-9), n)
    g.setflags(write=False)
    w.setflags(write=False)
    return g, w


def _theta_c(sol) -> float | None:
    return sol.theta_c if isinstance(sol, UnitSolution) else nodal_angle(sol)


def _nodal_height(zeta: float, tc: float | None) -> float:
    """y_c, the height where the nodal line of P meets ∂D (polar angle θ_c). With ζ so close to 1
    that θ_c is within the scan's 1e-10 of π/2 (or not found), 1: D− is the rear half up to the
    junction (the slices find the nodal line next to x = 0)."""
    if tc is None or tc <= 0.5 * np.pi:
        return 1.0
    return float(min(domain.polar_radius(tc, zeta) * np.sin(tc), 1.0))


def _noise_flux(sol) -> float:
    """Largest flux of one cut that `abs_moments` may drop as noise: NOISE_FLUX, or NOISE_MISFIT
    times the misfit bound η' = RESIDUAL_SAFETY·η of a coarser fit."""
    return max(NOISE_FLUX, NOISE_MISFIT * RESIDUAL_SAFETY * float(getattr(sol, "residual", 0.0)))


def _abs_moment(sol, n: int = J_NODES, n_samples: int = 8) -> float:
    """∫∫_D |P x| dA by the rule of n Gauss points per panel (`abs_moments`)."""
    return abs_moments(sol, (n,), n_samples)[0][0]


def abs_moments(sol, ns=(J_NODES,), n_samples: int = 8) -> list[tuple[float, float]]:
    """∫∫_D |P x| dA = ∫∫_D |x| P dA + 2 ∫∫_{D−} x P dA, D− = {P < 0} (in x < 0), as boundary
    integrals only, by one rule of n Gauss points per panel for each n in `ns`; the rules share
    one root find and one evaluation of ∇P.

    ∫∫_D |x| P dA is `_whole_moment` (panels of n − 2 points: at 12, the nodes where the fit
    kept f). D− lies between the rear boundary and the nodal line of
    P, which meets ∂D at polar angle θ_c (`nodal_angle`, height y_c; rear-arc parameter
    t_c = π − arcsin y_c). P = 0 on all of ∂D− and ΔP = −8x, so Green's second identity with
    ψ = x³/6 (Δψ = x) and Green's theorem for ∫∫ x⁴ dA = ∮ x⁵/5 dy give

        ∫∫_{D−} x P dA = −(4/15) ∮ x⁵ dy − (1/6) ∮ x³ ∂ₙP ds + ∮ P ∂ₙψ ds   (∂D− counterclockwise),

    twice the upper half's part by symmetry. The last term, ∮ P (x²/2) dy, vanishes for the
    exact P; it is kept so that the rule integrates the fitted P (whose misfit on ∂D is up to
    ~1e-13 at rtol 1e-10, 3e-7 at rtol 1e-2), not a slightly different function. Returns
    (J, dropped) per rule, `dropped` bounding the flux of cuts left out as noise (`_noise_flux`;
    see the code). On the rear arc, t from t_c to π, ∂ₙP ds = P_x Im dz − P_y Re dz. The nodal
    line x = x_c(y), 0 ≤ y ≤ y_c, is found slice
    by slice (`_first_zero`, Gauss panels graded toward y_c); there dx = −(P_y/P_x) dy, so
    ∂ₙP ds = |∇P|²/P_x dy. Where a slice has no zero (P < 0 up to x = 0, ζ close to 1) the
    contour runs along x = 0, where ψ and ∂ₙψ vanish: it adds nothing. `abs_moment_slices`,
    which integrates D− as an area, is the independent check.
    """
    zeta = sol.zeta
    wholes = _whole_moments(sol, ns)
    yc = _nodal_height(zeta, _theta_c(sol))
    rules, a, zr = _contour_rules(zeta, yc, ns)
    b = 1j * a.imag
    cut = _first_zero(sol, a, b, n_samples)
    zc = np.where(cut >= 1.0, b, a + cut * (b - a))
    Ps, (gx, gy) = _P_and_grad(sol, np.concatenate([zc] + zr))
    noise = _noise_flux(sol)
    out, i, j = [], 0, len(zc)
    for whole, (ny, wy, nt, t, ws), zt in zip(wholes, rules, zr, strict=True):
        cuts = (zc[i : i + ny], Ps[i : i + ny], gx[i : i + ny], gy[i : i + ny])
        arc = (zt, Ps[j : j + nt], gx[j : j + nt], gy[j : j + nt], t, ws)
        neg, dropped = _negative_part(zeta, wy, cuts, arc, noise)
        out.append((float(whole + 2.0 * neg), dropped))
        i, j = i + ny, j + nt
    return out


def _whole_moments(sol, ns) -> list[float]:
    """`_whole_moment` for each rule of `abs_moments`, from one evaluation of P and ∇P (which also
    gives the scan of θ_c, filling the solution's cached `theta_c` if it is not known yet)."""
    zeta = sol.zeta
    nodes = [_whole_moment_nodes(zeta, n - 2)[0] for n in ns]
    need_tc = isinstance(sol, UnitSolution) and "theta_c" not in sol.__dict__
    pts = nodes + ([_nodal_scan_points(zeta)] if need_tc else [])
    Pv, (Gx, Gy) = _P_and_grad(sol, np.concatenate(pts))
    cuts = np.cumsum([0] + [len(z) for z in pts])
    values = [(Pv[a:b], (Gx[a:b], Gy[a:b])) for a, b in zip(cuts[:-1], cuts[1:], strict=True)]
    if need_tc:  # fill the cached property from this evaluation's scan
        sol.__dict__["theta_c"] = nodal_angle(sol, scan_grad=values[-1][1])
    # strict=False: `values` ends with the θ_c scan when it was evaluated here
    return [_whole_moment(sol, n - 2, v) for n, v in zip(ns, values, strict=False)]


def _contour_rules(zeta: float, yc: float, ns):
    """Per rule of `abs_moments`: (slices, their weights, arc points, t, arc weights) as
    (ny, wy, nt, t, ws); the slices' starts on the rear boundary (all rules, concatenated); the
    rear-arc points from the apex to the end of the nodal line (a list, one array per rule)."""
    length_t = np.arcsin(yc)  # π − t_c
    rules, a, zr = [], [], []
    for n in ns:
        u, w = _unit_graded_rule(n)
        g, wy = yc * u, yc * w  # slices 0 ≤ y ≤ y_c, graded toward y_c
        t, ws = np.pi - length_t * u, length_t * w  # rear arc t_c ≤ t ≤ π, graded toward t_c
        rules.append((len(g), wy, len(t), t, ws))
        a.append(-zeta * np.sqrt(np.maximum(1.0 - g * g, 0.0)) + 1j * g)
        zr.append(domain.rear_arc(t, zeta))
    return rules, np.concatenate(a), zr


def _negative_part(zeta: float, wy, cuts, arc, noise: float) -> tuple[float, float]:
    """∫∫_{D−} x P dA (upper half, doubled) by the contour form of `abs_moments` for one rule, and
    the flux of the cuts dropped as noise. `cuts` = (points, P, P_x, P_y) on the nodal line,
    `arc` = (points, P, P_x, P_y, t, weights) on the rear arc."""
    zc, Pc, px, py = cuts
    zt, Pa, qx, qy, t, ws = arc
    xc = zc.real
    grad2 = px * px + py * py
    on_line = xc < 0
    # Near the end of the nodal line ∇P → 0 and the sign of P is decided by the fit's misfit
    # (within ~√η of it): there the cuts are noise and P_x may come out ≤ 0. Such a cut's
    # flux, about (2/3) wy |x|³ |∇P| in J, is dropped and added to `dropped`; larger ones
    # (above `_noise_flux`) mean the cut does not cross from P < 0 to P > 0.
    drop = on_line & ~(px > 0)
    size = (2.0 / 3.0) * wy * np.abs(xc) ** 3 * np.sqrt(grad2)
    if (drop & (size > noise)).any():
        k = int(np.argmax(drop & (size > noise)))
        raise ContactSolverError(
            f"nodal line of P not crossed from P < 0 to P > 0 at y={zc[k].imag!r} "
            f"(dP/dx={px[k]!r}) for zeta={zeta!r}: J's contour form does not apply"
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        flux = np.where(on_line & ~drop, grad2 / px, 0.0)
    dz = (-zeta * np.sin(t) + 1j * np.cos(t)) * ws  # dz/dt dt, t increasing toward the apex
    x = zt.real
    x5 = np.sum(wy * xc**5) + np.sum(x**5 * dz.imag)
    x3_flux = np.sum(wy * xc**3 * flux) + np.sum(x**3 * (qx * dz.imag - qy * dz.real))
    # ∮ P ∂ₙψ ds, zero for the exact P: the fit's misfit on the arc and the cuts' residue
    p_term = np.sum(wy * Pc * xc**2) + np.sum(Pa * x**2 * dz.imag)
    neg = 2.0 * (-(4.0 / 15.0) * x5 + 0.5 * p_term - x3_flux / 6.0)
    return neg, float(np.sum(size[drop]))


#: Rounding floor of J's rule (relative, in units of 2⁻⁵²). Next to the disk the misfit term of
#: `abs_moment_error` vanishes with 1 − ζ and both rules agree to the last bits, so without a floor
#: the bound fell to 0–1 ulp while J was up to 8.6 ulps of J off the expansion
#: π/12 + J_eps ε + J_eps2 ε² (exact to ~1e-22 there); measured at 80 values of 1 − ζ from 1e-13
#: to 3e-8 at the resolutions of rtol 1e-2 and 1e-10 (before the floor: 31 % of them outside the
#: bound). Along the rest of the branch the misfit term (η ≥ 5e-16) is larger.
ROUNDING_J = 16 * 2.0**-52


def abs_moment_error(sol, J: float, J_check: float, dropped: float = 0.0) -> float:
    """Bound on |J − ∫∫|P_exact x|| (absolute): the misfit η' times ∫∫_D |x| dA = (2/3)(1 + ζ²)
    (maximum principle), plus the difference to a coarser rule (quadrature; `J_check`, the rule
    of J_NODES_CHECK points), the flux J's rule left out as noise (`dropped`, from
    `abs_moments`) and the rounding of the rule (ROUNDING_J·|J|)."""
    misfit = RESIDUAL_SAFETY * sol.residual * (2.0 / 3.0) * (1.0 + sol.zeta**2)
    return misfit + abs(J - J_check) + dropped + ROUNDING_J * abs(J)


def abs_moment_slices(sol, n: int = J_NODES, n_samples: int = 16) -> float:
    """∫∫_D |P x| dA with D− integrated as an area, in slices: the independent check of
    `_abs_moment` (tests, benchmarks), and the rule it replaced (measured: 1.5 times the cost of
    one rule of `abs_moments`; the area rule needs P on every slice, the contour form only at
    the cuts).

    ∫∫_D |P x| dA = ∫∫_D |x| P dA + 2 ∫∫_{D−} x P dA, D− = {P < 0} (in x < 0).

    The first integral is a boundary integral (`_whole_moment`, Gauss panels of n − 2 points;
    `_whole_moment_polar` is its check). D− lies between
    the rear boundary and the nodal line of P, which meets ∂D at polar angle θ_c
    (`nodal_angle`, height y_c): it is integrated in horizontal slices
    0 ≤ y ≤ y_c (Gauss panels graded toward y_c), each slice from the boundary to
    the first zero of P (Newton), so no kink of |P| lies inside a panel.
    """
    zeta = sol.zeta
    whole = _whole_moment(sol, n - 2)
    tc = _theta_c(sol)
    yc = _nodal_height(zeta, tc)
    u, w = _unit_graded_rule(n)
    g, wy = yc * u, yc * w
    xb = -zeta * np.sqrt(np.maximum(1.0 - g * g, 0.0))
    a = xb + 1j * g
    b = 0.0 + 1j * g
    cut = _first_zero(sol, a, b, n_samples)
    gx, wx = quadrature.panel_rule(np.linspace(0.0, 1.0, 3), n)
    width = (cut * (b - a).real)[:, None]
    x = xb[:, None] + width * gx[None, :]
    zs = x + 1j * g[:, None]
    neg = 2.0 * float(np.sum(wy[:, None] * width * wx[None, :] * x * sol.P(zs)))
    return whole + 2.0 * neg
