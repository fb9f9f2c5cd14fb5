"""Contact radii measured on rendered contact images: bias, spread and time per image.

One row per case and crescent-grey method: a contact of rear aspect ratio ζ
(`contact_at_zeta`; ζ = 1 the static disk) rendered by `scenes.render` with front
radius `a_px` pixels of `pixel_um` µm under a sphere of radius `R_m`, by the
noise-free camera (`photons_full_scale` 1e15, no read noise: 12-bit rounding only;
seed 0) or the default `Camera` (seeds 0 … n_seeds − 1), then measured by
`scenes.measure` with the crescent's grey fitted (`crescent_grey` "fitted") or
given as the fringe law's grey of the 60 nm gap ("given"), on the same images.

The image is square (`size_rule` "faded border"): `size_px` = max(600, the even size
holding the circle of gap 0.15 µm, past the first dark fringe, with 40 px margin, and
with the gap ≥ 2 h_c ≈ 1.03 µm on its border (the rings faded there to e⁻⁴, as
`measure`, which reads the far-field grey and the noise on the border, needs);
`border_gap_um` the least gap on the border. Cases needing more than `MAX_SIZE` px are
recorded with a `skipped` reason, not measured. `size_rule` "fixed": the 600 px camera
with 0.5 µm pixels, rings on the border (outside `measure`'s conditions: how it fails).

Columns: errors measured − true in pixels, over the images of the case (`n_ok` of
`n_seeds` measured without error; the errors' messages in `error`): `bias_*`
their mean, `sd_*` their SD (NaN with one image), `mean_se_*` the mean standard
error the measurement reports; b is over every image (an unresolved b is the
middle of the interval the image allows), `*_b_resolved_*` over the images whose b
is `b_resolved` only; `pull_b_sd` the SD of (b − b_true)/b_se over those;
`crescent_px` = a − b true; `worst_seed_b` the seed of the largest |error of b|;
`mean_chi2`, `mean_nit` the fit's reduced χ² and iterations;
`time_render_s` (shared by both methods) and `time_measure_s` the median per image
(the first render and measurement of the run, outside any case, is not timed).

Case sets: `quick` a smoke set (one case skipped); `report` (the default, ~50 s) at
R = 25.9 mm: ζ from ζ∞ + 0.01 to 1 at a = 20 and 100 px and the paper's 2 µm pixel,
a = 50 and 300 px at the larger ζ, the narrow crescents (a − b of 0.6 to 2 px at a = 20
to 100 px), the pixel sizes 0.5, 1, 4 µm at a = 30 px (and 300 px at 4 µm), and the fixed
600 px images;
`full` (~10 min) the whole grid ζ × a × pixel at R = 25.9 mm, a subset at R = 5 and
50 mm, and the fixed 600 px images.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

import poroslide
from _common import parser, pick, write_csv
from poroslide import scenes
from poroslide.contact.branch import contact_at_zeta, zeta_limit
from poroslide.contact.unit import ContactSolverError
from poroslide.scenes import Camera, measure, render

R_PAPER = 25.9e-3
P0 = 1e5
#: The crescent's water gap [m] and its grey by the fringe law (the "given" method).
CRESCENT_GAP = 60e-9
FRINGE_GREY = float(scenes._fringe(CRESCENT_GAP))
#: The image holds the circle of this gap [m] (past the first dark fringe) with MARGIN_PX around it ...
RING_GAP = 0.15e-6
MARGIN_PX = 40
#: ... and its border lies where the gap is at least this [m]: the rings faded there to e^-4 = 2 % of
#: the grey, as `measure` needs (its far-field grey and noise are read on the border).
BORDER_GAP = 2 * scenes.COHERENCE
MIN_SIZE = 600
#: Largest image [px] of each case set: a case needing more is skipped (a row with the reason).
MAX_SIZE = {"quick": 800, "report": 1200, "full": 1600}
CAMERAS = {"noise-free": {"photons_full_scale": 1e15, "read_noise": 0.0}, "default": {}}
ZETA_INF = zeta_limit()


@dataclass(frozen=True)
class Case:
    zeta: float
    a_px: float
    pixel: float           # [m]
    R: float               # [m]
    camera: str            # key of CAMERAS
    size: int | None = None  # None: `image_size`; else this (the field of view of a fixed camera)


def image_size(a_px: float, pixel: float, R: float) -> int:
    """max(MIN_SIZE, the even size holding the first fringes with MARGIN_PX, and a faded border)."""
    q = pixel**2 / (2 * R)  # gap per px² [m]
    rings = math.sqrt(a_px**2 + RING_GAP / q) + MARGIN_PX
    border = math.sqrt(a_px**2 + BORDER_GAP / q)
    return max(MIN_SIZE, 2 * math.ceil(max(rings, border)))


def border_gap(a_px: float, pixel: float, R: float, size: int) -> float:
    """The gap [m] at the middle of the image's edge (its least)."""
    return ((size / 2) ** 2 - a_px**2) * pixel**2 / (2 * R)


