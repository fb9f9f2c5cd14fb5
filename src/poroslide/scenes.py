"""Contact images (RICM-like scenes) rendered from the model, and their measurement (MODEL §5).

A scene is what the camera of the paper's set-up sees: a 600 × 600, 12-bit
image of the immersed contact in white light through crossed polarizers.
Only what the image needs is modelled:

- the contact (zero gap): dark;
- outside it, Newton rings of equal thickness from the gap h = r²/2R − δ
  between the sphere and the undeformed film (δ = a²/2R, a the front radius),
  seen in reflection through water in white light:
  I(h) = B [1 − C e^{−(h/h_c)²} cos(4π n h/λ0)] − B(1 − C), zero at contact, with
  the coherence length h_c = λ0²/(2π n Δλ) of the band, so that the rings fade
  after a few orders;
- the lost-contact crescent at the trailing edge (inside the circle of radius
  a but outside the computed contact line): a thin water gap of uniform
  thickness `crescent_gap`, hence a grey band;
- where the pore pressure p = p0 p̄ falls below −`cavitation_pressure`, a
  cavity (bright, the strong reflection of a vapour pocket);
- a pixel records the mean intensity over its area, as a camera's does: the
  areas of the contact and the crescent in each pixel are exact (closed forms
  for a rectangle cut by a circle and by a half-ellipse), the fringes are
  integrated by Gauss-Legendre quadrature (`fringe_orders`: converged to 5e-5
  of the far-field grey), the cavity's edge by supersampling;
- camera noise: shot noise of `photons_full_scale` photons at full scale,
  Gaussian read noise, and 12-bit quantization.

Image axes: the substrate moves from bottom to top (paper, Figs. 3 and 4), so
the sphere's leading edge (model x > 0) is at the bottom of the image: model
+x is image row +; model +y is image column +.

`measure` recovers a (across the sliding direction) and b (from the front arc's
centre to the rear edge along it; ζ = b/a) from an image by fitting this
forward model to the pixels of the leading edge and of the rear edge on the
axis (weighted Gauss-Newton, with the image's own noise model), with a
standard error for each radius; a crescent too narrow to show its grey is
flagged unresolved (b then a bound), unless that grey is given.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from . import _checks
from .contact.domain import contains

#: White-light band: centre and width [m]; refractive index of the water gap.
LAMBDA0 = 550e-9
BANDWIDTH = 70e-9
N_WATER = 1.333
COHERENCE = LAMBDA0**2 / (2 * np.pi * N_WATER * BANDWIDTH)
FULL_SCALE = 4095  # 12 bit
#: Points per pixel side where the cavity's edge crosses a pixel (`render`: its area there).
SUPERSAMPLE = 4
#: The intensity of a cavity (a bright vapour pocket), fraction of full scale.
CAVITY_INTENSITY = 0.95
#: Beyond this gap the fringe term e^{−(h/h_c)²} < 1.4e-11 and the intensity is the far-field grey
#: background·contrast to 1e-7 grey levels (`render` evaluates the fringes only nearer).
FADED_GAP = 5 * COHERENCE


@dataclass(frozen=True)
class Camera:
    """The camera: image size, pixel size, exposure and noise (defaults: the paper's camera).

    Parameters
    ----------
    size : int
        Image side [px] (square images, 600 as in the paper).
    pixel : float
        Pixel side in the contact plane [m].
    background : float
        Intensity scale, fraction of full scale.
    contrast : float
        Fringe contrast: the far-field grey is background·contrast.
    photons_full_scale : float
        Photons at full scale (shot noise).
    read_noise : float
        Gaussian read noise [grey levels of 4095].

    See Also
    --------
    render : An image of a contact taken with this camera.

    Examples
    --------
    >>> cam = Camera(pixel=1e-6)
    >>> x, y = cam.grid()
    >>> x.shape, float(x[1, 0] - x[0, 0])
    ((600, 600), 1e-06)
    """

    size: int = 600
    pixel: float = 2.0e-6
    background: float = 0.8   # intensity scale, fraction of full scale
    contrast: float = 0.5     # fringe contrast: far-field grey = background·contrast
    photons_full_scale: float = 2.0e4
    read_noise: float = 4.0   # grey levels (of 4095)

    def grid(self):
        """The model coordinates of the pixel centres.

        Returns
        -------
        x, y : numpy.ndarray
            x (along the sliding direction, image rows) and y (across it, image columns) [m],
            each of shape (size, size), 0 at the image centre.
        """
        c = (np.arange(self.size) - (self.size - 1) / 2) * self.pixel
        x, y = np.meshgrid(c, c, indexing="ij")  # row ↔ x, column ↔ y
        return x, y


@dataclass(frozen=True)
class Scene:
    """A rendered image and the truth it was rendered from (for tests and figures).

    Parameters
    ----------
    image : numpy.ndarray
        The 12-bit image, uint16 values 0…4095, rows along the sliding direction.
    camera : Camera
        The camera that took it.
    a : float
        Front radius of the contact [m].
    b : float
        Rear semi-axis ζ a [m].
    cavity : bool
        Whether the image shows a cavity.
    """

    image: np.ndarray  # uint16, values 0..4095
    camera: Camera
    a: float           # front radius [m]
    b: float           # rear semi-axis ζ a [m]
    cavity: bool


def fringe_intensity(h, camera: Camera = Camera()):
    """Mean intensity (fraction of full scale) of a water gap h ≥ 0 [m] in white light."""
    return camera.background * camera.contrast * _fringe(h)


def render(contact, *, a0: float, R: float, p0: float, camera: Camera = Camera(), crescent_gap: float = 60e-9,
           cavitation_pressure: float | None = None, seed: int = 0, supersample: int = SUPERSAMPLE) -> Scene:
    """An image of a steady contact, as the paper's camera sees it (MODEL §5).

    Each pixel records the mean intensity over its area (`mean_intensity`): the areas of the
    contact and of the crescent in the pixel are exact (closed forms for a rectangle cut by the
    circle and the half-ellipse of the domain), the free gap's fringes are integrated by
    Gauss-Legendre quadrature. Then the camera's noise (`Camera`).

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        The steady contact (normalized: its ā, ζ and pressure field).
    a0, R, p0 : float
        Static radius [m], sphere radius [m], pressure scale 2Fn/(π a0²) [Pa] at the load
        (`poroslide.indentation.static_scales`).
    camera : Camera, optional
        The camera.
    crescent_gap : float, optional
        Water gap in the lost-contact crescent [m].
    cavitation_pressure : float or None, optional
        Cavitation where p < −cavitation_pressure [Pa]; None: no cavitation.
    seed : int, optional
        Camera noise seed.
    supersample : int, optional
        The cavity's area in a pixel that its edge crosses is the fraction of supersample ×
        supersample points of the pixel where p < −cavitation_pressure (the cavity is drawn, not
        measured). 1: pixel centres only.

    Returns
    -------
    Scene
        The image and the radii a, b it was rendered with.

    Raises
    ------
    ValueError
        If a0, R, p0 or `crescent_gap` is not > 0, or `supersample` not an integer ≥ 1.

    See Also
    --------
    measure : a and b measured back from the image.
    intensity : The noise-free image.

    Examples
    --------
    The paper's gel at 200 mN, sliding at Pe = 10:

    >>> from poroslide import paper
    >>> from poroslide.contact import contact_at_peclet
    >>> from poroslide.material import Material
    >>> gel = Material(**paper.MATERIAL)
    >>> s = gel.scales(0.2)
    >>> c = contact_at_peclet(10.0)
    >>> scene = render(c, a0=float(s.a0), R=gel.R, p0=float(s.p0), seed=1)
    >>> scene.image.shape, str(scene.image.dtype), int(scene.image.max()) <= 4095
    ((600, 600), 'uint16', True)
    >>> m = measure(scene.image, scene.camera.pixel, gel.R)
    >>> bool(abs(m.a - scene.a) < 3 * m.a_se), bool(abs(m.b - scene.b) < 3 * m.b_se)
    (True, True)
    >>> print(f"zeta = {m.zeta:.2f} (model {c.zeta:.2f})")
    zeta = 0.70 (model 0.70)
    """
    I, a, b, cavity = intensity(contact, a0=a0, R=R, p0=p0, camera=camera, crescent_gap=crescent_gap,
                                cavitation_pressure=cavitation_pressure, supersample=supersample)
    return expose(I, a, b, cavity, camera, seed)


def intensity(contact, *, a0: float, R: float, p0: float, camera: Camera = Camera(),
              crescent_gap: float = 60e-9,
              cavitation_pressure: float | None = None,
              supersample: int = SUPERSAMPLE) -> tuple[np.ndarray, float, float, bool]:
    """The noise-free image of `render` and the truth it is drawn from.

    `expose` draws the camera's noise on it, e.g. for many noise draws of one scene.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        The steady contact.
    a0, R, p0 : float
        Static radius [m], sphere radius [m], pressure scale [Pa] (as for `render`).
    camera : Camera, optional
        The camera (its geometry and greys; its noise is not drawn here).
    crescent_gap : float, optional
        Water gap in the lost-contact crescent [m].
    cavitation_pressure : float or None, optional
        Cavitation where p < −cavitation_pressure [Pa]; None: no cavitation.
    supersample : int, optional
        Points per pixel side where the cavity's edge crosses a pixel.

    Returns
    -------
    I : numpy.ndarray
        Intensity per pixel, fraction of full scale.
    a, b : float
        Front radius and rear semi-axis [m].
    cavity : bool
        Whether the image shows a cavity.

    Raises
    ------
    ValueError
        As `render`.
    """
    a0 = _checks.positive_scalar("a0", a0)
    R = _checks.positive_scalar("R", R)
    p0 = _checks.positive_scalar("p0", p0)
    crescent_gap = _checks.positive_scalar("crescent_gap", crescent_gap)
    if not (isinstance(supersample, (int, np.integer)) and supersample >= 1):
        raise ValueError(f"supersample must be an integer >= 1, got {supersample!r}")
    a = contact.abar * a0
    b = contact.zeta * a
    px = camera.pixel
    grey = camera.background * camera.contrast
    I = grey * mean_intensity(*_pixel_centres(camera), a / px, b / px, px * px / (2 * R),
                              float(_fringe(crescent_gap)))
    threshold = _cavitation_threshold(contact, p0, cavitation_pressure)
    cavity = False
    if threshold is not None:
        frac = _cavity_fraction(camera, contact, a0, a, p0, threshold, supersample)
        I = I + CAVITY_INTENSITY * frac  # the cavity lies inside the contact, whose own intensity is 0
        cavity = bool((frac > 0).any())
    return I, float(a), float(b), cavity


def expose(I, a: float, b: float, cavity: bool, camera: Camera = Camera(), seed: int = 0) -> Scene:
    """The `Scene` of a noise-free image taken with the camera's noise.

    Parameters
    ----------
    I : numpy.ndarray
        Noise-free intensity per pixel, fraction of full scale (`intensity`).
    a, b : float
        Front radius and rear semi-axis [m] the image was drawn with.
    cavity : bool
        Whether the image shows a cavity.
    camera : Camera, optional
        The camera whose shot noise, read noise and 12-bit quantization are drawn.
    seed : int, optional
        Seed of the noise.

    Returns
    -------
    Scene
        The exposed image and its truth.
    """
    return Scene(_expose(I, camera, seed), camera, a, b, cavity)


def _pixel_centres(camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """Pixel centres (row ↔ x, column ↔ y) in pixels from the sphere's axis (the image centre)."""
    c = np.arange(camera.size) - (camera.size - 1) / 2
    X, Y = np.meshgrid(c, c, indexing="ij")
    return X, Y


def _fringe(h):
    """Normalized white-light intensity of a water gap h [m]: 0 at contact, 1 in the far field."""
    h = np.asarray(h, dtype=float)
    return 1 - np.exp(-((h / COHERENCE) ** 2)) * np.cos(4 * np.pi * N_WATER * h / LAMBDA0)


def _fringe_slope(h):
    """d_fringe/dh [1/m]."""
    e = np.exp(-((h / COHERENCE) ** 2))
    k = 4 * np.pi * N_WATER / LAMBDA0
    return e * (2 * h / COHERENCE**2 * np.cos(k * h) + k * np.sin(k * h))


@cache
def _gauss(n: int):
    """Gauss-Legendre nodes on [−½, ½] and weights summing to 1."""
    t, w = np.polynomial.legendre.leggauss(n)
    return t / 2, w / 2


def fringe_orders(r, a: float, q: float):
    """Gauss-Legendre points per pixel side for the fringes of pixels centred at distance r [px] from
    the axis: 2 (exact for cubics) plus one per half radian of fringe phase across a pixel, and more
    where the circle r = a (the kink of the gap) can cross the pixel. Measured against 40 × 40
    points: ≤ 5e-5 of the far-field grey (0.08 grey levels) for pixels of 0.5-2 µm under R ≥ 5 mm
    (tests/test_scenes.py)."""
    phase = 8 * np.pi * N_WATER / LAMBDA0 * q * np.maximum(r, a)  # fringe phase change per pixel
    n = 2 + np.floor(2 * phase)
    n = np.where(np.abs(r - a) < 1.5, 6 + np.floor(3 * phase), n)
    return np.minimum(n, 16).astype(int)


def _disk_below(u, v, rho):
    """Area of the disk |z| < ρ (centred at 0) ∩ {x < u, y < v} (closed form; ρ may be an array)."""
    rr = rho * rho

    def S(x):  # ∫_{−ρ}^{x} √(ρ² − x²) dx, x ∈ [−ρ, ρ]
        return 0.5 * (x * np.sqrt(np.maximum(rr - x * x, 0.0)) + rr * (np.arcsin(np.clip(x / rho, -1.0, 1.0))
                                                                       + 0.5 * np.pi))

    u = np.clip(u, -rho, rho)
    w = np.sqrt(np.maximum(rr - v * v, 0.0))
    m = np.clip(u, -w, w)
    sg = np.sign(v)
    return S(u) * (1 + sg) + v * (m + w) - sg * (S(m) - S(-w))


def _disk_in_rect(x0, x1, y0, y1, rho):
    """Area of the disk |z| < ρ inside the rectangles [x0, x1] × [y0, y1] (x1 ≥ x0, y1 ≥ y0)."""
    return (_disk_below(x1, y1, rho) - _disk_below(x0, y1, rho)
            - _disk_below(x1, y0, rho) + _disk_below(x0, y0, rho))


def _crescent_rect(X, Y):
    """The part x < 0 (the crescent's half) of the unit pixels centred at (X, Y): (x0, x1, y0, y1), an
    empty rectangle (x0 = x1 = 0) for a pixel wholly at x ≥ 0."""
    x1 = np.minimum(X + 0.5, 0.0)
    return np.minimum(X - 0.5, x1), x1, Y - 0.5, Y + 0.5


def _two(u, v):
    """u and v flattened end to end: the circle's and the ellipse's rectangles in one evaluation."""
    return np.concatenate([np.ravel(u), np.ravel(v)])


def _disk_below_grad(u, v, rho):
    """`_disk_below` and its derivatives in u and v: the lengths of the disk's chords on the lines x = u
    (below v) and y = v (left of u)."""
    wu = np.sqrt(np.maximum(rho * rho - u * u, 0.0))
    wv = np.sqrt(np.maximum(rho * rho - v * v, 0.0))
    return (_disk_below(u, v, rho), np.minimum(np.maximum(v, -wu), wu) + wu,
            np.minimum(np.maximum(u, -wv), wv) + wv)


def _disk_in_rect_grad(x0, x1, y0, y1, rho):
    """`_disk_in_rect` and its derivatives in x0, x1, y0, y1 and ρ. The area is homogeneous of degree
    2 in (x0, x1, y0, y1, ρ), so ρ ∂/∂ρ = 2 area − Σ x ∂/∂x − Σ y ∂/∂y (Euler's theorem)."""
    P11, u11, v11 = _disk_below_grad(x1, y1, rho)
    P01, u01, v01 = _disk_below_grad(x0, y1, rho)
    P10, u10, v10 = _disk_below_grad(x1, y0, rho)
    P00, u00, v00 = _disk_below_grad(x0, y0, rho)
    area = P11 - P01 - P10 + P00
    dx0, dx1, dy0, dy1 = u00 - u01, u11 - u10, v00 - v10, v11 - v01
    drho = (2 * area - x0 * dx0 - x1 * dx1 - y0 * dy0 - y1 * dy1) / rho
    return area, dx0, dx1, dy0, dy1, drho


def crescent_area_grad(X, Y, a: float, b: float):
    """`crescent_area` (a, b scalars) and its derivatives in X, Y, a and b (closed form: the disk's chords
    on the pixel's edges, `_disk_in_rect_grad`); at b = a the one-sided derivative in b, from below (the
    fit's bound b ≤ a). Returns (area, ∂/∂X, ∂/∂Y, ∂/∂a, ∂/∂b)."""
    X, Y = np.asarray(X, float), np.asarray(Y, float)
    x0, x1, y0, y1 = _crescent_rect(X, Y)
    dx1 = (X + 0.5 < 0.0).astype(float)  # d x1 / dX (0 where the pixel's far edge is clipped at x = 0)
    dx0 = np.where(X - 0.5 < x1, 1.0, dx1)
    s = a / b
    # the circle and the ellipse (x scaled by a/b: the same circle) in one evaluation
    n = X.size
    A, Ax0, Ax1, Ay0, Ay1, Arho = _disk_in_rect_grad(_two(x0, s * x0), _two(x1, s * x1), _two(y0, y0),
                                                     _two(y1, y1), a)
    disk, ell = slice(0, n), slice(n, 2 * n)
    # the ellipse's area in the pixel is E(s x0, s x1, y0, y1; a) / s
    E = A[ell]
    dE_ds = (Ax0[ell] * x0.ravel() + Ax1[ell] * x1.ravel()) / s - E / (s * s)
    dX = (Ax0[disk] - Ax0[ell]) * dx0.ravel() + (Ax1[disk] - Ax1[ell]) * dx1.ravel()
    dY = Ay0[disk] + Ay1[disk] - (Ay0[ell] + Ay1[ell]) / s
    da = Arho[disk] - (Arho[ell] / s + dE_ds / b)
    db = dE_ds * a / (b * b)
    area = np.clip(A[disk] - E / s, 0.0, 1.0)
    return tuple(v.reshape(X.shape) for v in (area, dX, dY, da, db))


def crescent_area(X, Y, a, b):
    """Area of the lost-contact crescent (inside the circle of radius a, x < 0, outside the half-ellipse
    of semi-axes b along x and a along y) in the unit pixels centred at (X, Y); all in pixels
    (a, b may be arrays broadcasting with X, Y)."""
    X, Y, a, b = np.broadcast_arrays(*(np.asarray(v, float) for v in (X, Y, a, b)))
    x0, x1, y0, y1 = _crescent_rect(X, Y)
    s = a / b
    # the circle and the ellipse (x scaled by a/b: the same circle) in one evaluation
    both = _disk_in_rect(_two(x0, x0 * s), _two(x1, x1 * s), _two(y0, y0), _two(y1, y1), _two(a, a))
    n = X.size
    disk, ellipse = both[:n].reshape(X.shape), both[n:].reshape(X.shape) / s
    return np.clip(disk - ellipse, 0.0, 1.0)


def mean_intensity(X, Y, a: float, b: float, q: float, crescent_grey: float, *, order=None):
    """Mean normalized intensity (0 in contact, 1 in the far field) over the unit pixels centred at
    (X, Y) [pixels from the sphere's axis; X along the sliding direction]: the crescent's grey times
    its (exact) area in the pixel, plus the fringes of the free gap h = (r² − a²) q outside the
    circle r = a [q = pixel²/(2R), m per pixel²], integrated by Gauss-Legendre quadrature.

    `order`: points per pixel side for the fringes, one per pixel (default: `fringe_orders`)."""
    X, Y = np.broadcast_arrays(np.asarray(X, float), np.asarray(Y, float))
    out = np.zeros(X.shape)
    r = np.hypot(X, Y)
    # fringes: outside the circle, and nearer than the faded gap (beyond: exactly 1)
    faded = (np.maximum(r - 0.75, 0.0) ** 2 - a * a) * q > FADED_GAP
    out[faded] = 1.0
    ring = (r + 0.75 > a) & ~faded
    if order is None:
        order = fringe_orders(r, a, q)
    order = np.broadcast_to(order, X.shape)
    for n in np.unique(order[ring]):
        k = ring & (order == n)
        out[k] = _fringe_mean(X[k], Y[k], a, q, int(n))[0]
    near = (r - 0.75 < a) & (X - 0.5 < 0) & (r + 0.75 > b)
    if crescent_grey and b < a:
        out[near] += crescent_grey * crescent_area(X[near], Y[near], a, b)
    return out


def _fringe_mean(X, Y, a, q, n, grad: bool = False):
    """Mean over each pixel of the free gap's fringes (and, with grad, its derivatives in the pixel's
    centre coordinates X, Y and in a): n × n Gauss-Legendre points. The fringe law and its slope
    (`_fringe`, `_fringe_slope`) share one exponential and one phase here: this is the inner loop of
    `measure`."""
    t, w = _gauss(n)
    x = X[:, None, None] + t[None, :, None]
    y = Y[:, None, None] + t[None, None, :]
    W = (w[:, None] * w[None, :]).ravel()
    h = (x * x + y * y - a * a) * q
    free = h > 0
    h = np.where(free, h, 0.0)
    k = 4 * np.pi * N_WATER / LAMBDA0
    envelope = np.exp(-((h / COHERENCE) ** 2))
    phase = k * h
    cos = np.cos(phase)
    m = len(X)
    F = (1 - envelope * cos).reshape(m, -1) @ W
    if not grad:
        return (F,)
    dF = np.where(free, envelope * (2 * h / COHERENCE**2 * cos + k * np.sin(phase)), 0.0) * 2 * q
    return (F, (dF * x).reshape(m, -1) @ W, (dF * y).reshape(m, -1) @ W, -a * (dF.reshape(m, -1) @ W))


def _cavitation_threshold(contact, p0, cavitation_pressure):
    """−`cavitation_pressure` [Pa] when the contact's pressure falls below it somewhere, else None."""
    cavitates = (cavitation_pressure is not None and contact.zeta < 1.0
                 and _min_pressure(contact) * p0 < -cavitation_pressure)
    return -cavitation_pressure if cavitates else None


def _cavity_fraction(camera, contact, a0, a, p0, threshold, supersample):
    """Fraction of each pixel's area in the cavity (inside the contact where p < threshold [Pa])."""
    x, y = camera.grid()
    cav = _in_cavity(x, y, contact, a0, a, p0, threshold)
    frac = cav.astype(float)
    if supersample > 1:
        edge = _mixed_neighbourhood(cav)
        offsets = ((np.arange(supersample) + 0.5) / supersample - 0.5) * camera.pixel
        xs = x[edge][:, None, None] + offsets[None, :, None] + 0 * offsets[None, None, :]
        ys = y[edge][:, None, None] + offsets[None, None, :] + 0 * offsets[None, :, None]
        frac[edge] = _in_cavity(xs, ys, contact, a0, a, p0, threshold).mean(axis=(1, 2))
    return frac


def _in_cavity(x, y, contact, a0, a, p0, threshold):
    """True at the points (x, y) [m] of the contact's rear half where p < threshold."""
    xs, ys = x / a0, y / a0
    rear = (x < 0) & (x * x + y * y < a * a)
    rear[rear] = contains((xs[rear] + 1j * ys[rear]) / contact.abar, contact.zeta)
    out = np.zeros(x.shape, dtype=bool)
    out[rear] = p0 * contact.pressure(xs[rear], ys[rear]) < threshold
    return out


def _expose(I, camera, seed):
    """The 12-bit camera image of intensities I: shot noise, read noise, quantization."""
    rng = np.random.default_rng(seed)
    photons = rng.poisson(np.clip(I, 0, None) * camera.photons_full_scale)
    grey = (photons * (FULL_SCALE / camera.photons_full_scale)
            + camera.read_noise * rng.standard_normal(I.shape))
    return np.clip(np.rint(grey), 0, FULL_SCALE).astype(np.uint16)


def _mixed_neighbourhood(label):
    """Pixels whose 3 × 3 neighbourhood holds more than one label."""
    p = np.pad(label, 1, mode="edge")
    n = label.shape
    shifted = [p[i:i + n[0], j:j + n[1]] for i in range(3) for j in range(3)]
    return np.logical_or.reduce([s != label for s in shifted])


def _min_pressure(contact) -> float:
    """min p̄ over the contact, on the trailing axis (where the minimum of P lies)."""
    x = np.linspace(-contact.zeta * contact.abar, 0, 401)
    return float(np.min(contact.pressure(x, 0 * x)))


@dataclass(frozen=True)
class Measurement:
    """a, b [m] measured on an image, ζ = b/a, their standard errors, and how the fit went.

    Made by `measure`.

    Parameters
    ----------
    a : float
        Front radius, across the sliding direction [m].
    b : float
        Rear semi-axis, from the front arc's centre to the rear edge [m]. Unresolved
        (`b_resolved` False), the middle of the interval [b_min, a] the image allows.
    zeta : float
        b/a.
    a_se, b_se : float
        Standard errors of a and b [m]; unresolved, `b_se` is the standard deviation of a
        uniform distribution on [b_min, a].
    ab_corr : float
        Correlation of the errors of a and b (both rest on the fitted centre and a).
    b_resolved : bool
        False when the crescent's width a − b is not determined to `MAX_CRESCENT_SE_PX` (a
        crescent within one pixel row shows only its grey × width, unless `crescent_grey` is
        given to `measure`); the image then says only b_min ≤ b ≤ a.
    b_min : float
        Smallest b the image allows [m] (b itself when resolved).
    crescent : bool
        A resolved crescent, wider than 3 standard errors.
    crescent_width : float
        a − b as fitted [m].
    crescent_grey : float
        The crescent's grey (G_c − D)/S, fitted or given (nan: no crescent to fit it on).
    n_pixels : int
        Pixels in the fit.
    chi2 : float
        Reduced χ² of the fit (≈ 1 when the image is the model plus its noise; below 1 with the
        camera's rounding and clipping); the standard errors are scaled by √max(1, chi2).
    converged : bool
        Whether the Gauss–Newton iteration converged: its step below `STEP_TOL`, or χ² lowered
        by less than `CHI2_TOL` over its last `FLAT_STEPS` steps (see there).
    nit : int
        Iterations.
    params : tuple
        The fitted model (centre row, column, a [px], D, S [grey], b [px], g), `measure`'s
        `start` for a second pass.
    noise : tuple
        Its noise model (v0, k): pixel variance v0 + k·S·m.
    """

    a: float
    b: float
    zeta: float
    a_se: float
    b_se: float
    ab_corr: float
    b_resolved: bool
    b_min: float
    crescent: bool
    crescent_width: float
    crescent_grey: float
    n_pixels: int
    chi2: float
    converged: bool
    nit: int
    #: the fitted model (centre row, column, a [px], D, S [grey], b [px], g) and its noise (v0, k)
    params: tuple = ()
    noise: tuple = ()


#: A crescent whose width's standard error exceeds this [px] is unresolved (b reported as a bound)
MAX_CRESCENT_SE_PX = 0.1
#: With its grey fitted, a crescent narrower than this [px] is unresolved (its width and grey are
#: all but one product), and an unresolved crescent's bound is at least UNRESOLVED_PX wide.
MIN_CRESCENT_PX, UNRESOLVED_PX = 1.0, 1.5
#: A fitted crescent grey below this (of the far field's) is no crescent: the fringe law gives it for
#: water gaps under 10 nm, which the camera cannot tell from contact. The fringe law's greys are below 2.
MIN_CRESCENT_GREY, MAX_CRESCENT_GREY = 0.05, 2.0
#: b stays within [MIN_ZETA a, a] in the fit (the model's ζ∞ ≈ 0.39 lies above; at this bound no
#: crescent is seen).
MIN_ZETA = 0.25
#: A fit whose reduced χ² on the leading edge exceeds this is not a measurement of the image: `measure`
#: raises (on the rear edge a crescent within a pixel row may not be fitted: it is then unresolved).
MAX_CHI2 = 10.0
#: Bound on the bias of `measure`'s a and b [px], added in quadrature to the images' standard errors
#: where the radii enter a fit (`synthetic.friction_dataset`): the largest |bias| of
#: benchmarks/bench_radii.py on noise-free images (0.0004 px over its grid; with the default camera the
#: largest |mean error| over four noise draws, 0.003 px, is within that scatter). The sliding fit's
#: calibration on measured radii (rule sliding_image_replicates) finds no excess scatter beyond it.
SYSTEMATIC_PX = 0.0004
#: Gauss-Newton iterations of `measure` at most, and its two ways to converge: the step [px] of the
#: centre, a and b below STEP_TOL, or χ² lowered by less than CHI2_TOL over the last FLAT_STEPS accepted
#: steps (a change of χ² by Δ is a move of about √Δ standard errors of a determined parameter). The
#: second ends the creep along a valley the image does not determine: a crescent within one pixel row
#: (only its width × grey is seen), or one of no grey (its b is not seen), where the damped steps move b
#: by 1e-4 to 1e-2 px and lower χ² by 1e-4 each. Such a crescent is reported unresolved, b as a bound of
#: fixed width, so where the iteration stops along the valley changes nothing reported. Measured on 440
#: measurements (8 replicates of the default calibration): every fit converged (17 had reached MAX_ITER
#: before), with 21 % fewer iterations; a moved by at most 0.08 and b by 0.05 of their standard errors,
#: and no crescent changed from resolved to unresolved or back.
MAX_ITER = 40
STEP_TOL = 1e-5
CHI2_TOL = 1e-2
FLAT_STEPS = 3


def _half_gap() -> float:
    """The gap h at which the normalized fringe intensity first reaches half the far-field grey."""
    h = np.linspace(0, LAMBDA0 / (4 * N_WATER), 20001)
    return float(np.interp(0.5, _fringe(h), h))


def measure(image, pixel: float, R: float, *, crescent_grey: float | None = None,
            start: Measurement | None = None) -> Measurement:
    """The contact radii a and b measured on an image by fitting the image's forward model to it.

    The model of a pixel is D + S · `mean_intensity`: a dark contact (D), the free gap's fringes
    (the white-light fringe law, gap (r² − a²)/2R outside the circle of radius a), the
    lost-contact crescent of grey S·g between the rear half-ellipse (semi-axes b, a) and that
    circle, each integrated over the pixel's area as the camera does. Its seven parameters (centre
    row and column, a, D, S, b, g) are fitted by weighted Gauss-Newton to the pixels of the leading
    edge (the half-ring of the front arc, out past the first bright fringe) and of a window about
    the rear edge on the sliding axis, each pixel weighted by its variance v0 + k·S·m (read and
    shot noise: v0 from the contact's scatter, k from the border's), the camera's clipping at 0
    included in the expected grey.
    The start is the classical reading: the half-level crossings along rays from the image centre,
    corrected by the fringe law (r² = r½² − 2R h½), a circle through the leading half, the rear
    crossing on the axis.

    Standard errors are the fit's, (JᵀWJ)⁻¹ scaled by max(1, reduced χ²), so they follow the image's
    noise and size. An unresolved crescent: see `Measurement`.

    Parameters
    ----------
    image : 2-D array
        Grey levels; the contact near the centre, the far field (rings faded) on the border.
    pixel : float
        Pixel size [m].
    R : float
        Sphere radius [m].
    crescent_grey : float, optional
        The crescent's grey, (G_c − D)/S: a property of the set-up (its water gap), e.g. the median
        `Measurement.crescent_grey` of the resolved crescents of other images
        (`synthetic.crescent_grey_of`). Given, a crescent within one pixel row is measured from its
        integrated grey; None: fitted, and a crescent narrower than `MIN_CRESCENT_PX` is unresolved.
    start : Measurement, optional
        A measurement of this same image (e.g. with the crescent's grey fitted): its fit is the start
        and its windows and noise model are kept (a second pass with `crescent_grey` costs a few
        iterations).

    Returns
    -------
    Measurement
        a, b, ζ with standard errors, and the fit's diagnostics.

    Raises
    ------
    ValueError
        When no dark contact stands out of the border's noise, its edges are not found, or the
        forward model does not fit the leading edge (reduced χ² above `MAX_CHI2`; e.g. fringes
        that reach the border, where the far-field grey and the noise are read).

    See Also
    --------
    render : Images of the model's contacts (the example there measures one with a crescent).
    poroslide.sliding_fit.fit_sliding : κ from radii measured this way.

    Examples
    --------
    A circular contact (Pe ≤ 1) of radius 100 µm on a 300 × 300 px image: a is measured to a few
    nm; there is no crescent, so the image bounds b only from below:

    >>> from poroslide.contact import contact_at_peclet
    >>> camera = Camera(size=300)
    >>> scene = render(contact_at_peclet(0.5), a0=100e-6, R=10e-3, p0=3e6, camera=camera, seed=3)
    >>> m = measure(scene.image, camera.pixel, 10e-3)
    >>> print(f"a = {m.a * 1e6:.2f} µm ± {m.a_se * 1e9:.0f} nm")
    a = 100.00 µm ± 2 nm
    >>> m.b_resolved, m.crescent, bool(m.b_min < m.b < m.a)
    (False, False, True)
    """
    img = _checks.real_array("image", image, ndim=2).astype(float)
    pixel = _checks.positive_scalar("pixel", pixel)
    R = _checks.positive_scalar("R", R)
    q = pixel * pixel / (2 * R)
    if start is None:
        rough, p0 = _rough(img, 2 * R * _half_gap() / pixel**2), None
    else:
        xc, yc, a, D, S, _, g = start.params
        b = start.b / pixel  # the reported b: a fitted one, or, unresolved, the middle of its bound
        p0 = (xc, yc, a, D, S, b, g)
        rough = _Rough(xc, yc, a, b, D, D + S, start.noise[0], start.noise[0] + start.noise[1] * S)
    front, rear = _fit_windows(img.shape, rough, q)
    p, cov, chi2, chi2_front, converged, nit = _fit(img, front, rear, rough, q, crescent_grey, p0)
    xc, yc, a, D, S, b, g = p
    at_floor = b <= MIN_ZETA * a * (1 + 1e-9)
    if not chi2_front <= MAX_CHI2 or (at_floor and crescent_grey is not None):
        n = img.shape[0]
        gap = ((0.5 * n) ** 2 - a * a) * q  # the free gap at the middle of the border
        why = (f"the fringes reach the border (gap there {gap * 1e6:.2g} µm, under two coherence lengths, "
               f"{2 * COHERENCE * 1e6:.2g} µm: a larger field of view is needed)" if gap < 2 * COHERENCE else
               "the image is not a contact of this model (or R, pixel are not those of the image)")
        raise ValueError(f"image: the forward model does not fit the image (reduced χ² {chi2_front:.3g} on "
                         f"the leading edge, b {b:.3g} px): {why}")
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    w, w_se = a - b, float(np.sqrt(max(cov[2, 2] + cov[5, 5] - 2 * cov[2, 5], 0.0)))
    if crescent_grey is None and (g < MIN_CRESCENT_GREY or g >= MAX_CRESCENT_GREY or b >= a or at_floor
                                  or w < MIN_CRESCENT_PX):
        # no crescent grey seen, or the crescent is too narrow to show its own: within a pixel row its
        # width and grey are one product (and near it all but so), so it cannot be told from none
        w_se = np.inf
    resolved = bool(np.isfinite(w_se) and w_se <= MAX_CRESCENT_SE_PX and se[5] > 0)
    if resolved:
        b_px, b_se, b_min = b, float(se[5]), b
        ab_cov = float(cov[2, 5])
        if w < 1e-3:  # b at its bound a (a disk): its error is a's and the width's, not the one-sided part
            b_se = float(np.hypot(se[2], w_se))
            ab_cov = float(se[2] ** 2)
    else:  # within one pixel row (w_se inf: only its grey × width is seen), or barely determined
        width = max(UNRESOLVED_PX, w + 2 * w_se) if np.isfinite(w_se) else UNRESOLVED_PX
        width = min(width, (1 - MIN_ZETA) * a)  # b ≥ MIN_ZETA a, as in the fit, however wide w_se
        b_min = a - width
        b_px, b_se = a - 0.5 * width, float(np.sqrt(se[2] ** 2 + width**2 / 12))
        ab_cov = float(se[2] ** 2)  # b = a − width/2
    ab_corr = float(np.clip(ab_cov / (se[2] * b_se), -1.0, 1.0)) if se[2] > 0 and b_se > 0 else 0.0
    grey = float(g) if b < a and crescent_grey is None else (float("nan") if crescent_grey is None
                                                              else float(crescent_grey))
    return Measurement(a=a * pixel, b=b_px * pixel, zeta=b_px / a, a_se=float(se[2]) * pixel,
                       b_se=b_se * pixel,
                       ab_corr=ab_corr, b_resolved=resolved, b_min=b_min * pixel,
                       crescent=bool(resolved and w > 3 * w_se),
                       crescent_width=w * pixel, crescent_grey=grey,
                       n_pixels=int(front[0].size + rear[0].size),
                       chi2=chi2, converged=converged, nit=nit, params=tuple(float(x) for x in p),
                       noise=(rough.var_dark,
                              max(rough.var_far - rough.var_dark, 0.0) / max(rough.G - rough.D, 1.0)))


@dataclass(frozen=True)
class _Rough:
    """The classical reading of an image (`measure`'s start), in pixels; dark and far-field greys,
    their variances."""

    xc: float
    yc: float
    a: float
    rb: float
    D: float
    G: float
    var_dark: float
    var_far: float


def _rough(img, ring_shift) -> _Rough:
    """Half-level crossings along rays from the centre, corrected by the fringe law (`ring_shift` =
    r½² − r² in px² at a ring edge), a circle through the leading half, the rear crossing on the axis."""
    n = img.shape[0]
    smooth = _box3(img)
    c = (n - 1) / 2
    centre = img[int(c) - 3:int(c) + 4, int(c) - 3:int(c) + 4]
    D = float(np.median(centre))
    strips = (img[:5], img[-5:], img[:, :5].T, img[:, -5:].T)
    border = np.concatenate([s.ravel() for s in strips])
    G = float(np.median(border))  # the far-field grey (the median of any rings left there)
    # the noise from differences of neighbours (rings not yet faded on the border vary slowly)
    var_far = _robust_var(np.concatenate([np.diff(s, axis=1).ravel() for s in strips])) / 2
    if not G - D > 5 * np.sqrt(var_far + 1):
        raise ValueError(f"image: no dark contact region at the image centre (centre grey {D:.0f}, "
                         f"border grey {G:.0f} ± {np.sqrt(var_far):.0f}: the contact does not stand out "
                         "of the noise)")
    T = D + 0.5 * (G - D)
    step = 0.25
    angles = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    s = np.arange(0, c - 1, step)
    prof = _ray_profiles(smooth, c, angles, s, T)
    r_half, ok = _first_crossing(prof, s, T)
    th = angles[ok]
    r = np.sqrt(np.maximum(r_half[ok] ** 2 - ring_shift, 0.0))
    lead = np.cos(th) > 0.2  # leading half (image bottom), away from the junctions
    if lead.sum() < 20:
        raise ValueError("image: too few leading-edge points to fit the front arc")
    xc, yc, a_px = _fit_circle(c + r[lead] * np.cos(th[lead]), c + r[lead] * np.sin(th[lead]))
    ss = np.arange(0, xc - 1, step)
    line = _bilinear(smooth, xc - ss, np.full_like(ss, yc))
    rb, found = _first_crossing(line[None, :], ss, T)
    if not found[0]:
        raise ValueError("image: no rear contact edge found along the sliding axis")
    half = max(3, int(0.35 * a_px))
    dark = img[max(int(xc) - half, 0):int(xc) + half + 1, max(int(yc) - half, 0):int(yc) + half + 1].ravel()
    var_dark = _dark_var(dark)
    return _Rough(float(xc), float(yc), float(a_px), float(rb[0]), D, G, var_dark, var_far)


def _dark_var(v):
    """Read-noise variance of the contact's pixels: their robust variance, or, when the camera clips
    them at 0 (median within 3 σ of 0), that of a zero-mean Gaussian clipped at 0, 2 E[v²];
    at least the quantization's 1/12."""
    var = _robust_var(v)
    if np.median(v) < 3 * np.sqrt(var) + 1:
        var = 2 * float(np.mean(v * v))
    return max(var, 1 / 12)


def _robust_var(v):
    """Variance of v from its median absolute deviation (robust to a few stray pixels)."""
    return float((1.4826 * np.median(np.abs(v - np.median(v)))) ** 2)


def _fit_windows(shape, rough: _Rough, q):
    """(rows, cols) of the front and rear pixels of the fit: the leading half-ring out past the first
    bright fringe (cos θ > 0.2, away from the junctions), and about the rear edge on the axis."""
    h_out = 1.25 * LAMBDA0 / (4 * N_WATER)  # just past the first bright fringe
    r_out = np.sqrt(rough.a**2 + h_out / q) + 1.5
    lo_r, lo_c = max(int(rough.xc - r_out), 0), max(int(rough.yc - r_out), 0)
    i, j = np.mgrid[lo_r:min(int(rough.xc + r_out) + 2, shape[0]),
                    lo_c:min(int(rough.yc + r_out) + 2, shape[1])]
    X, Y = i - rough.xc, j - rough.yc
    r = np.hypot(X, Y)
    front = (r > rough.a - 2.5) & (r < r_out) & (X > 0.2 * r)
    half = max(2.0, min(6.0, 0.25 * rough.a))
    inner = min(rough.rb, rough.a) - 6.0
    rear = (np.abs(Y) <= half) & (X < -inner) & (X > -(rough.a + 3.5))
    for name, m in (("front", front), ("rear", rear)):
        if m.sum() < 10:
            raise ValueError(f"image: the contact's {name} edge lies outside the image")
    return (i[front], j[front]), (i[rear], j[rear])


def _fit(img, front, rear, rough: _Rough, q, crescent_grey=None, p0=None):
    """Weighted Gauss-Newton (Levenberg-damped) of the parameters (xc, yc, a, D, S, b, g);
    g fixed at `crescent_grey` when given. Returns (p, cov, reduced χ², that of the leading edge's
    pixels, converged, nit): cov has inf on the diagonal of a parameter the image does not determine."""
    from scipy.special import ndtr

    data = np.concatenate([img[front], img[rear]])
    rows = np.concatenate([front[0], rear[0]]).astype(float)
    cols = np.concatenate([front[1], rear[1]]).astype(float)
    n_front = front[0].size
    r0 = np.hypot(rows - rough.xc, cols - rough.yc)
    order = fringe_orders(r0, rough.a, q)
    groups = [(int(n), np.flatnonzero(order == n)) for n in np.unique(order)]  # the pixels of each order
    S0 = max(rough.G - rough.D, 1.0)
    b0 = min(rough.rb, rough.a - 0.05)
    g_fixed = crescent_grey is not None
    g0 = float(crescent_grey) if g_fixed else max((float(np.max(img[rear])) - rough.D) / S0, 0.2)
    p = np.array([rough.xc, rough.yc, rough.a, rough.D, S0, b0, g0] if p0 is None else p0, dtype=float)
    if g_fixed:
        p[6] = g0
    var0 = rough.var_dark
    sigma0 = np.sqrt(var0)
    gain = max(rough.var_far - var0, 0.0) / S0
    rr = slice(n_front, None)

    def evaluate(p):
        """Expected grey of each pixel and its Jacobian: D + S·m, clipped at 0 as the camera's
        read noise is (E max(Y, 0) for Y ~ N(D + S m, v0))."""
        xc, yc, a, D, S, b, g = p
        X, Y = rows - xc, cols - yc
        m = np.zeros(len(data))
        J = np.zeros((len(data), 7))
        for n, k in groups:
            F = _fringe_mean(X[k], Y[k], a, q, n, grad=True)
            m[k] = F[0]
            J[k, 0], J[k, 1], J[k, 2] = -S * F[1], -S * F[2], S * F[3]
        if b <= a:
            A, dX, dY, da, db = crescent_area_grad(X[rr], Y[rr], a, b)
            m[rr] += g * A
            Sg = S * g
            J[rr, 0] -= Sg * dX
            J[rr, 1] -= Sg * dY
            J[rr, 2] += Sg * da
            J[rr, 5] = Sg * db
            if not g_fixed:
                J[rr, 6] = S * A
        J[:, 3] = 1.0
        J[:, 4] = m
        lin = D + S * m
        t = lin / sigma0
        pred = sigma0 * (t * ndtr(t) + np.exp(-0.5 * t * t) / np.sqrt(2 * np.pi))
        return pred, J * ndtr(t)[:, None], lin

    def weights(lin, D):
        return 1.0 / (var0 + gain * np.maximum(lin - D, 0.0))

    pred, J, lin = evaluate(p)
    wgt = weights(lin, p[3])
    chi = float(np.sum(wgt * (data - pred) ** 2))
    lam, converged, nit, gains = 1e-3, False, 0, []
    # nit is read after the loop (the iterations taken), not inside it
    for nit in range(1, MAX_ITER + 1):  # noqa: B007
        A = J.T @ (J * wgt[:, None])
        rhs = J.T @ (wgt * (data - pred))
        fixed = np.diag(A) == 0  # no crescent in the window (b = a), or g given: b and g not fitted
        A[fixed, fixed], rhs[fixed] = 1.0, 0.0
        while True:
            step = np.linalg.solve(A + lam * np.diag(np.diag(A)), rhs)
            trial = p + step
            # ζ∞ a < b ≤ a (a crescent of the model)
            trial[5] = min(max(trial[5], MIN_ZETA * trial[2]), trial[2])
            trial[6] = min(max(trial[6], 0.0), MAX_CRESCENT_GREY)
            t_pred, t_J, t_lin = evaluate(trial)
            c_new = float(np.sum(wgt * (data - t_pred) ** 2))
            if c_new <= chi or lam > 1e8:
                break
            lam *= 10
        moved = float(np.max(np.abs((trial - p)[[0, 1, 2, 5]])))
        if c_new <= chi:
            gains.append(chi - c_new)
            p, pred, J, lin = trial, t_pred, t_J, t_lin
            wgt = weights(lin, p[3])
            chi = float(np.sum(wgt * (data - pred) ** 2))
            lam = max(lam / 10, 1e-9)
        flat = len(gains) >= FLAT_STEPS and sum(gains[-FLAT_STEPS:]) < CHI2_TOL
        if moved < STEP_TOL or flat or lam > 1e8:
            converged = moved < STEP_TOL or flat or lam > 1e8 and moved < 1e-3
            break
    A = J.T @ (J * wgt[:, None])
    fixed = np.diag(A) == 0
    A[fixed, fixed] = 1.0
    dof = len(data) - 7 + int(fixed.sum())
    chi2 = chi / dof
    res = wgt * (data - pred) ** 2
    chi2_front = float(np.sum(res[:n_front]) / max(n_front - 5, 1))
    d = np.sqrt(np.diag(A))
    vals, vecs = np.linalg.eigh(A / np.outer(d, d))
    keep = vals > 1e-9 * vals.max()
    cov = (vecs[:, keep] / vals[keep]) @ vecs[:, keep].T / np.outer(d, d) * max(1.0, chi2)
    cov[fixed, :] = cov[:, fixed] = 0.0
    for v in vecs[:, ~keep].T:  # a direction the image does not determine (a crescent's width and grey
        und = np.abs(v) > 0.1    # when it lies within one pixel row): its parameters' variances are inf
        cov[und, und] = np.inf
    return p, cov, chi2, chi2_front, converged, nit


def _ray_profiles(img, c, angles, s, T, block: int = 64):
    """Bilinear samples of img along rays from (c, c) at distances s, up to each ray's first sample ≥ T.

    The rays are sampled block by block outward and a ray stops once it has reached T; its later
    samples are −inf. The first crossing is therefore the same as with every sample computed, at
    the cost of the contact region only (not the whole field of view).
    """
    prof = np.full((len(angles), len(s)), -np.inf)
    cos, sin = np.cos(angles), np.sin(angles)
    todo = np.arange(len(angles))
    for start in range(0, len(s), block):
        ss = s[start:start + block]
        part = _bilinear(img, c + cos[todo, None] * ss, c + sin[todo, None] * ss)
        prof[todo, start:start + len(ss)] = part
        todo = todo[~(part >= T).any(axis=1)]
        if not todo.size:
            break
    return prof


def _first_crossing(profiles, s, T):
    """Subpixel position along each profile where it first reaches T (and whether it does)."""
    above = profiles >= T
    first = np.argmax(above, axis=1)
    ok = above.any(axis=1) & (first > 0)
    k = np.where(ok, first, 1)
    rows = np.arange(len(profiles))
    p0, p1 = profiles[rows, k - 1], profiles[rows, k]
    frac = np.where(p1 != p0, (T - p0) / (p1 - p0 + (p1 == p0)), 0.0)
    return s[k - 1] + frac * (s[1] - s[0]), ok


def _fit_circle(r, c):
    """Algebraic (Kåsa) least-squares circle through points; (row centre, col centre, radius)."""
    A = np.stack([r, c, np.ones_like(r)], axis=1)
    rhs = r * r + c * c
    sol, *_ = np.linalg.lstsq(A, rhs, rcond=None)
    rc, cc = sol[0] / 2, sol[1] / 2
    return rc, cc, float(np.sqrt(sol[2] + rc * rc + cc * cc))


def _box3(img):
    p = np.pad(img, 1, mode="edge")
    return sum(p[i:i + img.shape[0], j:j + img.shape[1]] for i in range(3) for j in range(3)) / 9.0


def _bilinear(img, r, c):
    r = np.clip(r, 0, img.shape[0] - 1.001)
    c = np.clip(c, 0, img.shape[1] - 1.001)
    r0, c0 = np.floor(r).astype(int), np.floor(c).astype(int)
    fr, fc = r - r0, c - c0
    return ((1 - fr) * (1 - fc) * img[r0, c0] + fr * (1 - fc) * img[r0 + 1, c0]
            + (1 - fr) * fc * img[r0, c0 + 1] + fr * fc * img[r0 + 1, c0 + 1])
