"""The set-up and material of one experiment: sphere, film and gel (MODEL §1).

One `Material` type is shared by the synthetic data, the scenes, the fits and the
workflow. Its scales at a load come from `indentation.static_scales`, the only
place that computes a0, δ∞, τ, v_c and p0.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from . import _checks
from .indentation import StaticScales, static_scales

#: Keys of the config's `material` section and of `to_dict`, with their SI units.
CONFIG_KEYS = {"R": "R_m", "e0": "e0_m", "E_tilde": "E_tilde_Pa", "kappa": "kappa_m4_per_N_s"}


@dataclass(frozen=True)
class Material:
    """Sphere radius R [m], swollen film thickness e0 [m], oedometric modulus Ẽ [Pa]
    and κ = permeability/viscosity [m⁴ N⁻¹ s⁻¹]."""

    R: float
    e0: float
    E_tilde: float
    kappa: float

    def __post_init__(self):
        for k, v in asdict(self).items():
            object.__setattr__(self, k, _checks.positive_scalar(k, v))

    @classmethod
    def from_config(cls, section: dict, *, E_tilde=None, kappa=None) -> "Material":
        """From a mapping with the keys R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s (the config's
        `material` section, or a fit's `material.json`); `E_tilde`, `kappa` override them."""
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
        """The config/JSON form: {R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s}."""
        return {key: getattr(self, name) for name, key in CONFIG_KEYS.items()}

    def scales(self, Fn) -> StaticScales:
        """a0, δ∞, τ, v_c, p0 at load(s) Fn [N]."""
        return static_scales(self.R, self.e0, self.E_tilde, self.kappa, Fn)
