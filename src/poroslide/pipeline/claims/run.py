"""`Run`: one run's products as the workflow wrote them (truth, fits, friction data, Péclet table, branch,
the paper's peaks read as v_c, the benchmark's friction peak) and the quantities several claims share."""

from __future__ import annotations

import json
from functools import cached_property
from pathlib import Path

import numpy as np
import pandas as pd

from poroslide.pipeline.derived.regimes import regime_points
from poroslide.pipeline.derived.report_tables import friction_peak, friction_power_laws
from poroslide.pipeline.workflow import io

from ... import paper
from ...indentation import static_scales
from .compute import PAPER_LOADS_MN
from .verdicts import fmt


class Run:
    """The products of one run that the claims read, as the workflow wrote them (none is recomputed from
    the others); the quantities several claims share (regimes, power laws, extremes) are derived from
    them on first use.

    `loads` are the run's own loads [mN] (of its indentation fits); `pe` is the Péclet table
    (results/peclet.csv), `sliding_paper` the paper's friction peaks read as v_c
    (results/fit/sliding_paper.csv), `guides` the power laws of Ft(v) per regime
    (results/tables/friction_guides.csv), `pe_law` the power law of Ft/Fn(Pe) below Pe = 1
    (results/tables/peclet_power_law.csv, row "all" over the loads), `peak` the benchmark's friction
    maximum (or None), `bounds` the incompressible-layer bound per load, thin-layer and finite-layer
    (results/tables/incompressible_bounds.csv, or None)."""

    def __init__(self, *, truth: dict, per_load: pd.DataFrame, material_fit: dict, friction: pd.DataFrame,
                 peclet: pd.DataFrame, branch: pd.DataFrame, sliding_paper: pd.DataFrame,
                 guides: pd.DataFrame, pe_law: pd.DataFrame, peak: dict | None = None,
                 bounds: pd.DataFrame | None = None):
        self.truth, self.fit, self.friction, self.pe = truth, material_fit, friction, peclet
        self.per_load = per_load.sort_values("load_mN")
        self.sliding_paper, self.guides, self.peak = sliding_paper, guides, peak
        self.bounds = None if bounds is None else bounds.sort_values("load_mN").reset_index(drop=True)
        self.pe_law = pe_law.set_index(pe_law.load_mN.astype(str))
        self.R, self.e0 = truth["R_m"], truth["e0_m"]
        self.E, self.kappa = truth["E_tilde_Pa"], truth["kappa_m4_per_N_s"]
        alpha0 = float(truth.get("alpha0", 0.0))
        # the synthetic data's closure and the branch's
        self.closure = "α ≡ 0" if alpha0 == 0 else f"α = {alpha0:g}(1 − ζ)"
        self.loads = np.sort(self.per_load.load_mN.to_numpy(float))
        self.load_names = fmt(self.loads, "mN", digits=None)
        self.branch = branch[branch.success.astype(bool)].sort_values("pe").reset_index(drop=True)

    @classmethod
    def from_files(cls, *, truth, per_load, material, friction, peclet, branch, sliding_paper, guides, pe_law,
                   contact_bench=None, bounds=None) -> Run:
        """The run whose products are at these paths (contact_bench: the benchmark table with the friction
        peak, or None)."""
        peak = None if contact_bench is None else friction_peak(pd.read_csv(contact_bench))
        return cls(truth=json.loads(Path(truth).read_text()), per_load=pd.read_csv(per_load),
                   material_fit=json.loads(Path(material).read_text()), friction=io.read_friction(friction),
                   peclet=pd.read_csv(peclet), branch=pd.read_csv(branch),
                   sliding_paper=pd.read_csv(sliding_paper), guides=pd.read_csv(guides),
                   pe_law=pd.read_csv(pe_law, dtype={"load_mN": str}), peak=peak,
                   bounds=None if bounds is None else pd.read_csv(bounds))

    def same_as_paper(self, keys=("R_m", "e0_m")) -> bool:
        """Whether the run's set-up (these keys of the truth) and loads are the paper's (to 1e-9)."""
        ours = {"R_m": "R", "e0_m": "e0", "E_tilde_Pa": "E_tilde", "kappa_m4_per_N_s": "kappa"}
        same = all(np.isclose(self.truth[k], paper.MATERIAL[ours[k]], rtol=1e-9, atol=0) for k in keys)
        return (same and len(self.loads) == len(PAPER_LOADS_MN)
                and np.allclose(self.loads, PAPER_LOADS_MN, rtol=1e-9))

    def lacks(self, need: str) -> str | None:
        """Why the run cannot decide a claim that needs `need`, or None when it can:
        "paper_setup" (the paper's R, e0 and loads: the claim compares a number of the paper's own
        experiment), "paper_material" (that and the paper's Ẽ, κ), "pe_below_1" (3 friction data at
        Pe < 1), "pe_above_1" (3 at Pe > 1), "peak_inside" (a friction maximum inside each load's
        velocities), "several_loads" (2 loads or more); "product:<claim id>" (a product the run may
        lack)."""
        setup = (f"R = {self.R * 1e3:.3g} mm, e0 = {self.e0 * 1e6:.3g} µm, Ẽ = {self.E / 1e6:.3g} MPa, "
                 f"κ = {self.kappa:.2g} m⁴ N⁻¹ s⁻¹ at {self.load_names}")
        pe = self.pe.Pe.to_numpy(float)
        if need in ("paper_setup", "paper_material"):
            keys = ("R_m", "e0_m") + (("E_tilde_Pa", "kappa_m4_per_N_s") if need == "paper_material" else ())
            return None if self.same_as_paper(keys) else (
                "the paper's value is for its own "
                f"{'set-up' if need == 'paper_setup' else 'gel and set-up'}; this run's is another ({setup})")
        if need in ("pe_below_1", "pe_above_1"):
            below = need == "pe_below_1"
            n = int(np.sum(pe < 1) if below else np.sum(pe > 1))
            return None if n >= 3 else (f"{n} friction datum(s) at Pe {'<' if below else '>'} 1 (the data "
                                        f"span Pe {pe.min():.3g}–{pe.max():.3g}); the check needs 3")
        if need == "peak_inside":
            edge = [f"{L:g} mN" for L, inside in zip(self.laws.load_mN, self.laws.peak_inside, strict=True)
                    if not inside]
            return None if not edge else (f"Ft is largest at the end of the velocities at {', '.join(edge)}: "
                                          "no friction peak inside the data")
        if need == "several_loads":
            return None if len(self.loads) >= 2 else f"one load ({self.load_names}): the check compares loads"
        if need == "product:discussion.extension_peak_at_sqrt3":
            if self.peak is None:
                return "needs the contact benchmark's friction maximum (benchmarks.run: true)"
            return None
        if need.startswith("product:"):
            return None
        raise ValueError(f"claims: unknown need {need!r}")

    def scales(self, Fn):
        """The static scales of the run's set-up (the truth's R, e0, Ẽ, κ) at load(s) Fn [N]."""
        return static_scales(self.R, self.e0, self.E, self.kappa, Fn)

    def loads_note(self, template: str = " at {}") -> str:
        """The run's loads in `template` when they are not the paper's (values per load then need their
        loads named), else nothing."""
        same = len(self.loads) == len(PAPER_LOADS_MN) and np.allclose(self.loads, PAPER_LOADS_MN, rtol=1e-12)
        return "" if same else template.format(self.load_names)

    @cached_property
    def regimes(self) -> pd.DataFrame:
        return regime_points(self.pe)

    @cached_property
    def laws(self) -> pd.DataFrame:
        return friction_power_laws(self.friction)

    @cached_property
    def pe_top(self) -> float:
        return float(self.pe.Pe.max())

    @cached_property
    def vbar_peak(self) -> float:
        """v/v_c of the branch's friction maximum."""
        return float(self.branch.vbar.iloc[int(np.argmax(self.branch.Ft_over_Fn.to_numpy()))])

    @cached_property
    def vbar_top(self) -> float:
        """The largest v/v_c of the friction data (v_c of the truth at each datum's load)."""
        return float(max(v * 1e-3 / float(self.scales(L * 1e-3).v_c)
                         for L, v in zip(self.friction.load_mN, self.friction.v_mm_s, strict=True)))
