"""Synthetic datasets drawn from the model with seeded noise (MODEL §1–4).

- Indentation: a(t) = a0 √u(t/τ) at each load, plus Gaussian noise on a.
- Friction: at each load and velocity, the steady contact at v̄ = v/v_c
  (`contact_at_velocity`) and Ft = Fn · Ft/Fn(contact, α) with log-normal
  relative noise. The radii a and b are measured, as in the experiment, on a
  contact image rendered from the contact (`scenes.render`, camera noise
  included; `radii="scenes"`), or, faster, drawn as a = ā a0 and b = ζ a plus
  Gaussian noise (`radii="noise"`). Above Pe = 1 the friction law is this
  project's extension of the paper (MODEL §4).

Each dataset draws from its own stream, ``numpy.random.default_rng([seed, k])``,
so the same seed and configuration give the same numbers, and changing one
dataset's settings leaves the other's draws unchanged. The steady contacts are
solved once per (v̄, rtol) in a process and reused by later datasets (the draws
differ, the model does not).
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np

from . import _checks
from .contact import contact_at_velocity
from .errors import DegradedResultWarning
from .friction import Closure, alpha_zero, friction_ratio
from .indentation import contact_radius
from .material import Material
from .scenes import SYSTEMATIC_PX, Camera, expose, intensity, measure

#: A dataset: column name → 1-D array, every column the same length (a table
#: without pandas; ``pandas.DataFrame(columns)`` turns it into one).
Columns = dict


def indentation_dataset(material: Material, loads_N, times_s, *, noise_a_m: float, seed: int,
                        loading_offset_s: float = 0.0) -> Columns:
    """A synthetic indentation dataset: a(t) at every load and time, plus Gaussian noise on a.

    Parameters
    ----------
    material : poroslide.material.Material
        The set-up and gel the data are drawn from.
    loads_N : array_like
        Normal loads [N], > 0.
    times_s : array_like
        Times since loading [s], > 0, the same at every load.
    noise_a_m : float
        Standard deviation of the noise on a [m], ≥ 0.
    seed : int
        Seed of the dataset's own stream, ``numpy.random.default_rng([seed, 1])``.
    loading_offset_s : float, optional
        Loading time t0 [s]: a = 0 up to t0 (`poroslide.indentation.contact_radius`).

    Returns
    -------
    dict
        Columns load_mN, t_s, a_um (1-D arrays of one length, load by load): the schema of the
        workflow's ``indentation.csv``.

    Raises
    ------
    ValueError
        If an argument is out of range.

    See Also
    --------
    friction_dataset : The friction data of the same gel.
    poroslide.fitting.fit_joint : Ẽ and κ fitted back from such data.

    Examples
    --------
    >>> import numpy as np
    >>> from poroslide.material import Material
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-18)
    >>> data = indentation_dataset(gel, [0.1, 0.3], np.geomspace(0.1, 300, 20), noise_a_m=0.3e-6, seed=7)
    >>> sorted(data), len(data["a_um"])
    (['a_um', 'load_mN', 't_s'], 40)
    """
    loads = _checks.positive("loads_N", loads_N, ndim=1)
    t = _checks.positive("times_s", times_s, ndim=1)
    noise = float(_checks.nonnegative("noise_a_m", noise_a_m, ndim=0))
    rng = np.random.default_rng([int(seed), 1])
    load, time, radius = [], [], []
    for Fn in loads:
        a = contact_radius(t, material.scales(Fn), t0=loading_offset_s)
        a = a + noise * rng.standard_normal(a.shape)
        load.append(np.full(t.shape, Fn * 1e3))
        time.append(t)
        radius.append(a * 1e6)
    return {"load_mN": np.concatenate(load), "t_s": np.concatenate(time), "a_um": np.concatenate(radius)}


@lru_cache(maxsize=1024)
def _contact(vbar: float, rtol: float):
    """The steady contact at v̄ (immutable; its integrals are computed once, on first use)."""
    return contact_at_velocity(vbar, rtol=rtol)


def velocities_near_vc(velocities_m_s, v_c: float, *, n: int = 0, span: float = 3.0) -> np.ndarray:
    """One load's velocities: the given ones and `n` more log-spaced about the critical velocity.

    With n odd the middle one is v_c itself; n = 5, span = 3 gives v/v_c = 1/3, 1/√3, 1, √3, 3,
    which brackets the friction peak of this project's model (v/v_c ≈ 1.70, Pe ≈ 1.73; MODEL §4).

    Parameters
    ----------
    velocities_m_s : array_like
        The velocities asked for at every load [m/s], > 0.
    v_c : float
        This load's critical velocity 4Ẽκ/a0 [m/s].
    n : int, optional
        Velocities added, log-spaced over [v_c/span, v_c·span] (1: v_c alone).
    span : float, optional
        Ratio > 1 of the added range's ends to v_c.

    Returns
    -------
    numpy.ndarray
        The velocities [m/s], sorted; a velocity within 1e-9 relative of another is kept once.

    Raises
    ------
    ValueError
        If n is not an integer ≥ 0 or span ≤ 1.

    Examples
    --------
    >>> v = velocities_near_vc([1e-6], 5e-6, n=5, span=3.0)
    >>> print(", ".join(f"{x:.4f}" for x in v / 5e-6))
    0.2000, 0.3333, 0.5774, 1.0000, 1.7321, 3.0000
    """
    v = _checks.positive("velocities_m_s", velocities_m_s, ndim=1)
    if not (isinstance(n, (int, np.integer)) and n >= 0):
        raise ValueError(f"n must be an integer >= 0, got {n!r}")
    if not span > 1.0:
        raise ValueError(f"span must be > 1, got {span!r}")
    ratios = np.geomspace(1.0 / span, span, n) if n > 1 else np.ones(n)  # n = 1: v_c alone
    extra = float(_checks.positive_scalar("v_c", v_c)) * ratios
    v = np.sort(np.concatenate([v, extra]))
    keep = np.concatenate([[True], np.diff(np.log(v)) > 1e-9])
    return v[keep]


def near_vc_setting(friction_config: dict) -> tuple[int, float]:
    """(n, span) of the workflow config's ``friction.near_vc`` (absent: (0, 3.0), no extra velocity)."""
    near = friction_config.get("near_vc") or {"n": 0, "span": 3.0}
    return int(near["n"]), float(near["span"])