def grid(zetas, a_pxs, pixels_um, Rs, cameras=tuple(CAMERAS), size=None):
    return [Case(z, a, p * 1e-6, R, cam, size) for cam in cameras for R in Rs for p in pixels_um
            for z in zetas for a in a_pxs]


def cases(args):
    z_low = round(ZETA_INF + 0.01, 4)
    zetas = [z_low, 0.6, 0.8, 0.9, 0.95, 0.97, 0.99, 1.0]
    narrow = (grid([0.96], [20, 30, 50], [2], [R_PAPER]) + grid([0.95, 0.97, 0.98], [30], [2], [R_PAPER])
              + grid([0.98], [50, 100], [2], [R_PAPER]))
    # the 600 px camera with 0.5 µm pixels: rings on the border (outside `measure`'s conditions)
    small_field = [Case(0.9, 30, 0.5e-6, R_PAPER, cam, MIN_SIZE) for cam in CAMERAS] + [
        Case(0.97, 100, 0.5e-6, R_PAPER, "noise-free", MIN_SIZE)]
    quick = (grid([z_low, 0.95, 1.0], [20, 100], [2], [R_PAPER], ["noise-free"])
             + grid([0.97], [50], [2], [R_PAPER], ["default"])
             + grid([0.9], [300], [0.5], [R_PAPER], ["noise-free"]))  # skipped: too large an image
    report = (grid(zetas, [20, 100], [2], [R_PAPER])
              + grid([0.9, 0.95, 0.97, 0.99, 1.0], [50], [2], [R_PAPER])
              + grid([0.97, 1.0], [300], [2], [R_PAPER]) + narrow + grid([0.9], [30], [1, 4], [R_PAPER])
              + grid([0.97], [30], [0.5, 1, 4], [R_PAPER]) + grid([0.97], [300], [4], [R_PAPER])
              + small_field)
    full = (grid(zetas + [0.96, 0.98], [20, 30, 50, 100, 200, 300], [0.5, 1, 2, 4], [R_PAPER])
            + grid([z_low, 0.9, 0.97, 1.0], [20, 100, 300], [0.5, 1, 2, 4], [5e-3, 50e-3]) + small_field)
    out = pick(args, quick=quick, report=report, full=full)
    return list(dict.fromkeys(out))  # the report's sets overlap: each case once


_contacts = {}


def contact(zeta: float):
    if zeta not in _contacts:
        _contacts[zeta] = poroslide.contact_at_velocity(0.5) if zeta == 1.0 else contact_at_zeta(zeta)
    return _contacts[zeta]


def _mean(v):
    return float(np.mean(v)) if len(v) else math.nan


def _sd(v):
    return float(np.std(v, ddof=1)) if len(v) > 1 else math.nan


def _max_abs(v):
    return float(np.max(np.abs(v))) if len(v) else math.nan


