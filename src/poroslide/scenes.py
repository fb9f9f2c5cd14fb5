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
- a pixel records the mean intensity over its area where it straddles two of
  these regions (4 × 4 supersampling of those pixels only), so the crescent's
  and the cavity's edges are anti-aliased as a camera's are;
- camera noise: shot noise of `photons_full_scale` photons at full scale,
  Gaussian read noise, and 12-bit quantization.

Image axes: the substrate moves from bottom to top (paper, Figs. 3 and 4), so
the sphere's leading edge (model x > 0) is at the bottom of the image: model
+x is image row +; model +y is image column +.

`measure` recovers a (across the sliding direction) and b (from the front arc's
centre to the rear edge along it; ζ = b/a) from an image, as the experiment does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _checks
from .contact.domain import contains

#: White-light band: centre and width [m]; refractive index of the water gap.
LAMBDA0 = 550e-9
BANDWIDTH = 70e-9
N_WATER = 1.333
COHERENCE = LAMBDA0**2 / (2 * np.pi * N_WATER * BANDWIDTH)
FULL_SCALE = 4095  # 12 bit
#: Points per pixel side where a pixel straddles two regions (`render`: anti-aliased edges).
SUPERSAMPLE = 4
#: Regions of the image plane (`render`), and the intensity of a cavity (a bright vapour pocket).
CONTACT, CRESCENT, FREE, CAVITY = 0, 1, 2, 3
CAVITY_INTENSITY = 0.95
#: Beyond this gap the fringe term e^{−(h/h_c)²} < 1e-21 and the intensity is the far-field grey
#: background·contrast to the last bit (`render` evaluates the fringes only nearer).
FADED_GAP = 7 * COHERENCE


@dataclass(frozen=True)
class Camera:
    """Image size, pixel size [m], exposure and noise (defaults: the paper's camera)."""

    size: int = 600
    pixel: float = 2.0e-6
    background: float = 0.8   # intensity scale, fraction of full scale
    contrast: float = 0.5     # fringe contrast: far-field grey = background·contrast
    photons_full_scale: float = 2.0e4
    read_noise: float = 4.0   # grey levels (of 4095)

    def grid(self):
        """Model coordinates (x along sliding, y across) [m] of the pixel centres."""
        c = (np.arange(self.size) - (self.size - 1) / 2) * self.pixel
        x, y = np.meshgrid(c, c, indexing="ij")  # row ↔ x, column ↔ y
        return x, y


@dataclass(frozen=True)
class Scene:
    """A rendered image and the truth it was rendered from (for tests and figures)."""

    image: np.ndarray  # uint16, values 0..4095
    camera: Camera
    a: float           # front radius [m]
    b: float           # rear semi-axis ζ a [m]
    cavity: bool


def fringe_intensity(h, camera: Camera = Camera()):
    """Mean intensity (fraction of full scale) of a water gap h ≥ 0 [m] in white light."""
    h = np.asarray(h, dtype=float)
    fringes = np.exp(-((h / COHERENCE) ** 2)) * np.cos(4 * np.pi * N_WATER * h / LAMBDA0)
    return camera.background * camera.contrast * (1 - fringes)


def render(contact, *, a0: float, R: float, p0: float, camera: Camera = Camera(), crescent_gap: float = 60e-9,
           cavitation_pressure: float | None = None, seed: int = 0, supersample: int = SUPERSAMPLE) -> Scene:
    """Render the steady contact `contact` (a ContactResult) at scale a0 [m], sphere R [m].

    Parameters
    ----------
    a0, R, p0 : float
        Static radius [m], sphere radius [m], pressure scale 2Fn/(π a0²) [Pa].
    crescent_gap : float
        Water gap in the lost-contact crescent [m].
    cavitation_pressure : float or None
        Cavitation where p < −cavitation_pressure [Pa]; None: no cavitation.
    seed : int
        Camera noise seed.
    supersample : int
        A pixel records the mean intensity over its area: where its 3 × 3 neighbourhood spans
        more than one region (contact, crescent, cavity, free gap), the intensity is averaged over
        supersample × supersample points of the pixel (anti-aliased edges of the crescent and the
        cavity); elsewhere the pixel centre's value is used. 1: pixel centres only.
    """
    a0 = _checks.positive_scalar("a0", a0)
    R = _checks.positive_scalar("R", R)
    p0 = _checks.positive_scalar("p0", p0)
    if not (isinstance(supersample, (int, np.integer)) and supersample >= 1):
        raise ValueError(f"supersample must be an integer >= 1, got {supersample!r}")
    a = contact.abar * a0
    threshold = _cavitation_threshold(contact, p0, cavitation_pressure)

    def shade(x, y):
        """Region and intensity at the points (x, y)."""
        label = _regions(x, y, contact, a0, a, p0, threshold)
        return label, _intensity(label, x, y, a, R, crescent_gap, camera)

    x, y = camera.grid()
    label, I = shade(x, y)
    if supersample > 1:
        _antialias(I, label, x, y, shade, supersample, camera.pixel)
    image = _expose(I, camera, seed)
    return Scene(image, camera, a, contact.zeta * a, bool((label == CAVITY).any()))


def _cavitation_threshold(contact, p0, cavitation_pressure):
    """−`cavitation_pressure` [Pa] when the contact's pressure falls below it somewhere, else None."""
    cavitates = (cavitation_pressure is not None and contact.zeta < 1.0
                 and _min_pressure(contact) * p0 < -cavitation_pressure)
    return -cavitation_pressure if cavitates else None


