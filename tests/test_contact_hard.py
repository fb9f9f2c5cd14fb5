"""The Pe > 1 branch at its edges: Pe → 1, Pe → PE_MAX, ζ∞, the shipped guide, J, input types.

The sweeps over the whole range are marked slow; the default run checks one
point of each kind.
"""

import time

import numpy as np
import pytest

import poroslide
from poroslide.contact import ContactSolverError, contact_at_zeta, guide, trace_branch, zeta_limit
from poroslide.contact.branch import PE_MAX
from poroslide.contact.dissipation import abs_moment_slices
from poroslide.friction import friction_ratio, friction_ratio_error

# ---- ζ∞ by its defining condition ----------------------------------------------------------

def test_zeta_inf_is_the_root_of_the_apex_condition_to_12_digits():
    """∂P/∂x at the rear apex changes sign across the stored ζ∞ at two resolutions, and the
    roots found at resolutions 40, 48, 56 (shipped with the guide) agree to 1e-14."""
    zi = zeta_limit()
    for n in (40, 48):
        assert guide.apex_slope(zi - 1e-12, n) > 0 > guide.apex_slope(zi + 1e-12, n)
    roots = np.array(list(guide.load().zeta_inf_check.values()))
    assert np.ptp(roots) < 1e-14
    assert f"{zi:.12f}" == "0.391530144779"


def test_below_zeta_inf_there_is_no_contact_and_above_min_P_is_negative():
    zi = zeta_limit()
    with pytest.raises(ContactSolverError, match="zeta_inf"):
        contact_at_zeta(zi - 1e-6)
    r = contact_at_zeta(zi + 1e-3)
    assert r.unit.P_min < 0 and r.unit.x_min + r.zeta < 2e-3  # the minimiser is at the apex


# ---- the shipped guide -------------------------------------------------------------------

#: the guide's value columns, each with its error-bound column and its column in `node_rows`
CHECKED = (("x", "x_err", 1), ("dx_dq", "dx_dq_err", 2), ("y", "y_err", 3), ("dy_dq", "dy_dq_err", 4),
           ("lna", "lna_err", 5))


def _off_bound(fresh, ferr, g, idx):
    """{column: |fresh − shipped| / (bound_fresh + bound_shipped)} at the nodes idx: ≤ 1 means the two
    agree within their own error bounds (rounding of the last digit of a value: 4 ulp)."""
    out = {}
    for col, ecol, k in CHECKED:
        shipped = getattr(g, col)[idx]
        bound = (ferr[:, CHECKED.index((col, ecol, k))] + getattr(g, ecol)[idx]
                 + 4 * np.spacing(np.abs(shipped)))
        out[col] = np.abs(fresh[:, k] - shipped) / bound
    return out


def _guide_nodes_sample(g):
    """Nodes where the guide is hardest to reproduce: next to the disk (Pe − 1 ~ 1e-6 and 1e-5), the
    middle, and next to ζ∞ (Pe ~ 1e12)."""
    return np.array([3, 25, len(g.q) // 2, len(g.q) - 4])


def test_shipped_guide_matches_a_fresh_computation_within_its_bounds():
    """Each value and slope of a fresh computation is within the sum of its own bound and the shipped
    one's (the guide stores x_err … lna_err): what another CPU or BLAS kernel computes must pass too."""
    g = guide.load()
    idx = _guide_nodes_sample(g)
    fresh, ferr = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False, errors=True)
    for col, ratio in _off_bound(fresh, ferr, g, idx).items():
        assert (ratio <= 1).all(), (col, ratio)


def test_the_guide_check_fails_for_a_few_times_its_bound():
    """The bound is tight enough to mean something: moving a shipped value by 3 times the sum of the
    bounds fails the check, at every sampled node and column."""
    g = guide.load()
    idx = _guide_nodes_sample(g)
    fresh, ferr = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False, errors=True)
    for col, ecol, k in CHECKED:
        j = CHECKED.index((col, ecol, k))
        moved = fresh.copy()
        moved[:, k] += 3 * (ferr[:, j] + getattr(g, ecol)[idx] + 4 * np.spacing(np.abs(fresh[:, k])))
        assert (_off_bound(moved, ferr, g, idx)[col] > 1).all(), col


