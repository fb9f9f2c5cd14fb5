"""The offline explorer page: the contact and friction of any gel, computed in the browser.

`build_page` writes one self-contained HTML file (no network, no external script or font; it
works from ``file://``): the page's script (``explorer_page/explorer.js``) evaluates the same
numbers as `poroslide.api.predict_sliding` (α ≡ 0) from what the library ships, embedded as
JSON by this module, so that there is one source of them:

- the Chebyshev series of the Pe > 1 branch and their bounds (`poroslide.branch_interp`);
- the plausible ranges of a hydrogel film and their hints (`poroslide.material`);
- the static scales δ∞, a0, τ, v_c, re-implemented from `poroslide.indentation.static_scales`
  (a few lines; tests/test_explorer.py compares every number of the page with the library in
  headless Chromium).

The page opens pre-filled with a set-up (`defaults`) and reads another from its query string:
``?R_m=…&e0_m=…&E_tilde_Pa=…&kappa_m4_per_N_s=…&Fn_N=0.05,0.2&v_m_s=1e-6,1e-5`` (or
``v_min_m_s``, ``v_max_m_s``, ``n_v`` for a log-spaced range). Its table ``id="predictions"``
holds the numbers at 17 significant digits.
"""

from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from ... import __version__
from ...branch_interp import ERROR_BOUND, SHEAR_ERROR_BOUND, VBAR_MAX, branch
from ...material import _INPUT_HINT, PLAUSIBLE, Material
from ..workflow.io import atomic_path

#: The page's default number of velocities.
N_VELOCITIES = 200
#: Loads the page takes at most (one colour each).
MAX_LOADS = 8
#: The workflow's page spans at least this range of v/v_c at every load, and the data's velocities.
V_AROUND = (0.1, 100.0)


__all__ = ["page_data", "build_page", "write_page", "run_setup", "N_VELOCITIES", "MAX_LOADS"]


def _asset(name: str) -> str:
    return resources.files(__package__).joinpath("explorer_page", name).read_text(encoding="utf-8")


def page_data(
    material: Material, loads_N, v_range_m_s, source: str, n_velocities: int = N_VELOCITIES
) -> dict:
    """The JSON the page embeds: the shipped branch, the plausible ranges and the set-up it opens with.

    Parameters
    ----------
    material : Material
        The set-up and gel the page opens with.
    loads_N : sequence of float
        Its loads [N] (1 to `MAX_LOADS`).
    v_range_m_s : (float, float)
        Its velocity range [m/s], slowest first.
    source : str
        One sentence saying where these values come from (shown at the top of the page).
    n_velocities : int
        Number of log-spaced velocities it opens with.

    Returns
    -------
    dict
        JSON-ready: ``branch``, ``plausible``, ``hints``, ``defaults``, ``source``, ``max_loads``.

    Raises
    ------
    ValueError
        For no load or more than `MAX_LOADS`, a velocity range that is not 0 < slowest < fastest,
        or a load that indents deeper than the film (`Material.check`).
    """
    loads = [float(F) for F in loads_N]
    if not 1 <= len(loads) <= MAX_LOADS:
        raise ValueError(f"loads_N: the page takes 1 to {MAX_LOADS} loads, got {len(loads)}")
    lo, hi = (float(v) for v in v_range_m_s)
    if not (0 < lo < hi and math.isfinite(hi)):
        raise ValueError(f"v_range_m_s must be 0 < slowest < fastest, got ({lo!r}, {hi!r})")
    material.check(loads, plausible=False)  # a load deeper than the film fails here, not in the page
    b = branch()
    return {
        "branch": {
            "u_max": b.u_max,
            "coef_w": b.coef_w.tolist(),
            "coef_lna": b.coef_lna.tolist(),
            "coef_lns": b.coef_lns.tolist(),
            "error_bound": ERROR_BOUND,
            "shear_error_bound": SHEAR_ERROR_BOUND,
            "vbar_max": VBAR_MAX,
        },
        "plausible": {key: list(PLAUSIBLE[key][:3]) for key in ("Ẽ", "κ", "a0/R")},
        "hints": dict(_INPUT_HINT),
        "defaults": {
            **material.to_dict(),
            "Fn_N": loads,
            "v_min_m_s": lo,
            "v_max_m_s": hi,
            "n_v": int(n_velocities),
        },
        "source": source,
        "max_loads": MAX_LOADS,
    }


def _power(x: float) -> str:
    """1e-10 as "1e−10" (a minus sign, no leading zero in the exponent)."""
    mantissa, exponent = f"{x:.0e}".split("e")
    return f"{mantissa}e{int(exponent)}".replace("-", "−")


def _range(key: str) -> str:
    lo, hi = PLAUSIBLE[key][:2]
    return f"{lo:g}–{hi:g}"


def build_page(data: dict) -> str:
    """The page's HTML: template, style, script and data in one file.

    Parameters
    ----------
    data : dict
        What the page embeds (`page_data`).

    Returns
    -------
    str
        The whole page.
    """
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"), allow_nan=False)
    # inside <script type="application/json">: a "</" in a string (the source line) must not close it
    text = text.replace("</", "<\\/")
    ft_bound = 0.5 * SHEAR_ERROR_BOUND  # Ft/Fn = √S: half of S's relative bound
    fill = {
        "@VERSION@": __version__,
        "@ERROR_BOUND@": _power(ERROR_BOUND),
        "@FT_BOUND@": _power(ft_bound),
        "@VBAR_MAX@": f"{VBAR_MAX:g}",
        "@MAX_LOADS@": str(MAX_LOADS),
        "@E_RANGE@": _range("Ẽ"),
        "@K_RANGE@": _range("κ"),
        "@A_RANGE@": _range("a0/R"),
        "@CSS@": _asset("explorer.css"),
        "@JS@": _asset("explorer.js"),
    }
    html = _asset("page.html")
    for key, value in fill.items():
        html = html.replace(key, value)
    return html.replace("@DATA@", text)


