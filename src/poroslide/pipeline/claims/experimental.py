"""Claims of the paper's experimental details: the swollen film's thickness and its water content."""

from __future__ import annotations

from ... import paper
from .registry import claim
from .verdicts import about, fmt, judged

#: Loads [mN] of the paper's cavitation observations (Results ¶3).
CAVITATION_LOADS_MN = tuple(1e3 * F for F in paper.CAVITATION_LOADS)


@claim("experimental.swollen_thickness", "Experimental: synthesis ¶3",
       "swollen thickness from dry thickness and swelling ratio",
       f"{paper.DRY_THICKNESS * 1e6:g} µm × {paper.SWELLING_RATIO:g} ≈ {paper.E0 * 1e6:g} µm")
def swollen_thickness(run):
    e = paper.DRY_THICKNESS * paper.SWELLING_RATIO
    return judged(about(e, paper.E0), f"{e * 1e6:.3f} µm",
                  f"{100 * (e / paper.E0 - 1):+.1f} % from the stated {paper.E0 * 1e6:g} µm", "arithmetic")


@claim("experimental.water_content", "Experimental: friction set-up ¶2",
       "the water content φ stays above the glass-transition threshold during sliding",
       f"φ > {paper.WATER_CONTENT_GLASS:g}", needs=('paper_setup',))
def water_content(run):
    """Lowest water volume fraction φ = 1 − (e0/S)/(e0 − δ) per data load (δ = a²/2R of the largest measured
    a) and at the largest cavitation load's static δ∞ (the most compressed film)."""
    phi = lambda delta: 1 - (1 / paper.SWELLING_RATIO) / (1 - delta / run.e0)  # noqa: E731
    a_max = run.friction.groupby("load_mN").a_um.max() * 1e-6
    phi_data = phi(a_max**2 / (2 * run.R))
    phi_cav = float(phi(float(run.scales(max(paper.CAVITATION_LOADS)).delta_inf)))
    lowest = min(phi_data.min(), phi_cav)
    ok = lowest > paper.WATER_CONTENT_GLASS
    return judged(
        ok,
        f"lowest φ (contact centre, largest indentation δ of the friction data) {fmt(phi_data)} at "
        f"{fmt(phi_data.index, 'mN', None)}; {phi_cav:.3f} at {max(CAVITATION_LOADS_MN):g} mN (static)",
        f"φ ≥ {lowest:.3f} {'>' if ok else '≤'} {paper.WATER_CONTENT_GLASS:g}: the film loses water where it "
        "is most compressed, at the centre of the static contact",
        "φ = 1 − (e0/S)/(e0 − δ): polymer volume per area e0/S conserved (S = swelling ratio), water "
        "drained by the compression δ = a²/(2R) (measured a; δ∞ at the largest cavitation load)")