def test_equally_valid_solves_agree_within_their_bounds(monkeypatch):
    """What another CPU does, by other means: resolution 46 and 48 instead of 40, LAPACK's gelsd in
    place of gelsy, one more fitting sample per arc. Next to the disk (q = −14.2, −12.0) and next to ζ∞
    (q = 9.5) every variant stays within the bounds of the shipped guide (measured: identical bits
    next to the disk, ≤ 8 % of the bound elsewhere)."""
    import scipy.linalg

    from poroslide.contact import lightning
    from poroslide.contact.lightning import Resolution

    g = guide.load()
    idx = np.array([3, 25, len(g.q) - 11])
    variants = [dict(resolution=Resolution(46, 46)), dict(resolution=Resolution(48, 48))]
    for kw in variants:
        fresh, ferr = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False, errors=True, **kw)
        for col, ratio in _off_bound(fresh, ferr, g, idx).items():
            assert (ratio <= 1).all(), (kw, col, ratio)
    lstsq = scipy.linalg.lstsq
    monkeypatch.setattr(scipy.linalg, "lstsq", lambda A, b, lapack_driver=None, check_finite=False:
                        lstsq(A, b, lapack_driver="gelsd", check_finite=False))
    fresh, ferr = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False, errors=True)
    for col, ratio in _off_bound(fresh, ferr, g, idx).items():
        assert (ratio <= 1).all(), ("gelsd", col, ratio)
    monkeypatch.setattr(scipy.linalg, "lstsq", lstsq)
    samples = lightning.uniform_samples
    monkeypatch.setattr(lightning, "uniform_samples", lambda degree: samples(degree) + 1)
    fresh, ferr = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False, errors=True)
    for col, ratio in _off_bound(fresh, ferr, g, idx).items():
        assert (ratio <= 1).all(), ("one more sample", col, ratio)


@pytest.mark.slow
def test_shipped_guide_matches_a_fresh_computation_everywhere():
    g = guide.load()
    idx = np.arange(len(g.q))
    fresh, ferr = guide.node_rows(g.q, g.zeta_inf, errors=True)
    for col, ratio in _off_bound(fresh, ferr, g, idx).items():
        assert (ratio <= 1).all(), (col, np.nonzero(ratio > 1)[0], ratio.max())
    assert (np.abs(fresh[:, 7] - g.lnJ) <= ferr[:, 5] + g.lnJ_err).all()


def test_guide_nodes_next_to_the_disk_follow_the_expansion():
    """Below Pe − 1 ≈ 1e-5 the nodes are the expansion Pe − 1 = 2w + c_pe w² + c_pe3 w³ at the node's
    own q, within the node's bound (the w⁴ term is below 1e-22 there), and dx/dq = d ln(Pe − 1)/dq."""
    g = guide.load()
    low = g.x < np.log(1e-5)
    w = guide.q_to_w(g.q[low], g.w_inf)
    pe1 = 2 * w + g.c_pe * w**2 + g.c_pe3 * w**3
    assert (np.abs(g.x[low] - np.log(pe1)) <= g.x_err[low]).all()
    slope = (2 + 2 * g.c_pe * w + 3 * g.c_pe3 * w**2) * w / pe1 * guide.dlnw_dq(g.q[low])
    assert (np.abs(g.dx_dq[low] - slope) <= g.dx_dq_err[low]).all()


def test_guide_start_is_close_enough_for_one_solve():
    """Between the nodes, the polished start lands within the root find's tolerance (|Δq| ~ 1e-13),
    so the first unit solve is the answer; a perturbed start still converges, in more solves."""
    for pe in (1.1, 2.0, 10.0, 50.0, 1e3):
        r = poroslide.contact_at_peclet(pe)
        assert r.success and r.nfev == 1
        assert poroslide.contact_at_velocity(r.vbar).nfev == 1


