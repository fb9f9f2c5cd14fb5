"""Claims of the paper's Results on friction against velocity (Fig. 2) and cavitation (Fig. 3)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ... import incompressible, paper
from .compute import PAPER_LOADS_MN, SWEEP_PER_DECADE, contact_v, min_pressure, regime_exponent, vbar_grid
from .experimental import CAVITATION_LOADS_MN
from .registry import claim
from .verdicts import Result, about, extension, fmt, graded, judged

#: The paper's friction-peak velocities [mm/s] at its loads, and its cavitation onsets [mm/s].
PAPER_VC_MM_S = np.array([1e3 * v for v in paper.V_PEAK])
CAVITATION_V_MM_S = tuple(1e3 * v for v in paper.CAVITATION_ONSET_V)


def _paper_variation():
    """max/min Ft per paper load from the paper's own laws (Fig. 2): FT_EXPONENT_LOW from the slowest
    velocity to its peak, FT_EXPONENT_HIGH from the peak to the fastest velocity."""
    v_lo, v_hi = paper.VELOCITY_RANGE
    return np.array([1.0 / min((v_lo / vp) ** paper.FT_EXPONENT_LOW, (v_hi / vp) ** paper.FT_EXPONENT_HIGH)
                     for vp in paper.V_PEAK])


@claim("friction.variation_over_velocities", "Results ¶1 (Fig. 2)",
       "Ft varies by more than an order of magnitude over the velocity range", "max/min Ft > 10 per load")
def variation_over_velocities(run):
    g = run.friction.groupby("load_mN").Ft_mN
    var = g.max() / g.min()
    spread = ("vary by more than 10×" if (var > 10).all()
              else f"vary only {var.min():.2g}–{var.max():.2g}× per load")
    return extension(
        f"max/min Ft of the synthetic data: {fmt(var.values)} at {fmt(var.index, 'mN', None)}",
        f"the data {spread} (the fall above v_c is the extension's); the paper's own exponents over its "
        f"velocity range from its peaks give {fmt(_paper_variation(), digits=2)}× "
        f"({fmt(PAPER_LOADS_MN, 'mN', None)})",
        "max/min of Ft per load over the friction dataset; the paper's two power laws (Fig. 2) from its "
        "v_c to the ends of its velocity range")


@claim("friction.critical_velocity", "Results ¶1 (Fig. 2, 4)",
       "critical velocity v_c (friction peak), slightly decreasing with load, for "
       + fmt(PAPER_LOADS_MN, "mN", None),
       fmt(PAPER_VC_MM_S, "mm/s"), needs=('paper_material',))
def critical_velocity(run):
    """The model's v_c with the run's material at the paper's loads; the data's peaks at the run's loads."""
    vc_model = np.asarray(run.scales(np.array(PAPER_LOADS_MN) * 1e-3).v_c) * 1e3
    peaks = dict(zip(run.laws.load_mN, run.laws.v_peak_mm_s, strict=True))
    decreasing = bool((np.diff(vc_model) < 0).all() and (np.diff(PAPER_VC_MM_S) < 0).all())
    ratio = PAPER_VC_MM_S / vc_model
    verdict = graded(about(vc_model, PAPER_VC_MM_S), decreasing)
    return Result(
        f"v_c = 4Ẽκ/a0: {fmt(vc_model, 'mm/s')}; friction peak of the synthetic data: "
        + fmt([peaks.get(L, np.nan) for L in run.loads], "mm/s") + run.loads_note(),
        verdict,
        ("v_c decreases with load as observed (∝ Fn^−¼)" if decreasing else "the load dependence differs")
        + f"; the paper's values are {ratio.min():.2g}–{ratio.max():.2g}× the model's v_c"
        + ("" if verdict == "reproduced"
           else f" (the model's peak, at v/v_c = {run.vbar_peak:.2f}, is the extension's)"),
        "Eq. v_c with the truth; argmax of Ft(v) per load")


@claim("friction.exponent_below_vc", "Results ¶1 (Fig. 2)", "exponent of Ft(v) below v_c",
       f"{paper.FT_EXPONENT_LOW:g} ± {paper.FT_EXPONENT_SE:g}", needs=('pe_below_1',))