def run_case(case: Case, n_seeds: int, max_size: int) -> list[dict]:
    """The case's two rows (crescent grey fitted, given)."""
    size = case.size or image_size(case.a_px, case.pixel, case.R)
    base = {"zeta": case.zeta, "a_px": case.a_px, "pixel_um": case.pixel * 1e6, "R_m": case.R,
            "camera": case.camera, "n_seeds": n_seeds, "size_px": size,
            "size_rule": "fixed" if case.size else "faded border",
            "border_gap_um": border_gap(case.a_px, case.pixel, case.R, size) * 1e6,
            "crescent_px": case.a_px * (1 - case.zeta)}
    methods = {"fitted": None, "given": FRINGE_GREY}
    if size > max_size:
        why = f"image of {size} px needed (> {max_size})"
        return [dict(base, crescent_grey=name, skipped=why) for name in methods]
    try:
        c = contact(case.zeta)
    except (ValueError, ContactSolverError) as e:  # the solver's failure is the case's result
        return [dict(base, crescent_grey=name, error=f"contact: {type(e).__name__}: {e}") for name in methods]
    camera = Camera(size=size, pixel=case.pixel, **CAMERAS[case.camera])
    a0 = case.a_px * case.pixel / c.abar
    seeds = range(n_seeds)
    t_render, results = [], {name: [] for name in methods}
    truth = None
    for seed in seeds:
        t = time.perf_counter()
        scene = render(c, a0=a0, R=case.R, p0=P0, camera=camera, crescent_gap=CRESCENT_GAP, seed=seed)
        t_render.append(time.perf_counter() - t)
        truth = scene
        for name, grey in methods.items():
            t = time.perf_counter()
            try:
                m = measure(scene.image, case.pixel, case.R, crescent_grey=grey)
            except ValueError as e:
                results[name].append((seed, None, time.perf_counter() - t, str(e)))
            else:
                results[name].append((seed, m, time.perf_counter() - t, None))
    p = case.pixel
    base.update(crescent_px=(truth.a - truth.b) / p, time_render_s=float(np.median(t_render)))
    rows = []
    for name, res in results.items():
        ok = [(s, m) for s, m, _, err in res if err is None]
        errors = "; ".join(f"seed {s}: {err}" for s, _, _, err in res if err is not None)
        ea = np.array([(m.a - truth.a) / p for _, m in ok])
        eb = np.array([(m.b - truth.b) / p for _, m in ok])
        resolved = np.array([m.b_resolved for _, m in ok], dtype=bool)
        pull = np.array([(m.b - truth.b) / m.b_se for _, m in ok if m.b_resolved and m.b_se > 0])
        rows.append(dict(
            base, crescent_grey=name, n_ok=len(ok),
            bias_a_px=_mean(ea), sd_a_px=_sd(ea), mean_se_a_px=_mean([m.a_se / p for _, m in ok]),
            bias_b_px=_mean(eb), sd_b_px=_sd(eb), mean_se_b_px=_mean([m.b_se / p for _, m in ok]),
            max_abs_err_b_px=_max_abs(eb),
            resolved_fraction=_mean(resolved), bias_b_resolved_px=_mean(eb[resolved]),
            max_abs_err_b_resolved_px=_max_abs(eb[resolved]), pull_b_sd=_sd(pull),
            worst_seed_b=ok[int(np.argmax(np.abs(eb)))][0] if ok else math.nan,
            converged_fraction=_mean([m.converged for _, m in ok]),
            mean_chi2=_mean([m.chi2 for _, m in ok]),
            mean_nit=_mean([m.nit for _, m in ok]),
            time_measure_s=float(np.median([dt for _, _, dt, _ in res])),
            error=errors))
    return rows


def _worst(df, col, label, n=3):
    d = df.dropna(subset=[col])
    if d.empty:
        return
    d = d.reindex(d[col].abs().sort_values(ascending=False).index).head(n)
    for _, r in d.iterrows():
        print(f"    {label} {r[col]:+.4f} px: zeta={r.zeta:g} a_px={r.a_px:g} pixel_um={r.pixel_um:g} "
              f"R_m={r.R_m:g} camera={r.camera} crescent_grey={r.crescent_grey} "
              f"crescent_px={r.crescent_px:.3f} resolved={r.resolved_fraction:.2f} "
              f"worst_seed_b={r.worst_seed_b:g}")