def test_guide_interpolants_are_scipys():
    """The guide's numpy interpolants (so that importing the package skips scipy.interpolate) are
    scipy's cubic Hermite and not-a-knot cubic splines through the same table."""
    from scipy.interpolate import CubicHermiteSpline, CubicSpline

    g = guide.load()
    q = np.linspace(g.q[0], g.q[-1], 777)
    lnJ, x = CubicSpline(g.q, g.lnJ), CubicHermiteSpline(g.q, g.x, g.dx_dq)
    np.testing.assert_allclose([g.dlnJ(v) for v in q], lnJ(q, 1), rtol=1e-12, atol=1e-13)
    value = 1.0 + np.exp(x(q))
    np.testing.assert_allclose([g.slope(v, 0) for v in q], x(q, 1) * (value - 1.0) / value, rtol=1e-12,
                               atol=1e-13)
    t = np.linspace(g.x[0], g.x[-1], 555)
    np.testing.assert_allclose([guide._hermite(g.x, g.q, 1.0 / g.dx_dq, v)[0] for v in t],
                               CubicHermiteSpline(g.x, g.q, 1.0 / g.dx_dq)(t), rtol=1e-13, atol=1e-13)


# ---- the whole range ---------------------------------------------------------------------

def _check_against_tighter(rs, refs):
    for r, ref in zip(rs, refs, strict=True):
        if not r.success:
            assert r.error > 0 and r.message
            continue
        for f in ("abar", "zeta", "pe", "vbar", "V"):
            diff = abs(getattr(r, f) - getattr(ref, f)) / abs(getattr(ref, f))
            assert diff <= r.errors[f] + ref.errors[f] + 1e-15, (r.pe, f, diff, r.errors[f])


def _sweep(pes, rtol):
    rs, times = [], []
    for pe in pes:
        t = time.perf_counter()
        rs.append(poroslide.contact_at_peclet(pe, rtol=rtol))
        times.append(time.perf_counter() - t)
    return rs, times


def test_edges_of_the_range_default_run():
    pes = [1 + 1e-12, 1 + 1e-6, 1.1, 1e3, 1e6, 1e9, 1e12]
    rs, times = _sweep(pes, 1e-8)
    refs, _ = _sweep(pes, 1e-13)
    _check_against_tighter(rs, refs)
    assert max(times) < 5.0
    zeta = [r.zeta for r in rs]
    assert all(np.diff(zeta) < 0) and all(z > zeta_limit() for z in zeta)
    assert rs[-1].status == 1 and not rs[-1].success  # 1e12: the bound says rtol is out of reach


@pytest.mark.slow
def test_sweep_from_one_to_pe_max_is_bounded_monotone_and_honest():
    pes = np.concatenate([1 + np.geomspace(1e-12, 1e-2, 11), np.geomspace(1.02, PE_MAX, 50)])
    for rtol in (1e-6, 1e-10):
        rs, times = _sweep(pes, rtol)
        refs, _ = _sweep(pes, 1e-13)
        _check_against_tighter(rs, refs)
        assert max(times) < 10.0
        ok = [r for r in rs if r.success]
        for f, sign in (("zeta", -1), ("abar", -1), ("pe", 1)):
            v = np.array([getattr(r, f) for r in ok])
            # monotone; equal only where the change is below double precision (ζ = 1 − O(1e-17) near Pe = 1)
            d = sign * np.diff(v)
            assert (d >= 0).all(), f
            assert (d[d == 0] == 0).all() and (np.abs(1 - v[1:][d == 0]) < 1e-15).all(), f


@pytest.mark.parametrize("value", [1e13, 1e100, 1e308, 10**81.5, 2e12])
def test_large_arguments_end_at_once_with_a_clear_error(value):
    t = time.perf_counter()
    with pytest.raises(ValueError, match="PE_MAX"):
        poroslide.contact_at_peclet(value)
    with pytest.raises(ValueError, match="PE_MAX"):
        trace_branch(value, 3)
    assert time.perf_counter() - t < 0.1