def exponent_below_vc(run):
    k, se, n = regime_exponent(run, "rising")
    ok = abs(k - paper.FT_EXPONENT_LOW) <= paper.FT_EXPONENT_SE + 3 * se
    return judged(
        ok, f"{k:.3f} ± {se:.3f} (synthetic data, {n:.0f} points at Pe < 1); 0.5 (model)",
        f"the data's {k:.2f} ± {se:.2f} is {'within' if ok else 'outside'} {paper.FT_EXPONENT_LOW:g} ± "
        f"{paper.FT_EXPONENT_SE:g} (+3 SE); the model's law is Ft ∝ √Pe (Eq. friction:force), exponent 0.5",
        "one slope shared by the loads, fitted over the points at Pe < 1 only (pipeline.regimes); "
        "SE from the residuals or the data's stated noise, whichever is larger")


@claim("friction.exponent_above_vc", "Results ¶1 (Fig. 2)", "exponent of Ft(v) above v_c",
       f"{paper.FT_EXPONENT_HIGH:g} ± {paper.FT_EXPONENT_SE:g}", needs=('pe_above_1',))
def exponent_above_vc(run):
    k, se, n = regime_exponent(run, "falling")
    ok = abs(k - paper.FT_EXPONENT_HIGH) <= paper.FT_EXPONENT_SE + 3 * se
    return extension(
        f"{k:.3f} ± {se:.3f} (synthetic data, {run.closure}, {n:.0f} points)",
        f"the extension with {run.closure} "
        + ("gives the paper's exponent" if ok else f"decays more slowly ({k:.2f})")
        + f"; the report's closure section gives the α(ζ) that {paper.FT_EXPONENT_HIGH:g} needs",
        "one slope shared by the loads, over the points past each load's friction maximum "
        "(pipeline.regimes); SE as above")


def _frequencies(run) -> dict:
    """max v/a0 (fitted a0) and max v/a (measured a), with where the latter is and the bound there."""
    pe = run.pe
    f0 = pe.v_mm_s * 1e-3 / (pe.a0_um * 1e-6)
    fa = pe.v_mm_s * 1e-3 / (pe.a_um * 1e-6)
    k0, k = int(np.argmax(f0.to_numpy())), int(np.argmax(fa.to_numpy()))
    r = pe.iloc[k]
    bound = float(incompressible.bound_ratio(run.R, run.e0, run.E, r.load_mN * 1e-3, nu=paper.NU)[0])
    return dict(with_a0=float(f0.iloc[k0]), a0_um=float(pe.a0_um.iloc[k0]), load0=float(pe.load_mN.iloc[k0]),
                with_a=float(fa.iloc[k]), load=float(r.load_mN), v=float(r.v_mm_s),
                a_over_a0=float(r.a_over_a0), bound=bound)


@claim("friction.contact_frequency", "Results ¶1",
       "characteristic contact frequency v/a (a: a characteristic contact size)",
       f"< {paper.CONTACT_FREQUENCY_MAX:g} Hz")
def contact_frequency(run):
    f = _frequencies(run)
    ok = f["with_a0"] < paper.CONTACT_FREQUENCY_MAX
    where = (f"already below the incompressible bound (a/a0 = {f['a_over_a0']:.3f} < {f['bound']:.3f})"
             if f["a_over_a0"] < f["bound"] else f"above the incompressible bound {f['bound']:.3f}")
    return judged(
        ok,
        f"max v/a0 = {f['with_a0']:.2f} Hz (a0 = {f['a0_um']:.1f} µm, {f['load0']:g} mN); with the measured "
        f"a: max v/a = {f['with_a']:.1f} Hz ({f['load']:g} mN, {f['v']:g} mm/s, a/a0 = {f['a_over_a0']:.3f})",
        f"with the paper's characteristic size a0, v/a0 {'<' if ok else '≥'} "
        f"{paper.CONTACT_FREQUENCY_MAX:g} Hz; the {f['with_a']:.1f} Hz uses a contact {where}",
        "v/a0 with the fitted a0 and v/a with the measured a over the friction dataset; "
        "poroslide.incompressible.bound_ratio")