def summary(df: pd.DataFrame, elapsed: float) -> None:
    print(f"bench_radii: {len(df) // 2} cases, {elapsed:.1f} s")
    done = df[df.skipped.isna() & (df.size_rule == "faded border")]
    for (cam, mode), d in done.groupby(["camera", "crescent_grey"], sort=False):
        wide = d[d.crescent_px >= 1]
        narrow = d[(d.crescent_px >= 1) & (d.crescent_px <= 3)]
        print(f"  {cam}, crescent grey {mode}: {len(d)} cases, {int(d.n_ok.sum())} images measured")
        print(f"    max |bias a| {d.bias_a_px.abs().max():.4f} px; max |bias b| on resolved crescents >= 1 "
              f"px {wide.bias_b_resolved_px.abs().max():.4f} px, on 1-3 px crescents "
              f"{narrow.bias_b_resolved_px.abs().max():.4f} px (max |err| of resolved b there "
              f"{narrow.max_abs_err_b_resolved_px.max():.4f} px); unresolved fraction "
              f"{1 - d.resolved_fraction.mean():.3f} (1-3 px crescents "
              f"{1 - narrow.resolved_fraction.mean():.3f}, < 1 px "
              f"{1 - d[d.crescent_px < 1].resolved_fraction.mean():.3f})")
        print(f"    median time per image: render {d.time_render_s.median():.3f} s, "
              f"measure {d.time_measure_s.median():.3f} s")
        _worst(d, "bias_a_px", "bias a")
        _worst(wide, "bias_b_resolved_px", "bias b (resolved)")
    flagged = done[(done.bias_a_px.abs() > 0.05) | (done.bias_b_resolved_px.abs() > 0.05)
                   | ((done.crescent_px <= 3) & (done.max_abs_err_b_resolved_px > 0.3))]
    print(f"  cases with |bias a| or |bias b resolved| > 0.05 px, or a resolved b of a <= 3 px crescent "
          f"off by > 0.3 px: {len(flagged)}")
    for _, r in flagged.iterrows():
        print(f"    zeta={r.zeta:g} a_px={r.a_px:g} pixel_um={r.pixel_um:g} R_m={r.R_m:g} camera={r.camera} "
              f"crescent_grey={r.crescent_grey} crescent_px={r.crescent_px:.3f}: bias a {r.bias_a_px:+.4f}, "
              f"bias b resolved {r.bias_b_resolved_px:+.4f}, max |err b resolved| "
              f"{r.max_abs_err_b_resolved_px:.4f} (resolved {r.resolved_fraction:.2f}, worst seed "
              f"{r.worst_seed_b:g})")
    fixed = df[df.skipped.isna() & (df.size_rule == "fixed")]
    if len(fixed):
        print("  fixed-size images (rings on the border; not in the statistics above):")
    for _, r in fixed.iterrows():
        print(f"    zeta={r.zeta:g} a_px={r.a_px:g} pixel_um={r.pixel_um:g} size_px={r.size_px} "
              f"border gap {r.border_gap_um:.2f} um, camera={r.camera} crescent_grey={r.crescent_grey}: "
              f"bias a {r.bias_a_px:+.4f}, bias b {r.bias_b_px:+.4f} (resolved {r.resolved_fraction:.2f}), "
              f"chi2 {r.mean_chi2:.3g}")
    errs = df[df.error != ""]
    print(f"  cases with errors: {len(errs)}")
    for _, r in errs.iterrows():
        print(f"    zeta={r.zeta:g} a_px={r.a_px:g} pixel_um={r.pixel_um:g} R_m={r.R_m:g} camera={r.camera} "
              f"crescent_grey={r.crescent_grey}: {r.error}")
    for _, r in df[df.skipped.notna() & (df.crescent_grey == "fitted")].iterrows():
        print(f"  skipped: zeta={r.zeta:g} a_px={r.a_px:g} pixel_um={r.pixel_um:g} R_m={r.R_m:g} "
              f"camera={r.camera}: {r.skipped}")


def main():
    args = parser(__doc__, "results/benchmarks/radii.csv").parse_args()
    n_default = pick(args, quick=2, report=4, full=4)
    todo = cases(args)
    t0 = time.perf_counter()
    # warm-up (imports, caches) outside the timings
    warm = render(contact(1.0), a0=50 * 2e-6, R=R_PAPER, p0=P0, camera=Camera(), seed=0)
    measure(warm.image, 2e-6, R_PAPER)
    rows = []
    for case in todo:
        rows += run_case(case, 1 if case.camera == "noise-free" else n_default, MAX_SIZE[args.case_set])
    df = pd.DataFrame(rows)
    for col in ("error", "skipped"):
        if col not in df:
            df[col] = pd.Series(dtype=object)
    df["error"] = df["error"].fillna("")
    write_csv(df, args.out)
    summary(df, time.perf_counter() - t0)


if __name__ == "__main__":
    main()
