"""The hard cases of the report: what the code returns, or raises, at the edges of its range."""

from __future__ import annotations

import numpy as np
import pandas as pd

from poroslide import paper
from poroslide.contact import ContactSolverError, contact_at_peclet, contact_at_zeta, trace_branch, zeta_limit
from poroslide.fitting import fit_load
from poroslide.indentation import contact_radius, depth_deficit, depth_fraction, static_scales


def _contact_rows():
    rows = []
    for label, call in [
        ("Pe = 1 + 1e-9", lambda: contact_at_peclet(1 + 1e-9)),
        ("Pe = 1 + 1e-5", lambda: contact_at_peclet(1 + 1e-5)),
        ("Pe = 1e3", lambda: contact_at_peclet(1e3)),
        ("Pe = 1e4", lambda: contact_at_peclet(1e4)),
        ("Pe = 1e6", lambda: contact_at_peclet(1e6)),
        ("Pe = 1e9, rtol = 1e-8", lambda: contact_at_peclet(1e9, rtol=1e-8)),
        ("Pe = 1e12 = PE_MAX (ζ − ζ∞ ≈ 6e-5)", lambda: contact_at_peclet(1e12)),
        ("Pe = 2e12 (above PE_MAX)", lambda: contact_at_peclet(2e12)),
        ("Pe = 10**81.5", lambda: contact_at_peclet(10**81.5)),
        ("trace_branch(1e12, 8): last point", lambda: trace_branch(1e12, 8, rtol=1e-6)[-1]),
        ("ζ = 1 − 2⁻⁵³", lambda: contact_at_zeta(1 - 2**-53)),
        ("ζ = ζ∞ + 1e-3", lambda: contact_at_zeta(zeta_limit() + 1e-3)),
        ("ζ = ζ∞ − 0.01", lambda: contact_at_zeta(zeta_limit() - 0.01)),
        ("Pe = 0", lambda: contact_at_peclet(0.0)),
        ("Pe = '50' (a string)", lambda: contact_at_peclet("50")),
    ]:
        try:
            r = call()
            value = f"ζ = {_shown(r.zeta)}, ā = {_shown(r.abar)}, Pe = {_shown(r.pe)}"
            rows.append(dict(case=label, value=value,
                             estimated_error=r.error, success=r.success, outcome=r.message))
        except (ContactSolverError, ValueError, TypeError) as exc:
            rows.append(dict(case=label, value="", estimated_error=np.nan, success=False,
                             outcome=f"{type(exc).__name__}: {exc}"))
    return rows


def _shown(x: float) -> str:
    """`x` as a reader needs it: four significant digits, and within 1e-4 of 1 (not 1 itself), as
    1 ± its distance from 1 (2 digits), which four digits of x itself would round away."""
    gap = 1.0 - float(x)
    if gap != 0 and abs(gap) < 1e-4:
        return f"1 {'−' if gap > 0 else '+'} {abs(gap):.2g}"
    return f"{float(x):.4g}"


def _fit_rows(R, e0, E, kappa, Fn):
    rows = []
    sc = static_scales(R, e0, E, kappa, Fn)
    t = np.geomspace(0.01 * float(sc.tau), 100 * float(sc.tau), 60)
    a = contact_radius(t, sc)
    rng = np.random.default_rng(0)
    for label, tt, aa in [
        ("fit, noise-free data", t, a),
        ("fit, 10% noise on a", t, a * (1 + 0.1 * rng.standard_normal(a.shape))),
        ("fit, 5 points", t[::12][:5], a[::12][:5]),
        ("fit, 4 points", t[:4], a[:4]),
    ]:
        try:
            f = fit_load(tt, aa, R=R, e0=e0, Fn=Fn)
            rows.append(dict(case=label, value=f"τ/τ_true − 1 = {f.tau / float(sc.tau) - 1:.2e}, "
                                               f"Ẽ/Ẽ_true − 1 = {f.E_tilde / E - 1:.2e}",
                             estimated_error=f.tau_se / f.tau, success=f.success, outcome=f.message))
        except ValueError as exc:
            rows.append(dict(case=label, value="", estimated_error=np.nan, success=False,
                             outcome=f"{type(exc).__name__}: {exc}"))
    return rows


def _creep_rows():
    import mpmath as mp

    rows = []
    for s in (1e-12, 1e-3, 1.0, 30.0, 300.0, 354.0, 1e3):
        with mp.workdps(50):
            x = mp.findroot(lambda x, s=s: x - mp.tanh(x) - mp.mpf(s),
                            mp.cbrt(3 * mp.mpf(s)) if s < 1 else mp.mpf(s) + 1)
            u_ref, d_ref = float(mp.tanh(x)), float(2 / (1 + mp.exp(2 * x)))
        u, d = float(depth_fraction(s)), float(depth_deficit(s))
        err = max(abs(u - u_ref) / u_ref, abs(d - d_ref) / d_ref if d_ref > 0 else abs(d))
        rows.append(dict(case=f"creep inversion, t/τ = {s:g}", value=f"u = {_shown(u)}, 1 − u = {d:.6g}",
                         estimated_error=err, success=bool(np.isfinite(u) and d >= 0),
                         outcome="relative error against mpmath (50 digits)"))
    return rows


def hard_cases(*, R=paper.R, e0=paper.E0, E_tilde=paper.E_TILDE, kappa=paper.KAPPA,
               Fn=paper.LOADS[1]) -> pd.DataFrame:
    """One row per hard case: case, value, estimated_error, success, outcome (message or exception).

    The fit cases use the material R, e0, Ẽ, κ at load Fn [N] (the paper's by default; the workflow
    passes its config's material and middle load).
    """
    return pd.DataFrame(_contact_rows() + _fit_rows(R, e0, E_tilde, kappa, Fn) + _creep_rows())
