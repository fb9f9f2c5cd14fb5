"""`ContactResult`: one steady sliding contact with its fields, integrals and error bounds.

The root finds that make results are in `branch`; this module holds what a result is and what it
computes from its unit-domain solution (pressure and stress fields, contact line, area, lift, J
and their error bounds). Its status table is `poroslide.results.STATUS["ContactResult"]`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .. import _checks
from ..results import Result
from . import domain
from . import guide as _guide_mod
from ._args import check_integer
from ._threads import single_threaded
from .unit import DiskSolution, ExpansionSolution, UnitSolution
from .unit import relative_errors as _unit_errors

FIELDS = ("pe", "vbar", "abar", "zeta", "V")


@dataclass(frozen=True, eq=False)
class ContactResult(Result):  # made by the solvers, fields under Attributes: numpydoc ignore=PR01
    """One steady sliding contact, in the normalized variables of the paper.

    Made by `contact_at_peclet`, `contact_at_velocity`, `contact_at_zeta` and `trace_branch`;
    read-only, and readable as a mapping (``r["zeta"]``, ``r.to_dict()``). Lengths are in units
    of the static contact radius a0 (x̄ = x/a0, ā = a/a0; the sphere moves toward +x̄), pressures
    and stresses in units of 2Fn/(π a0²) (MODEL §2); every field is dimensionless.

    Attributes
    ----------
    pe, vbar, abar, zeta : float
        Péclet number τv/a, v/v_c, a/a0 and the asymmetry b/a.
    V : float
        v̄ ā, the one parameter of the branch on the unit domain.
    success : bool
        ``status == 0``.
    status : int
        0: every field within rtol; otherwise the reason (`poroslide.results.STATUS`).
    message : str
        The status's sentence.
    method : {"disk", "expansion", "solve"}
        How the point was found: the closed form of the circular contact (Pe ≤ 1), the
        asymptotic expansion about the disk (Pe − 1 below ``PE_ASYMPTOTIC``), or the
        free-boundary solve.
    error : float
        max of `errors`: a bound on the relative error of every returned field.
    errors : mapping
        Relative error bound of each of pe, vbar, abar, zeta, V against the exact
        branch point at the requested Pe (or v̄, or ζ).
    residual : float
        Boundary misfit η of the pressure solve (|P error| ≤ η in D).
    nfev : int
        Unit-domain solves used.
    nit : int
        Root-find iterations (0 for closed forms and `contact_at_zeta`).
    unit : DiskSolution, ExpansionSolution or UnitSolution
        The unit-domain solution: p̄(x̄, ȳ) = v̄ ā³ P(x̄/ā, ȳ/ā).

    See Also
    --------
    contact_at_peclet, contact_at_velocity : the contact at a Péclet number or a velocity.
    poroslide.results.STATUS : the meaning of each ``status`` (table ``"ContactResult"``).

    Examples
    --------
    >>> from poroslide.contact import contact_at_peclet
    >>> r = contact_at_peclet(50.0)
    >>> r.success, r.method, round(r.zeta, 4), round(r.abar, 4)
    (True, 'solve', 0.5631, 0.6502)
    >>> bool(r.error <= 1e-10), sorted(r.errors)
    (True, ['V', 'abar', 'pe', 'vbar', 'zeta'])
    >>> round(r.area, 4), round(r.lift, 4), round(r.J, 4)
    (1.0381, 1.3244, 0.3807)
    """

    pe: float
    vbar: float
    abar: float
    zeta: float
    V: float
    status: int
    error: float
    residual: float
    nfev: int
    unit: DiskSolution | ExpansionSolution | UnitSolution = field(repr=False)
    nit: int = 0
    method: str = "solve"
    errors: MappingProxyType = field(default_factory=lambda: MappingProxyType({}), repr=False)
    #: d ln(·)/dq and the error of q, for carrying errors to J and the lift
    _dq: float = field(default=0.0, repr=False)
    _q: float = field(default=-np.inf, repr=False)
    _which: int = field(default=0, repr=False)

    kind = "ContactResult"

    # ---- fields -------------------------------------------------------
    def _scaled(self, x, y):
        x = _checks.real_array("x", x)
        y = _checks.real_array("y", y)
        x, y = np.broadcast_arrays(x, y)
        s = (x + 1j * y) / self.abar
        return s, domain.contains(s, self.zeta)

    @single_threaded
    def pressure(self, x, y):
        """Normalized pore pressure p̄ at (x̄, ȳ); 0 outside the contact.

        Parameters
        ----------
        x, y : float or array_like
            Position x̄ = x/a0 along the sliding (the leading edge at x̄ > 0) and ȳ = y/a0
            across it; broadcast together.

        Returns
        -------
        numpy.ndarray
            p̄ = p/(2Fn/(π a0²)) = v̄ ā³ P(x̄/ā, ȳ/ā), of the broadcast shape; 0 outside the
            contact.

        Raises
        ------
        ValueError
            If `x` or `y` is not real, holds NaN, or the two do not broadcast.

        See Also
        --------
        stress : the contact stress, network and pore pressure together.
        network_stress : the network's share.

        Examples
        --------
        >>> from poroslide.contact import contact_at_peclet
        >>> r = contact_at_peclet(50.0)
        >>> [round(float(p), 4) for p in r.pressure([-0.2, 0.0, 0.5, 2.0], 0.0)]  # suction behind
        [-0.2001, 1.3574, 2.9972, 0.0]
        """
        s, inside = self._scaled(x, y)
        return np.where(inside, self.vbar * self.abar**3 * self.unit.P(np.where(inside, s, 0)), 0.0)

    @single_threaded
    def stress(self, x, y):
        """Normalized contact stress σ̄ = ā² − r̄² + p̄ at (x̄, ȳ); 0 outside.

        Parameters
        ----------
        x, y : float or array_like
            Position x̄ = x/a0 along the sliding and ȳ = y/a0 across it; broadcast together.

        Returns
        -------
        numpy.ndarray
            σ̄ = σ/(2Fn/(π a0²)), of the broadcast shape: ≥ 0 inside the contact (the contact
            condition, MODEL §3), 0 outside.

        Raises
        ------
        ValueError
            If `x` or `y` is not real, holds NaN, or the two do not broadcast.

        See Also
        --------
        pressure : the pore pressure's share.
        network_stress : the network's share.

        Examples
        --------
        >>> from poroslide.contact import contact_at_peclet
        >>> r = contact_at_peclet(50.0)
        >>> [round(float(s), 4) for s in r.stress([0.0, 0.5, 2.0], 0.0)]
        [1.7802, 3.17, 0.0]
        """
        s, inside = self._scaled(x, y)
        sig = self.abar**2 * (1 - np.abs(s) ** 2 + self.V * self.unit.P(np.where(inside, s, 0)))
        return np.where(inside, sig, 0.0)

    def network_stress(self, x, y):
        """The network's share of the contact stress, ā² − r̄², inside the contact; 0 outside.

        Parameters
        ----------
        x, y : float or array_like
            Position x̄ = x/a0 along the sliding and ȳ = y/a0 across it; broadcast together.

        Returns
        -------
        numpy.ndarray
            ā² − x̄² − ȳ² inside the contact (σ̄ − p̄), 0 outside; of the broadcast shape.

        Raises
        ------
        ValueError
            If `x` or `y` is not real, holds NaN, or the two do not broadcast.

        See Also
        --------
        stress : the contact stress, network and pore pressure together.
        pressure : the pore pressure's share.

        Examples
        --------
        >>> from poroslide.contact import contact_at_peclet
        >>> r = contact_at_peclet(50.0)
        >>> [round(float(s), 4) for s in r.network_stress([0.0, 0.5, 2.0], 0.0)]
        [0.4228, 0.1728, 0.0]
        """
        s, inside = self._scaled(x, y)
        return np.where(inside, self.abar**2 * (1 - np.abs(s) ** 2), 0.0)

    def contact_line(self, n: int = 400):
        """(x̄, ȳ) of the closed contact line: the circle of radius ā in front (x̄ ≥ 0), the
        half-ellipse of semi-axes ζā and ā behind.

        Parameters
        ----------
        n : int, optional
            Number of points, ≥ 2 (default 400).

        Returns
        -------
        x : numpy.ndarray
            Shape (n,): x̄ of the line, counterclockwise at polar angles evenly spaced from −π
            to π, so that it starts and ends at the rear apex (−ζā, 0).
        y : numpy.ndarray
            Shape (n,): ȳ of the same points.

        Raises
        ------
        TypeError
            If `n` is not an integer.
        ValueError
            If `n` < 2.

        Examples
        --------
        >>> from poroslide.contact import contact_at_peclet
        >>> r = contact_at_peclet(50.0)
        >>> x, y = r.contact_line(5)
        >>> [round(float(v), 4) + 0.0 for v in x], [round(float(v), 4) + 0.0 for v in y]  # + 0.0: no -0.0
        ([-0.3661, 0.0, 0.6502, 0.0, -0.3661], [0.0, -0.6502, 0.0, 0.6502, 0.0])
        """
        n = check_integer("n", n, minimum=2)
        t = np.linspace(-np.pi, np.pi, n)
        r = domain.polar_radius(t, self.zeta) * self.abar
        return r * np.cos(t), r * np.sin(t)

    # ---- integrals ------------------------------------------------------
    @property
    def area(self) -> float:
        """Normalized contact area A/a0² = π ā² (1 + ζ)/2."""
        return domain.area(self.zeta) * self.abar**2

    @property
    def lift(self) -> float:
        """∫∫ p̄ dĀ = v̄ ā⁵ IP (the pore-pressure share of the load; π/2 is all)."""
        return self.vbar * self.abar**5 * self.unit.IP

    @property
    def lift_error(self) -> float:
        """Relative error bound of `lift` against the exact point: the exact lift is
        π/2 − ā⁴ I0(ζ) (force balance), so |lift − lift*| ≤ |force_balance()| +
        ā⁴ (4 I0 e_ā + |I0'(ζ)| ζ e_ζ). Relative to a lift that vanishes at Pe = 1."""
        if isinstance(self.unit, DiskSolution) or self.lift == 0.0:
            return 0.0
        if isinstance(self.unit, ExpansionSolution):  # lift = v̄ ā⁵ IP, IP from the expansion
            u = self.unit
            return float(u.err_IP / u.IP + self.errors["vbar"] + 5 * self.errors["abar"])
        e_a, e_z = self.errors.get("abar", 0.0), self.errors.get("zeta", 0.0)
        dI0 = np.pi * (3.0 - 3.0 * self.zeta**2) / 8.0
        absolute = abs(self.force_balance()) + self.abar**4 * (
            4 * domain.integral_network(self.zeta) * e_a + dI0 * self.zeta * e_z)
        return float(absolute / abs(self.lift))

    @property
    @single_threaded
    def J(self) -> float:
        """∫∫ |p̄ x̄| dĀ = v̄ ā⁶ ∫∫_D |P x| (MODEL §4); π Pe/12 for Pe ≤ 1."""
        return self.vbar * self.abar**6 * self.unit.J

    @property
    @single_threaded
    def J_error(self) -> float:
        """Relative error bound of `J` = v̄ ā⁶ J_unit(ζ) against the exact point: the errors
        of v̄ and ā, J_unit's quadrature and misfit (`unit.abs_moment_error`), and the root
        find's |q − q*| through d ln J_unit/dq (from the guide's computed slopes)."""
        u = self.unit
        if isinstance(u, DiskSolution):
            return self.errors.get("pe", 0.0)
        if isinstance(u, ExpansionSolution):  # J = v̄ ā⁶ J_unit, J_unit from the expansion
            return float(u.err_J / u.J + self.errors["vbar"] + 6 * self.errors["abar"])
        a, b = _J_error_terms(self)
        return float(u.err_J / u.J + a + b)

    def force_balance(self) -> float:
        """The force balance's residual ∫∫ σ̄ dĀ − π/2 (MODEL §3).

        Returns
        -------
        float
            Zero up to rounding when the result is consistent (the contact carries the load).

        See Also
        --------
        lift : the pore pressure's share of the load, ∫∫ p̄ dĀ.

        Examples
        --------
        >>> from poroslide.contact import contact_at_peclet
        >>> abs(contact_at_peclet(50.0).force_balance()) < 1e-12
        True
        """
        u = self.unit
        return self.abar**4 * (u.I0 + self.V * u.IP) - 0.5 * np.pi


def _errors(**kw) -> MappingProxyType:
    return MappingProxyType({k: float(kw.get(k, 0.0)) for k in FIELDS})


def _disk_result(pe: float) -> ContactResult:
    return ContactResult(
        pe, pe, 1.0, 1.0, pe, 0, 0.0, 0.0, 0, DiskSolution(), method="disk", errors=_errors()
    )


def _J_error_without_quadrature(r: ContactResult) -> float:
    """`ContactResult.J_error` without its quadrature term err_J/J_unit (which needs J itself):
    what the solve and the root find contribute, so that J meets rtol with the other fields."""
    a, b = _J_error_terms(r)
    return float(a + b)


def _J_error_terms(r: ContactResult) -> tuple[float, float]:
    """The two terms of J's relative error bound besides its quadrature (`J_error` adds them to
    err_J/J_unit in this order). At the exact point of the solve's ζ (no root find),
    J = V ā⁵ J_unit: (e_V, 5 e_ā). At the target Pe (or v̄) of a root find, J = Pe ā⁷ J_unit (or
    v̄ ā⁶ J_unit), and the root find's |q − q*| enters through
    d ln J_unit/dq = d ln J/dq − d ln V/dq − 5 d ln ā/dq (the guide's slopes): (7 e_ā, that)."""
    eV, da, _, _ = _unit_errors(r.unit)
    if not r._dq:
        return eV, 5 * da
    g = _guide_mod.load()
    s_a = g.dlna(r._q)
    dlnJu = g.dlnJ(r._q) - (g.slope(r._q, 0) + 2 * s_a) - 5 * s_a
    p = 7 if r._which == 0 else 6
    return p * da, abs(p * s_a + dlnJu) * r._dq