def friction_dataset(material: Material, loads_N, velocities_m_s, *, noise_Ft_rel: float,
                     noise_ab_m: float = 0.0,
                     seed: int, alpha: Closure = alpha_zero, rtol: float = 1e-10, radii: str = "scenes",
                     camera: Camera = Camera(), crescent_gap: float = 60e-9,
                     near_vc: tuple[int, float] = (0, 3.0), images: dict | None = None) -> Columns:
    """A synthetic friction dataset: Ft, a and b from the steady contact at each load and velocity.

    Ft = Fn · Ft/Fn(contact, α) with log-normal relative noise; the radii measured on rendered
    images, or the model's plus Gaussian noise.

    Parameters
    ----------
    material : poroslide.material.Material
        The set-up and gel.
    loads_N : array_like
        Normal loads [N], > 0.
    velocities_m_s : array_like
        Sliding velocities [m/s], > 0, at every load.
    noise_Ft_rel : float
        Relative (log-normal) noise on Ft, ≥ 0.
    noise_ab_m : float, optional
        Standard deviation of the noise on a and b [m] with ``radii="noise"``.
    seed : int
        Seed of the dataset's own stream, ``numpy.random.default_rng([seed, 2])``.
    alpha : callable, optional
        The friction closure α(ζ) (`poroslide.friction.friction_ratio`).
    rtol : float, optional
        Relative tolerance of the contact solves.
    radii : {"scenes", "noise"}, optional
        "scenes": a and b measured on rendered images (`poroslide.scenes.measure`), with their
        standard errors and correlation in the columns a_se_um, b_se_um, ab_corr (`noise_ab_m`
        unused); "noise": model radii plus N(0, noise_ab_m²).
    camera : poroslide.scenes.Camera, optional
        The camera of ``radii="scenes"``.
    crescent_gap : float, optional
        The water gap [m] in the lost-contact crescent of the images (``radii="scenes"``;
        `poroslide.scenes.intensity`), > 0.
    near_vc : tuple of (int, float), optional
        (n, span): each load also gets n velocities log-spaced over [v_c/span, v_c·span] around
        its own v_c (`velocities_near_vc`), so that its friction peak is sampled.
    images : dict, optional
        Kept across calls (same material, loads, velocities, camera geometry and crescent gap), it holds each
        scene's noise-free image, so that replicate datasets draw only the camera noise
        (`poroslide.scenes.expose`) and their measurement.

    Returns
    -------
    dict
        Columns load_mN, v_mm_s, Ft_mN, a_um, b_um (and a_se_um, b_se_um, ab_corr with
        ``radii="scenes"``): the schema of the workflow's ``friction.csv``.

    Raises
    ------
    ValueError
        If an argument is out of range.
    RuntimeError
        If a contact solve fails.

    Warns
    -----
    DegradedResultWarning
        With ``radii="scenes"``, for an image whose radii's fit stopped unconverged
        (`poroslide.scenes.Measurement.converged`): its a and b are used as they stopped.

    See Also
    --------
    indentation_dataset : The indentation data of the same gel.
    poroslide.sliding_fit.fit_sliding : v_c and κ fitted back from (v, a, b).

    Examples
    --------
    >>> from poroslide.material import Material
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-18)
    >>> data = friction_dataset(gel, [0.1], [1e-6, 1e-5, 1e-4], noise_Ft_rel=0.05, seed=7,
    ...                         radii="noise", noise_ab_m=0.3e-6)
    >>> print(", ".join(f"{z:.2f}" for z in data["b_um"] / data["a_um"]))
    1.00, 0.70, 0.50
    """
    if radii not in ("scenes", "noise"):
        raise ValueError(f"radii must be 'scenes' or 'noise', got {radii!r}")
    loads = _checks.positive("loads_N", loads_N, ndim=1)
    v = _checks.positive("velocities_m_s", velocities_m_s, ndim=1)
    n_near, span = near_vc
    sig_F = float(_checks.nonnegative("noise_Ft_rel", noise_Ft_rel, ndim=0))
    sig_ab = float(_checks.nonnegative("noise_ab_m", noise_ab_m, ndim=0))
    crescent_gap = _checks.positive_scalar("crescent_gap", crescent_gap)
    rng = np.random.default_rng([int(seed), 2])
    rows, scenes = [], []
    for Fn in loads:
        sc = material.scales(Fn)
        for vi in velocities_near_vc(v, float(sc.v_c), n=n_near, span=span):
            c = _contact(float(vi / sc.v_c), rtol)
            if not c.success:
                raise RuntimeError(f"contact solve failed at Fn={Fn} N, v={vi} m/s: {c.message}")
            a, b = c.abar * float(sc.a0), c.zeta * c.abar * float(sc.a0)
            Ft = Fn * friction_ratio(c, alpha)
            na, nb, nF = rng.standard_normal(3)
            row = {"load_mN": Fn * 1e3, "v_mm_s": vi * 1e3, "Ft_mN": Ft * np.exp(sig_F * nF) * 1e3}
            if radii == "scenes":
                image_seed = int(rng.integers(2**63))
                key = (float(Fn), float(vi), camera.size, camera.pixel, camera.background, camera.contrast,
                       float(crescent_gap))
                if images is None or key not in images:
                    clean = intensity(c, a0=float(sc.a0), R=material.R, p0=float(sc.p0), camera=camera,
                                      crescent_gap=crescent_gap)
                    if images is not None:
                        images[key] = clean
                else:
                    clean = images[key]
                scene = expose(*clean, camera, image_seed)
                scenes.append((row, scene.image, measure(scene.image, camera.pixel, material.R)))
            else:
                row.update(a_um=(a + sig_ab * na) * 1e6, b_um=(b + sig_ab * nb) * 1e6)
            rows.append(row)
    if scenes:
        _radii_from_images(scenes, camera, material.R)
    columns = ("load_mN", "v_mm_s", "Ft_mN", "a_um", "b_um") + (RADIUS_SE_COLUMNS if scenes else ())
    return {k: np.array([r[k] for r in rows], dtype=float) for k in columns}


