"""Which contact scenes the figures show (paper Figs. 3, 4 and the inset of 5), chosen from the run's data.

Each figure scene is a load and a velocity. A value set in the config (`scenes.figures`) is used as
given; a null one is chosen from the friction data and the fitted material:

- ``cavitation`` (Fig. 3): the largest of `cavitation_loads_mN` (the largest data load when that list
  is empty), at the fastest data velocity whose trailing pore pressure is below −`cavitation_Pa`
  (the paper sees cavitation above a velocity), or, when none is, at the velocity where that
  pressure is lowest (where a cavity is likeliest);
- ``contact_low`` / ``contact_high`` (Fig. 4): the largest data load, at its slowest and fastest velocity;
- ``shape_inset`` (Fig. 5): the largest data load, at its data velocity nearest (in log) to
  `v_over_vc` · v_c.
"""

from __future__ import annotations

import numpy as np

from poroslide.material import Material

ROLES = ("cavitation", "contact_low", "contact_high", "shape_inset")


def min_pressure(contact, p0: float | np.ndarray) -> float:
    """The lowest pore pressure [Pa] of a solved contact (a ContactResult) whose pressure scale is
    `p0` [Pa], on the trailing axis."""
    from poroslide.scenes import _min_pressure  # here, not at import: the Snakefile reads ROLES

    return float(p0) * _min_pressure(contact)


def trailing_min_pressure(material: Material, load_mN: float, v_mm_s: float, *, rtol: float = 1e-10) -> float:
    """The lowest pore pressure [Pa] of the steady contact at a load and velocity, on the trailing axis
    (one solve; `min_pressure` for a contact already solved)."""
    from poroslide.contact import contact_at_velocity  # here, not at import: the Snakefile reads ROLES

    sc = material.scales(load_mN * 1e-3)
    return min_pressure(contact_at_velocity(v_mm_s * 1e-3 / float(sc.v_c), rtol=rtol), sc.p0)


def _nearest_log(values, target):
    values = np.asarray(values, float)
    return float(values[int(np.argmin(np.abs(np.log(values / target))))])


def choose_scenes(friction, material: Material, *, settings: dict, cavitation_loads_mN=(),
                  cavitation_Pa: float,
                  rtol: float = 1e-10) -> dict:
    """role → {load_mN, v_mm_s, chosen}: the scenes of the figures (see module docstring).

    `friction` has columns load_mN and v_mm_s; `settings` is the config's `scenes.figures`
    section ({role: {load_mN, v_mm_s}}, nulls chosen here; shape_inset also has v_over_vc).
    `chosen` says, for each scene, how its load and velocity were set. One more entry,
    ``cavitation_suction``, holds the trailing pore pressure at the cavitation scene's load over the
    data velocities (load_mN, v_c_mm_s, v_mm_s, min_pressure_Pa): where the model's suction is strongest.
    """
    loads = np.sort(np.unique(np.asarray(friction["load_mN"], float)))
    top = float(loads[-1])
    v_top = np.sort(np.asarray(friction["v_mm_s"], float)[np.asarray(friction["load_mN"], float) == top])
    v_all = np.sort(np.unique(np.asarray(friction["v_mm_s"], float)))
    out = {}

    def pick(role, load, v, how):
        s = settings.get(role) or {}
        given_load, given_v = s.get("load_mN"), s.get("v_mm_s")
        load = float(given_load) if given_load is not None else load
        v = float(given_v) if given_v is not None else (v(load) if callable(v) else v)
        out[role] = dict(load_mN=load, v_mm_s=v,
                         chosen=f"load: {'config' if given_load is not None else how[0]}; "
                                f"velocity: {'config' if given_v is not None else how[1]}")

    def suction(L):
        """The trailing pore pressure at load L over the data velocities (kept for Fig. 3's text)."""
        p = np.array([trailing_min_pressure(material, L, v, rtol=rtol) for v in v_all])
        out["cavitation_suction"] = dict(load_mN=float(L),
                                         v_c_mm_s=float(material.scales(L * 1e-3).v_c) * 1e3,
                                         v_mm_s=v_all.tolist(), min_pressure_Pa=p.tolist())
        return p

    def cavitating(L):
        p = suction(L)
        below = p < -cavitation_Pa
        cav_how[0] = "fastest data velocity below the cavitation pressure" if below.any() else \
            "data velocity of the lowest pressure (none is below the cavitation pressure)"
        return float(v_all[below][-1] if below.any() else v_all[int(np.argmin(p))])

    cav, cav_how = [float(x) for x in cavitation_loads_mN], ["config"]
    pick("cavitation", max(cav) if cav else top, cavitating,
         ("largest of cavitation_loads_mN" if cav else "largest data load", "{how}"))
    out["cavitation"]["chosen"] = out["cavitation"]["chosen"].format(how=cav_how[0])
    # velocity set in the config
    if out.get("cavitation_suction", {}).get("load_mN") != out["cavitation"]["load_mN"]:
        suction(out["cavitation"]["load_mN"])
    pick("contact_low", top, float(v_top[0]), ("largest data load", "slowest velocity of that load"))
    pick("contact_high", top, float(v_top[-1]), ("largest data load", "fastest velocity of that load"))
    k = float((settings.get("shape_inset") or {}).get("v_over_vc") or 20.0)
    pick("shape_inset", top, lambda L: _nearest_log(v_top, k * float(material.scales(L * 1e-3).v_c) * 1e3),
         ("largest data load", f"data velocity nearest {k:g} v_c"))
    return out
