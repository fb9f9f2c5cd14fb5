"""The Pe > 1 branch at its edges: Pe → 1, Pe → PE_MAX, ζ∞, the shipped guide, J, input types.

The sweeps over the whole range are marked slow; the default run checks one
point of each kind.
"""

import time

import numpy as np
import pytest

import poroslide
from poroslide.contact import ContactSolverError, contact_at_zeta, trace_branch, zeta_limit
from poroslide.contact import guide
from poroslide.contact.branch import PE_MAX
from poroslide.contact.unit import _abs_moment_slices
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

def test_shipped_guide_matches_a_fresh_computation_at_three_nodes():
    g = guide.load()
    idx = [3, len(g.q) // 2, len(g.q) - 4]
    fresh = guide.node_rows(g.q[idx], g.zeta_inf, with_J=False)
    for col, k in (("x", 1), ("dx_dq", 2), ("y", 3), ("dy_dq", 4), ("dlna_dq", 6)):
        np.testing.assert_allclose(fresh[:, k], getattr(g, col)[idx], rtol=1e-9, atol=1e-12, err_msg=col)


@pytest.mark.slow
def test_shipped_guide_matches_a_fresh_computation_everywhere():
    g = guide.load()
    fresh = guide.node_rows(g.q, g.zeta_inf)
    for k, col in enumerate(guide.COLUMNS):
        np.testing.assert_allclose(fresh[:, k], getattr(g, col), rtol=1e-9, atol=1e-12, err_msg=col)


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
    np.testing.assert_allclose([g.slope(v, 0) for v in q], x(q, 1) * (value - 1.0) / value, rtol=1e-12, atol=1e-13)
    t = np.linspace(g.x[0], g.x[-1], 555)
    np.testing.assert_allclose([guide._hermite(g.x, g.q, 1.0 / g.dx_dq, v)[0] for v in t],
                               CubicHermiteSpline(g.x, g.q, 1.0 / g.dx_dq)(t), rtol=1e-13, atol=1e-13)


# ---- the whole range ---------------------------------------------------------------------

def _check_against_tighter(rs, refs):
    for r, ref in zip(rs, refs):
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
    assert rs[-1].status == 3 and not rs[-1].success  # 1e12: the bound says rtol is out of reach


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
    assert r.success and r.status == 2 and r.pe > 1 and r.vbar > 1 and r.abar <= 1
    w = np.sqrt(2.0**-53)
    assert r.pe - 1 == pytest.approx(2 * w, rel=1e-6)
    assert set(r.errors) == {"pe", "vbar", "abar", "zeta", "V"} and r.error == max(r.errors.values())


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
    fine = r.vbar * r.abar**6 * _abs_moment_slices(r.unit, n=24, n_samples=60)
    assert abs(r.J - fine) <= r.J_error * r.J
    assert r.J_error <= 1e-10
    tight = poroslide.contact_at_peclet(pe, rtol=1e-13)
    assert abs(r.J - tight.J) / tight.J <= r.J_error + tight.J_error
    assert abs(r.lift - tight.lift) / tight.lift <= r.lift_error + tight.lift_error
    f, ft = friction_ratio(r), friction_ratio(tight)
    assert abs(f - ft) / ft <= friction_ratio_error(r) + friction_ratio_error(tight) and friction_ratio_error(r) <= 1e-10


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