@pytest.mark.parametrize("pe_max,n", [(1e6, 12), (1e9, 5), (PE_MAX, 8)])
def test_trace_branch_is_monotone_and_reaches_pe_max(pe_max, n):
    pts = trace_branch(pe_max, n, rtol=1e-6)
    pe = np.array([p.pe for p in pts])
    zeta = np.array([p.zeta for p in pts])
    assert (np.diff(pe) > 0).all() and (np.diff(zeta) < 0).all()
    assert pe[-1] == pytest.approx(pe_max, rel=1e-6)
    np.testing.assert_allclose(pe, np.geomspace(1, pe_max, n), rtol=1e-6)


# ---- near the disk -------------------------------------------------------------------------

def test_contact_at_zeta_next_to_one_uses_the_expansion():
    r = contact_at_zeta(1 - 2**-53)
    assert r.success and r.status == 0 and r.method == "expansion" and r.pe > 1 and r.vbar > 1 and r.abar <= 1
    w = np.sqrt(2.0**-53)
    assert r.pe - 1 == pytest.approx(2 * w, rel=1e-6)
    assert set(r.errors) == {"pe", "vbar", "abar", "zeta", "V"} and r.error == max(r.errors.values())


def test_expansion_coefficients_pass_their_checks():
    """c_pe − c_v = 2/(3π) (Pe = v̄/ā), J_unit's ε term −3π/16, IP's ε² term −19/15: each fitted
    coefficient matches within what the cubic fit over w ∈ [1e-4, 3e-2] resolves (measured: 1e-8)."""
    g = guide.load()
    assert abs(g.c_pe - g.c_v - 2 / (3 * np.pi)) < 1e-7
    assert abs(g.J_eps + 3 * np.pi / 16) < 1e-7
    assert abs(g.IP_eps2 + 19 / 15) < 1e-6


@pytest.mark.parametrize("k", [42, 46, 50])
def test_expansion_band_is_complete_and_bounded(k):
    """In the expansion band (1 − ζ = 2^-k, exact, so that the expansion and a direct solve see one
    domain; Pe − 1 = 9.5e-7, 2.4e-7, 6e-8) every field, J, the lift and Ft/Fn are within their
    bounds of a direct unit solve (well conditioned there: g = h − x is fitted), the lift is 4ε/3 to
    first order and the force balance closes to O(ε²)."""
    from poroslide.contact.lightning import Resolution
    from poroslide.contact.unit import branch_values, relative_errors, solve_unit

    eps = 2.0**-k
    r = contact_at_zeta(1 - eps)
    assert r.method == "expansion" and r.success and 1 - r.zeta == eps
    sol = solve_unit(1 - eps, Resolution(40, 40))
    abar, pe, vbar = branch_values(sol)
    eV, ea, epe, ev = relative_errors(sol)
    for name, mine, ref, e_ref in (("pe", r.pe, pe, epe), ("vbar", r.vbar, vbar, ev),
                                   ("abar", r.abar, abar, ea),
                                   ("V", r.V, sol.V, eV)):
        assert abs(mine - ref) <= (r.errors[name] + e_ref) * ref, name
    J = vbar * abar**6 * sol.J
    assert abs(r.J - J) <= (r.J_error + sol.err_J / sol.J + ev + 6 * ea) * J
    lift = vbar * abar**5 * sol.IP
    assert abs(r.lift - lift) <= (r.lift_error + sol.err_IP / sol.IP + ev + 5 * ea) * lift
    assert r.lift == pytest.approx(4 * eps / 3, rel=2 * eps)
    assert 0 < r.lift_error < 1e-14 and 0 < r.J_error < 1e-14
    assert abs(r.force_balance()) <= 10 * eps**2 + 4 * np.finfo(float).eps
    f, ef = friction_ratio(r), friction_ratio_error(r)
    assert 0 < ef < 1e-13
    assert f == pytest.approx(np.sqrt(2) / 3 * np.sqrt(r.pe), rel=2 * np.sqrt(eps))  # continuous at Pe = 1


