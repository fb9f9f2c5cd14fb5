"""The lightning Pe > 1 solver against the independent scikit-fem P2 oracle (refinement + extrapolation).

The oracle (poroslide_oracle.fem_contact) shares no code with poroslide. The comparison passes
when the two agree within the oracle's own (conservative, Richardson) error estimate plus the
solver's own error bound (`errors`, `err_IP`, `err_V`; the required accuracy is 1e-9 relative in
ā and ζ, and rtol=1e-10 is asked). Measured: within 0.4 of that sum.
"""

import numpy as np
import pytest

import poroslide
from poroslide.contact import solve_unit
from poroslide.contact.unit import _ratio
from poroslide_oracle.fem_contact import contact_at_peclet_fem, extrapolated

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("pe", [1.1, 2.0, 10.0, 50.0, 1000.0])
def test_abar_and_zeta_agree_with_fem(pe):
    fem = contact_at_peclet_fem(pe)
    r = poroslide.contact_at_peclet(pe, rtol=1e-10)
    assert r.success
    d_zeta, d_abar = abs(r.zeta - fem.zeta) / fem.zeta, abs(r.abar - fem.abar) / fem.abar
    print(f"Pe={pe}: |Δζ|/ζ = {d_zeta:.1e} (FEM est {fem.err_zeta / fem.zeta:.1e}), "
          f"|Δā|/ā = {d_abar:.1e} (FEM est {fem.err_abar / fem.abar:.1e})")
    assert d_zeta <= fem.err_zeta / fem.zeta + r.errors["zeta"] * r.zeta / fem.zeta
    assert d_abar <= fem.err_abar / fem.abar + r.errors["abar"] * r.abar / fem.abar


@pytest.mark.parametrize("zeta", [0.999, 0.8, 0.56])
def test_unit_integrals_agree_with_fem(zeta):
    fem = extrapolated(zeta)
    sol = solve_unit(zeta)
    assert abs(sol.IP - fem.IP) <= fem.err_IP + sol.err_IP
    assert abs(sol.V - fem.V) <= fem.err_V + sol.err_V
    # the minimiser of a flat minimum: the solver's ratio is within err_V of the exact one near it,
    # so its minimiser is within √(2·2 err_V/R'') of the exact one (R'' the ratio's curvature there)
    ratio = lambda x: float(_ratio(np.array([x]), sol.P(np.array([x + 0j])))[0])  # noqa: E731
    h = 1e-2
    curvature = (ratio(sol.x_min + h) + ratio(sol.x_min - h) - 2 * sol.V) / h**2
    assert abs(sol.x_min - fem.x_min) <= fem.err_x_min + np.sqrt(2 * 1.1 * 2 * sol.err_V / curvature)
