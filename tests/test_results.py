"""One result vocabulary: every result type derives from `Result`, status 0 is success everywhere, and
every status table is in `poroslide.results`."""

import json
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

import poroslide
from poroslide import results
from poroslide.contact import contact_at_peclet, contact_at_zeta
from poroslide.contact.baseline import BaselineResult, paper_procedure
from poroslide.contact.result import ContactResult
from poroslide.fitting import JointFit, LoadFit, fit_joint, fit_load
from poroslide.results import STATUS, Result, describe, from_least_squares
from poroslide.sliding_fit import SlidingFit, SlidingJointFit

TYPES = [ContactResult, BaselineResult, LoadFit, JointFit, SlidingFit, SlidingJointFit]
SRC = Path(poroslide.__file__).parent


@pytest.mark.parametrize("cls", TYPES, ids=lambda c: c.__name__)
def test_every_result_type_has_the_base_and_one_table(cls):
    assert issubclass(cls, Result) and cls.kind == cls.__name__
    table = STATUS[cls.kind]
    assert 0 in table and all(isinstance(k, int) and k >= 0 for k in table)
    assert all(s and not s.startswith("converged") for k, s in table.items() if k != 0)


def test_no_status_table_outside_the_results_module():
    pattern = re.compile(r"^_?STATUS\s*=\s*\{", re.M)
    offenders = [
        p.relative_to(SRC).as_posix() for p in SRC.rglob("*.py") if pattern.search(p.read_text("utf-8"))
    ]
    assert offenders == [], offenders


def _check(r):
    assert r.success == (r.status == 0)
    assert isinstance(r.message, str) and r.message
    assert "{" not in r.message, r.message  # every field of the sentence filled in
    assert isinstance(r.nfev, int) and isinstance(r.nit, int)
    d = r.to_dict()
    json.dumps(d)
    assert d["success"] == r.success and d["status"] == r.status and d["message"] == r.message
    assert r["status"] == r.status and "success" in r and set(d) <= set(r.keys())


def test_contacts_and_baselines_speak_the_vocabulary():
    for r in (
        contact_at_peclet(0.5),
        contact_at_peclet(1 + 1e-9),
        contact_at_peclet(30.0),
        contact_at_zeta(0.7),
        contact_at_peclet(1e12),
    ):
        _check(r)
    assert [contact_at_peclet(p).method for p in (0.5, 1 + 1e-9, 30.0)] == ["disk", "expansion", "solve"]
    bad = contact_at_peclet(1e12)  # next to ζ∞: rtol 1e-10 out of reach
    assert not bad.success and bad.status != 0 and bad.message == STATUS["ContactResult"][bad.status]
    b = paper_procedure(3.0, dzeta=2e-2, dabar=2e-2)
    _check(b)
    stopped = paper_procedure(3.0, dzeta=1e-3, dabar=1e-3, max_solves=5)
    _check(stopped)
    assert not stopped.success


def test_fits_speak_the_vocabulary():
    from poroslide.indentation import static_scales

    t = np.geomspace(0.1, 400, 40)
    rng = np.random.default_rng(3)
    curves = []
    for Fn in (0.05, 0.2, 0.6):
        sc = static_scales(0.0259, 2.6e-6, 43e6, 5.5e-18, Fn)
        from poroslide.indentation import contact_radius

        curves.append((Fn, t, contact_radius(t, sc) + 0.05e-6 * rng.standard_normal(t.size)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        f = fit_load(*curves[0][1:], R=0.0259, e0=2.6e-6, Fn=0.05)
        j = fit_joint(curves, R=0.0259, e0=2.6e-6)
        short = fit_load(t[:8], curves[0][2][:8], R=0.0259, e0=2.6e-6, Fn=0.05)  # τ beyond the times
    for r in (f, j, short):
        _check(r)
    assert f.success and j.success and not short.success and short.status == 2
    assert f.cov_names == ("a0", "tau", "E_tilde", "kappa") and j.cov_names == ("E_tilde", "kappa")


def test_least_squares_codes_are_translated():
    assert [from_least_squares(c)[0] for c in (0, 1, 2, 3, 4)] == [1, 0, 0, 0, 0]
    with pytest.raises(ValueError, match="improper input"):
        from_least_squares(-1)


def test_describe_fills_what_it_is_given():
    assert (
        describe("SlidingFit", 0, optimizer="relative step below xtol")
        == "converged: relative step below xtol"
    )
    assert describe("SlidingFit", 3, reason="no point above v_c") == "not identified: no point above v_c"
    with pytest.raises(KeyError):
        describe("SlidingFit", 99)


def test_results_module_is_light():
    """The vocabulary imports with numpy alone (the contact solver and SciPy are not needed)."""
    import subprocess
    import sys

    code = "import sys, poroslide.results; print(any(m.startswith('scipy') for m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
    assert results.__doc__
