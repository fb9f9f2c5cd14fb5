"""The set-up and material of one experiment: sphere, film and gel (MODEL §1).

One `Material` type is shared by the synthetic data, the scenes, the fits and the
workflow. Its scales at a load come from `indentation.static_scales`, the only
place that computes a0, δ∞, τ, v_c and p0.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass

import numpy as np

from . import _checks
from .indentation import StaticScales, static_scales

#: What a hydrogel film gives: quantity -> (lowest, highest, unit, the likely mistake outside a fit).
#: Fits outside fail (status 6) and predictions raise, unless ``check_plausible=False``.
PLAUSIBLE = {
    "Ẽ": (1e3, 1e9, "Pa", "is Fn in N (100 mN is 0.1) and are R, e0 and a in metres?"),
    "κ": (1e-23, 1e-11, "m⁴/(N s)", "is t in seconds and are R, e0 and a in metres?"),
    "δ∞/e0": (1e-4, 1.0, "", "is e0 in metres (3 µm is 3e-6) and is R in metres?"),
    "a0/R": (1e-4, 0.1, "", "is R in metres (25 mm is 0.025) and is a in metres?"),
}
#: The same ranges for a material given as input (a prediction): what is likely mistyped.
_INPUT_HINT = {
    "Ẽ": "is E_tilde in Pa (43 MPa is 4.3e7)?",
    "κ": "is kappa in m⁴/(N s) (permeability/viscosity, e.g. 5.5e-18)?",
    "δ∞/e0": "is e0 in metres (3 µm is 3e-6), R in metres, Fn in N and E_tilde in Pa?",
    "a0/R": "is R in metres (25 mm is 0.025) and Fn in N (100 mN is 0.1)?",
}

_INTENDED = ("(if this range is intended: check_plausible=False, or --no-plausibility-check on the command "
             "line)")

#: Keys of the config's `material` section and of `to_dict`, with their SI units.
CONFIG_KEYS = {"R": "R_m", "e0": "e0_m", "E_tilde": "E_tilde_Pa", "kappa": "kappa_m4_per_N_s"}


@dataclass(frozen=True)
class Material:
    """The set-up and the gel: sphere radius, film thickness, oedometric modulus and κ (SI units).

    Immutable; every value is checked to be a finite number > 0 when the object is made.

    Parameters
    ----------
    R : float
        Sphere radius [m].
    e0 : float
        Swollen film thickness [m].
    E_tilde : float
        Oedometric modulus Ẽ [Pa].
    kappa : float
        κ = permeability/viscosity [m⁴ N⁻¹ s⁻¹].

    Raises
    ------
    ValueError
        If a value is not a finite number > 0.

    See Also
    --------
    poroslide.indentation.static_scales : The scales a `Material` gives at a load.

    Examples
    --------
    >>> from poroslide import paper
    >>> gel = Material(R=paper.R, e0=paper.E0, E_tilde=paper.E_TILDE, kappa=paper.KAPPA)
    >>> s = gel.scales(0.05)
    >>> print(f"a0 = {float(s.a0) * 1e6:.1f} µm, tau = {float(s.tau):.2f} s")
    a0 = 104.4 µm, tau = 11.53 s
    >>> gel.to_dict()["R_m"]
    0.0259
    """

    R: float
    e0: float
    E_tilde: float
    kappa: float

    def __post_init__(self):
        for k, v in asdict(self).items():
            object.__setattr__(self, k, _checks.positive_scalar(k, v))

    @classmethod
    def from_config(cls, section: Mapping, *, E_tilde=None, kappa=None) -> Material:
        """The material of a mapping in the config's units (`CONFIG_KEYS`).

        Parameters
        ----------
        section : mapping
            Keys R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s: the workflow config's ``material``
            section, or a fit's ``material.json``. Other keys are ignored.
        E_tilde, kappa : float, optional
            Values that override the section's (e.g. fitted ones over a config's set-up).

        Returns
        -------
        Material
            The material.

        Raises
        ------
        KeyError
            If a key is missing and not overridden.
        ValueError
            If a value is not a finite number > 0.

        Examples
        --------
        >>> m = Material.from_config({"R_m": 0.01, "e0_m": 5e-6}, E_tilde=20e6, kappa=1e-17)
        >>> m.E_tilde
        20000000.0
        """
        values = {}
        for name, key in CONFIG_KEYS.items():
            override = {"E_tilde": E_tilde, "kappa": kappa}.get(name)
            if override is not None:
                values[name] = override
            elif key in section:
                values[name] = section[key]
            else:
                raise KeyError(f"material: {key} is required (got keys {sorted(section)})")
        return cls(**values)

    def to_dict(self) -> dict:
        """The config/JSON form of the material.

        Returns
        -------
        dict
            {R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s}, the inverse of `from_config`.
        """
        return {key: getattr(self, name) for name, key in CONFIG_KEYS.items()}

    def scales(self, Fn) -> StaticScales:
        """The static contact's scales a0, δ∞, τ, v_c, p0 at load(s) Fn.

        Parameters
        ----------
        Fn : float or array_like
            Normal load(s) [N], > 0.

        Returns
        -------
        poroslide.indentation.StaticScales
            The scales, of the shape of `Fn` (`poroslide.indentation.static_scales`).
        """
        return static_scales(self.R, self.e0, self.E_tilde, self.kappa, Fn)

    def check(self, Fn, *, plausible: bool = True) -> StaticScales:
        """The static scales at load(s) Fn [N], after checking that the model applies.

        Parameters
        ----------
        Fn : float or array_like
            Normal load(s) [N], > 0.
        plausible : bool
            Also require Ẽ, κ and a0/R within `PLAUSIBLE` (a unit mistake is the likely cause
            outside); False accepts any range.

        Returns
        -------
        StaticScales
            a0, δ∞, τ, v_c, p0 per load.

        Raises
        ------
        ValueError
            One line naming the quantity, its value, the range and the likely mistake: always
            when δ∞ ≥ e0 (the load indents deeper than the film, where the thin-film model does
            not hold), and with `plausible` when a quantity lies outside `PLAUSIBLE`.

        Examples
        --------
        >>> m = Material(R=0.01, e0=5e-6, E_tilde=2e7, kappa=1e-17)
        >>> round(float(m.check(0.1).a0) * 1e6, 1)
        133.6
        """
        sc = self.scales(Fn)
        loads = np.atleast_1d(np.broadcast_to(Fn, np.shape(sc.a0)))
        checks = [("Ẽ", "E_tilde", self.E_tilde), ("κ", "kappa", self.kappa)] if plausible else []
        for key, name, x in checks:
            lo, hi, unit, _ = PLAUSIBLE[key]
            if not lo <= x <= hi:
                raise ValueError(f"{name} = {x:.3g} {unit} is outside what a hydrogel film gives, "
                                 f"[{lo:g}, {hi:g}]: {_INPUT_HINT[key]} {_INTENDED}")
        depth = np.atleast_1d(sc.delta_inf / self.e0)
        k = int(np.argmax(depth))
        if depth[k] >= 1.0:
            raise ValueError(f"at Fn = {float(loads[k]):g} N the equilibrium depth δ∞ = "
                             f"{float(depth[k]) * self.e0:.3g} m reaches the film thickness e0 = "
                             f"{self.e0:.3g} m: the thin-film model does not apply ({_INPUT_HINT['δ∞/e0']})")
        if plausible:
            lo, hi, _, _ = PLAUSIBLE["a0/R"]
            ratio = np.atleast_1d(sc.a0 / self.R)
            bad = (ratio < lo) | (ratio > hi)
            if bad.any():
                j = int(np.argmax(bad))
                raise ValueError(f"a0/R = {float(ratio[j]):.3g} at Fn = {float(loads[j]):g} N is outside "
                                 f"what a hydrogel film gives, [{lo:g}, {hi:g}]: {_INPUT_HINT['a0/R']} "
                                 f"{_INTENDED}")
        return sc