def _regions(x, y, contact, a0, a, p0, threshold):
    """Region of each point (x, y) [m]: CONTACT, CRESCENT, FREE or CAVITY (p < `threshold`, unless None)."""
    xs, ys = x / a0, y / a0                      # normalized coordinates
    disk = x * x + y * y < a * a * (1 + 1e-6)    # the contact lies in the circle of the front radius
    inside = np.zeros(x.shape, dtype=bool)
    # σ̄ ≥ 0 in the contact by construction
    inside[disk] = contains((xs[disk] + 1j * ys[disk]) / contact.abar, contact.zeta)
    label = np.where(inside, CONTACT, np.where(x * x + y * y < a * a, CRESCENT, FREE))
    if threshold is not None:
        # the pressure is only needed in the rear half of the contact, and only if it can cavitate there
        rear = inside & (x < 0)
        p = np.zeros_like(x)
        p[rear] = p0 * contact.pressure(xs[rear], ys[rear])
        label = np.where(p < threshold, CAVITY, label)
    return label


def _intensity(label, x, y, a, R, crescent_gap, camera):
    """Intensity (fraction of full scale) at the points (x, y) [m] of regions `label`."""
    gap = np.where(label == CRESCENT, crescent_gap, np.maximum((x * x + y * y - a * a) / (2 * R), 0.0))
    gap = np.where(label == CONTACT, 0.0, gap)
    I = np.full(gap.shape, camera.background * camera.contrast)  # rings faded: exactly this value
    near = gap < FADED_GAP
    I[near] = fringe_intensity(gap[near], camera)
    return np.where(label == CAVITY, CAVITY_INTENSITY, I)


def _antialias(I, label, x, y, shade, supersample, pixel):
    """Replace, in place, the intensity I of the pixels that straddle two regions by its mean over
    supersample × supersample points of the pixel (`shade(x, y)`: region and intensity)."""
    edge = _mixed_neighbourhood(label)
    offsets = ((np.arange(supersample) + 0.5) / supersample - 0.5) * pixel
    xs = (x[edge][:, None, None] + offsets[None, :, None]) + 0 * offsets[None, None, :]
    ys = (y[edge][:, None, None] + offsets[None, None, :]) + 0 * offsets[None, :, None]
    I[edge] = shade(xs, ys)[1].mean(axis=(1, 2))


def _expose(I, camera, seed):
    """The 12-bit camera image of intensities I: shot noise, read noise, quantization."""
    rng = np.random.default_rng(seed)
    photons = rng.poisson(np.clip(I, 0, None) * camera.photons_full_scale)
    grey = photons * (FULL_SCALE / camera.photons_full_scale) + camera.read_noise * rng.standard_normal(I.shape)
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
    """a, b [m] measured on an image, ζ = b/a, and how: edge points used, crescent seen."""

    a: float
    b: float
    zeta: float
    n_edge_points: int
    crescent: bool


def _half_gap() -> float:
    """The gap h at which the normalized fringe intensity first reaches half the far-field grey."""
    h = np.linspace(0, LAMBDA0 / (4 * N_WATER), 20001)
    f = 1 - np.exp(-((h / COHERENCE) ** 2)) * np.cos(4 * np.pi * N_WATER * h / LAMBDA0)
    return float(np.interp(0.5, f, h))


def measure(image, pixel: float, R: float) -> Measurement:
    """Measure a and b on a contact image, as in the experiment (paper, Fig. 5 inset).

    The dark level D is read at the image centre (in contact) and the far-field
    grey G on the image border (rings faded); edges are where the (3 × 3
    smoothed) intensity first crosses D + (G − D)/2 along rays from the centre,
    located with subpixel interpolation. At a Newton-ring edge that crossing
    lies where the gap is h½ (`_half_gap`, from the white-light fringe law), so
    the contact radius is r = √(r½² − 2 R h½). A least-squares circle through
    the corrected edge points of the leading half (image bottom) gives the front
    arc's centre and a. Along the sliding axis, upward from that centre, the rear
    edge is either a ring edge (corrected the same way) or, inside the circle,
    the step to the lost-contact crescent (used as it is); b is its distance to
    the centre.

    Parameters
    ----------
    image : 2-D array
    pixel : float
        Pixel size [m].
    R : float
        Sphere radius [m].
    """
    img = _checks.real_array("image", image, ndim=2).astype(float)
    pixel = _checks.positive_scalar("pixel", pixel)
    R = _checks.positive_scalar("R", R)
    n = img.shape[0]
    smooth = _box3(img)
    c = (n - 1) / 2
    D = float(np.median(img[int(c) - 3:int(c) + 4, int(c) - 3:int(c) + 4]))
    border = np.concatenate([img[:5].ravel(), img[-5:].ravel(), img[:, :5].ravel(), img[:, -5:].ravel()])
    G = float(np.median(border))
    if not G - D > 10 * (np.std(border) + 1):
        raise ValueError("image: no dark contact region at the image centre")
    T = D + 0.5 * (G - D)
    ring_shift = 2 * R * _half_gap() / pixel**2  # r½² − r² in pixel² at a ring edge
    step = 0.25
    angles = np.linspace(0, 2 * np.pi, 720, endpoint=False)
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
    rb = float(rb[0])
    ring_rb = np.sqrt(max(rb * rb - ring_shift, 0.0))
    # a crescent's step lies inside the front circle (rb < a), a ring edge at √(a² + shift) > a: the nearer
    # of the two decides (a threshold below a took narrow crescents, and any under a large sphere, for rings)
    crescent = rb < a_px + 0.5 * (np.sqrt(a_px**2 + ring_shift) - a_px)
    b_px = rb if crescent else ring_rb
    return Measurement(a=a_px * pixel, b=b_px * pixel, zeta=b_px / a_px, n_edge_points=int(lead.sum()),
                       crescent=bool(crescent))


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