#: Columns of the radii's standard errors [µm] and the correlation of their errors in a friction dataset
#: measured on images: the optional columns of the workflow's reader,
#: `poroslide.pipeline.workflow.io.RADIUS_SE_COLUMNS` (which does not import this module and its solver;
#: tests/test_io_config.py checks that the two agree).
RADIUS_SE_COLUMNS = ("a_se_um", "b_se_um", "ab_corr")


def crescent_grey_of(measurements) -> float | None:
    """The crescents' grey of a set of images: the median over the resolved crescents at least
    3 px wide (their grey is a property of the set-up, the crescent's water gap), None without any."""
    greys = [m.crescent_grey for m, px in measurements if m.crescent and m.crescent_width >= 3 * px]
    return float(np.median(greys)) if greys else None


def _radii_from_images(scenes, camera: Camera, R: float) -> None:
    """Set a_um, b_um and their standard errors in each (row, image, measurement) of `scenes`. The
    crescents too narrow to show their own grey (b unresolved) are measured again with the grey of
    the resolved ones (`crescent_grey_of`), as an experimentalist calibrates it; the standard errors
    include `scenes.SYSTEMATIC_PX` in quadrature."""
    grey = crescent_grey_of([(m, camera.pixel) for _, _, m in scenes])
    sys_m = SYSTEMATIC_PX * camera.pixel
    for row, image, m in scenes:
        if not m.b_resolved and grey is not None:
            m = measure(image, camera.pixel, R, crescent_grey=grey, start=m)
        if not m.converged:
            warnings.warn(DegradedResultWarning(
                f"friction_dataset: the image at {row['load_mN']:g} mN, {row['v_mm_s']:g} mm/s: the fit of "
                f"its radii stopped unconverged after {m.nit} iterations; its a and b are where it stopped"),
                stacklevel=3)
        row.update(a_um=m.a * 1e6, b_um=m.b * 1e6, a_se_um=float(np.hypot(m.a_se, sys_m)) * 1e6,
                   b_se_um=float(np.hypot(m.b_se, sys_m)) * 1e6, ab_corr=m.ab_corr)


def truth(material: Material, loads_N) -> dict:
    """The true parameters of a synthetic set-up, for the report and the replicate study.

    Parameters
    ----------
    material : poroslide.material.Material
        The set-up and gel.
    loads_N : array_like
        Normal loads [N], > 0.

    Returns
    -------
    dict
        E_tilde_Pa, kappa_m4_per_N_s, R_m, e0_m and, per load, load_mN, tau_s, a0_m,
        delta_inf_m, v_c_m_s (SI units; the workflow's ``truth.json``).
    """
    loads = _checks.positive("loads_N", loads_N, ndim=1)
    sc = material.scales(loads)
    return {
        "E_tilde_Pa": material.E_tilde, "kappa_m4_per_N_s": material.kappa, "R_m": material.R,
        "e0_m": material.e0,
        "loads": [
            {"load_mN": float(F * 1e3), "tau_s": float(t), "a0_m": float(a), "delta_inf_m": float(d),
             "v_c_m_s": float(vc)}
            for F, t, a, d, vc in zip(loads, sc.tau, sc.a0, sc.delta_inf, sc.v_c, strict=True)
        ],
    }