def write_page(
    path: str | Path, material: Material, loads_N, v_range_m_s, source: str, n_velocities: int = N_VELOCITIES
) -> Path:
    """Build the page for a set-up and write it atomically to `path`.

    Parameters
    ----------
    path : str or os.PathLike
        The HTML file to write (its folder is made if needed).
    material : Material
        The set-up and gel the page opens with.
    loads_N : sequence of float
        Its loads [N].
    v_range_m_s : (float, float)
        Its velocity range [m/s], slowest first.
    source : str
        One sentence saying where these values come from.
    n_velocities : int
        Number of log-spaced velocities it opens with.

    Returns
    -------
    pathlib.Path
        `path`.

    Raises
    ------
    ValueError
        As `page_data`, before anything is written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     page = write_page(pathlib.Path(tmp) / "index.html", gel, [0.03, 0.12], (1e-7, 1e-3), "My gel.")
    ...     print(page.stat().st_size < 300_000, "explorer-data" in page.read_text())
    True True
    """
    html = build_page(page_data(material, loads_N, v_range_m_s, source, n_velocities))
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(html, encoding="utf-8")
    return path


def run_setup(friction, material: dict, truth: dict | None) -> dict:
    """What the workflow's page opens with: this run's set-up, loads and velocity range.

    Parameters
    ----------
    friction : pandas.DataFrame
        The run's friction data (`poroslide.pipeline.workflow.io.read_friction`): its loads and
        the range of its velocities, which the page's range covers together with 0.1 to 100 v_c
        of every load (`V_AROUND`).
    material : dict
        The fitted material (``results/fit/material.json``): R, e0 and, without `truth`, Ẽ and κ.
    truth : dict or None
        Synthetic mode: the material the data were drawn from (``data_synthetic/truth.json``),
        which the page opens with; None in real-data mode, where it opens with the fit.

    Returns
    -------
    dict
        The keyword arguments of `write_page` but the path: material, loads_N, v_range_m_s, source.
    """
    loads_mN = sorted({float(x) for x in friction["load_mN"]})
    if len(loads_mN) > MAX_LOADS:  # the page's colours: every load cannot be shown at once
        pick = sorted({round(i * (len(loads_mN) - 1) / (MAX_LOADS - 1)) for i in range(MAX_LOADS)})
        shown = f"{MAX_LOADS} of its {len(loads_mN)} loads"
        loads_mN = [loads_mN[i] for i in pick]
    else:
        shown = "its load" + ("s" if len(loads_mN) > 1 else "")
    gel = truth if truth is not None else material
    m = Material(
        R=material["R_m"], e0=material["e0_m"], E_tilde=gel["E_tilde_Pa"], kappa=gel["kappa_m4_per_N_s"]
    )
    v = friction["v_mm_s"].to_numpy(float) * 1e-3
    v_c = m.scales(np.asarray(loads_mN) * 1e-3).v_c
    # the data's velocities and the branch around every load's v_c (both regimes and the friction
    # peak at ~1.7 v_c), within the shipped branch (v/v_c <= VBAR_MAX at the lightest load's v_c)
    cap = 0.5 * VBAR_MAX * float(v_c.min())
    lo = min(float(v.min()), V_AROUND[0] * float(v_c.min()))
    hi = min(max(float(v.max()), V_AROUND[1] * float(v_c.max())), cap)
    lo = 10.0 ** math.floor(math.log10(lo))  # whole decades outward, as a reader would type them
    hi = min(10.0 ** math.ceil(math.log10(hi)), float(f"{cap * (1 - 1e-9):.1e}"))
    setup = (
        f"R = {m.R * 1e3:.4g} mm, e0 = {m.e0 * 1e6:.4g} µm, {shown} "
        f"({', '.join(f'{F:g}' for F in loads_mN)} mN), velocities from {lo * 1e3:.3g} to "
        f"{hi * 1e3:.3g} mm/s (its friction data's, {float(v.min()) * 1e3:.3g} to "
        f"{float(v.max()) * 1e3:.3g} mm/s, and "
        f"{V_AROUND[0]:g} to {V_AROUND[1]:g} v_c of every load)"
    )
    if truth is not None:
        source = (
            f"Opened with this run's set-up: {setup}, and the material its synthetic data were drawn "
            f"from: Ẽ = {m.E_tilde / 1e6:.4g} MPa, κ = {m.kappa:.3g} m⁴/(N s). Change any value below."
        )
    else:
        source = (
            f"Opened with your run's set-up: {setup}, and the material fitted to your indentation data: "
            f"Ẽ = {m.E_tilde / 1e6:.4g} ± {material['E_tilde_se_Pa'] / 1e6:.2g} MPa, κ = {m.kappa:.3g} "
            f"± {material['kappa_se_m4_per_N_s']:.2g} m⁴/(N s). Change any value below."
        )
    return dict(material=m, loads_N=[F * 1e-3 for F in loads_mN], v_range_m_s=(lo, hi), source=source)