def test_contact_at_zeta_and_at_peclet_agree_across_the_handover():
    for pe in (1 + 0.99e-6, 1 + 1.01e-6, 1 + 1e-4):
        r = poroslide.contact_at_peclet(pe)
        q = contact_at_zeta(r.zeta)
        w = np.sqrt(1 - r.zeta)  # dPe/dζ ≈ −1/w: ζ's own error moves Pe by e_ζ/w
        assert abs(q.pe - pe) <= (r.errors["zeta"] + 2**-53) / w + q.errors["pe"] + 1e-15


# ---- J, lift and Ft/Fn with error estimates ----------------------------------------------

@pytest.mark.parametrize("pe", [1.1, 30.0, 1e3])
def test_J_to_1e_10_with_an_error_bound(pe):
    r = poroslide.contact_at_peclet(pe)
    fine = r.vbar * r.abar**6 * abs_moment_slices(r.unit, n=24, n_samples=60)
    assert abs(r.J - fine) <= r.J_error * r.J
    assert r.J_error <= 1e-10
    tight = poroslide.contact_at_peclet(pe, rtol=1e-13)
    assert abs(r.J - tight.J) / tight.J <= r.J_error + tight.J_error
    assert abs(r.lift - tight.lift) / tight.lift <= r.lift_error + tight.lift_error
    f, ft = friction_ratio(r), friction_ratio(tight)
    assert abs(f - ft) / ft <= friction_ratio_error(r) + friction_ratio_error(tight)
    assert friction_ratio_error(r) <= 1e-10


def test_disk_J_error_is_zero_and_ratio_is_the_closed_form():
    r = poroslide.contact_at_peclet(0.5)
    assert r.J_error == 0.0 and friction_ratio_error(r) == 0.0
    assert friction_ratio(r) == pytest.approx(np.sqrt(2) / 3 * np.sqrt(0.5), rel=1e-15)


# ---- input types ---------------------------------------------------------------------------

@pytest.mark.parametrize("call,name", [
    (lambda: poroslide.contact_at_peclet("50"), "pe"),
    (lambda: poroslide.contact_at_peclet(True), "pe"),
    (lambda: poroslide.contact_at_peclet(None), "pe"),
    (lambda: poroslide.contact_at_velocity("2"), "vbar"),
    (lambda: poroslide.contact_at_peclet(2.0, rtol="1e-8"), "rtol"),
    (lambda: trace_branch(1e3, 2.7), "n"),
    (lambda: trace_branch(1e3, 3.0), "n"),
    (lambda: trace_branch("1e3", 3), "pe_max"),
    (lambda: contact_at_zeta("0.5"), "zeta"),
    (lambda: contact_at_zeta(1j), "zeta"),
])
def test_non_real_input_raises_type_error_naming_the_argument(call, name):
    with pytest.raises(TypeError, match=rf"^{name} must be"):
        call()


def test_numpy_scalars_and_integers_are_accepted():
    assert poroslide.contact_at_peclet(np.float64(2.0)).zeta == poroslide.contact_at_peclet(2).zeta
    assert len(trace_branch(10.0, np.int64(3), rtol=1e-6)) == 3


# ---- threads -------------------------------------------------------------------------------

def test_blas_threads_are_limited_inside_and_restored_after():
    from threadpoolctl import threadpool_info

    from poroslide.contact._threads import single_threaded

    before = [(i["filepath"], i["num_threads"]) for i in threadpool_info()]
    seen = single_threaded(lambda: [i["num_threads"] for i in threadpool_info()])()
    after = [(i["filepath"], i["num_threads"]) for i in threadpool_info()]
    assert all(n == 1 for n in seen)
    assert after == before