@lru_cache(maxsize=1)
def strongest_suction() -> tuple[float, float]:
    """(v̄*, min p̄ there): where the trailing suction of the branch is strongest, a property of the model
    alone (p̄ is normalized by p0). Grid of SWEEP_PER_DECADE points per decade of v̄, refined by a bounded
    minimization in ln v̄ between the grid neighbours of the grid's minimum."""
    from scipy.optimize import minimize_scalar

    grid = np.array([10 ** (k / SWEEP_PER_DECADE) for k in range(0, 2 * SWEEP_PER_DECADE + 1)])
    p = np.array([min_pressure(contact_v(vb)) for vb in grid])
    k = int(np.argmin(p))
    if k in (0, len(grid) - 1):
        raise ValueError(f"the strongest suction is at the edge of v̄ = {grid[0]:g}..{grid[-1]:g}")
    res = minimize_scalar(lambda u: min_pressure(contact_v(float(np.exp(u)))), method="bounded",
                          bounds=(np.log(grid[k - 1]), np.log(grid[k + 1])), options=dict(xatol=1e-4))
    return float(np.exp(res.x)), float(res.fun)


def _cavitation(run) -> list[dict]:
    """Per paper cavitation load, with the run's material: the strongest trailing suction over v, where it
    is, its value at the paper's onset velocity, and the lowest v at which the suction is already that
    strong (log interpolation on the rising side of the suction, below v̄*)."""
    vbar_star, pbar_star = strongest_suction()
    rising = np.array([vb for vb in vbar_grid(run) if vb < vbar_star])
    p_rising = np.array([min_pressure(contact_v(vb)) for vb in rising])  # decreasing in v̄
    out = []
    for F, v_on in zip(paper.CAVITATION_LOADS, paper.CAVITATION_ONSET_V, strict=True):
        sc = run.scales(F)
        pbar_on = min_pressure(contact_v(v_on / float(sc.v_c)))
        vbar_from = float(np.exp(np.interp(-pbar_on, -p_rising, np.log(rising)))) if len(rising) else np.nan
        out.append(dict(load=F * 1e3, p_min=pbar_star * float(sc.p0),
                        v_strongest=vbar_star * float(sc.v_c) * 1e3, vbar=vbar_star, v_onset=v_on * 1e3,
                        p_onset=pbar_on * float(sc.p0), v_from=vbar_from * float(sc.v_c) * 1e3))
    return out


@claim("friction.cavitation_onset", "Results ¶3 (Fig. 3)",
       "cavitation at the rear above a threshold velocity",
       "Fn ≳ 700 mN; above "
       + " and ".join(f"{v:g} mm/s ({L:g} mN)"
                      for L, v in zip(CAVITATION_LOADS_MN, CAVITATION_V_MM_S, strict=True)),
       needs=('paper_material',))
def cavitation_onset(run):
    cav = _cavitation(run)
    below = all(c["v_strongest"] < c["v_onset"] for c in cav)
    return judged(
        not below,
        "; ".join(f"{c['load']:g} mN: strongest suction {c['p_min'] / 1e6:.2f} MPa at "
                  f"{c['v_strongest']:.2g} mm/s (v/v_c ≈ {c['vbar']:.2g}), {c['p_onset'] / 1e6:.2f} MPa at "
                  f"the observed onset {c['v_onset']:g} mm/s, a suction as strong from "
                  f"{c['v_from']:.2g} mm/s on" for c in cav),
        ("the model's suction still grows at the observed onset velocities",
         f"in the model the trailing suction is strongest near v_c (at v/v_c = {cav[0]['vbar']:.2f}) and "
         "weakens at higher v, so a pressure threshold reached at the observed onset would be reached at "
         "lower velocities first: the model would cavitate below, not above, the observed onset velocity"),
        "min p = p0 min p̄ on the trailing axis along the branch (contact solver; v/v_c of the strongest "
        "suction by bounded minimization); 'from': lowest v where min p reaches its value at the onset")

