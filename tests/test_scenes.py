"""Contact images rendered from the model and their measurement (MODEL §5)."""

import numpy as np
import pytest

import poroslide
from poroslide import paper
from poroslide.indentation import static_scales
from poroslide.scenes import MAX_ITER, MIN_ZETA, Camera, fringe_intensity, measure, render

PAPER = paper.MATERIAL

R = PAPER["R"]


def scene(Fn, v, seed=0, cav=None, camera=Camera()):
    sc = static_scales(Fn=Fn, **PAPER)
    c = poroslide.contact_at_velocity(v / float(sc.v_c))
    return c, render(c, a0=float(sc.a0), R=R, p0=float(sc.p0), cavitation_pressure=cav, seed=seed,
                     camera=camera)


@pytest.mark.parametrize("Fn", [0.05, 0.2, 0.6])
@pytest.mark.parametrize("v", [1e-6, 2e-5, 1e-4, 1e-3])
def test_measurement_recovers_a_and_b_within_a_twentieth_of_a_pixel(Fn, v):
    for seed in range(3):
        c, s = scene(Fn, v, seed)
        m = measure(s.image, s.camera.pixel, R)
        px = s.camera.pixel
        assert abs(m.a - s.a) < 0.05 * px, (m.a - s.a) / px
        assert abs(m.b - s.b) < (0.05 * px if m.b_resolved else m.a - m.b_min), (m.b - s.b) / px
        assert m.crescent == ((s.a - s.b) / px > 1.5) or not m.b_resolved


def test_image_format_and_determinism():
    _, s1 = scene(0.2, 1e-4, seed=5)
    _, s2 = scene(0.2, 1e-4, seed=5)
    _, s3 = scene(0.2, 1e-4, seed=6)
    assert s1.image.shape == (600, 600) and s1.image.dtype == np.uint16
    assert 0 <= s1.image.min() and s1.image.max() <= 4095
    assert np.array_equal(s1.image, s2.image) and not np.array_equal(s1.image, s3.image)


def test_contact_is_dark_and_rings_fade_outward():
    c, s = scene(0.6, 1e-6)
    img = s.image.astype(float)
    mid = 299
    assert img[mid - 20:mid + 20, mid - 20:mid + 20].mean() < 0.02 * 4095
    profile = img[mid, mid + 98:].astype(float)  # outward from the contact edge (a ≈ 97 px)
    k = np.arange(1, len(profile) - 1)
    smooth = np.convolve(profile, np.ones(5) / 5, mode="same")
    maxima = k[(smooth[k] > smooth[k - 1]) & (smooth[k] >= smooth[k + 1])
               & (smooth[k] > 1.2 * np.median(profile))]
    assert len(maxima) >= 3  # several bright rings of equal thickness
    far = img[:10].mean()
    assert abs(far - Camera().background * Camera().contrast * 4095) < 0.02 * 4095  # rings faded far out


def test_fringe_law_zero_at_contact_and_first_bright_ring_near_quarter_wave():
    h = np.linspace(0, 400e-9, 4001)
    I = fringe_intensity(h)
    assert I[0] == 0.0
    first_max = h[np.argmax(I[: 2000])]
    assert first_max == pytest.approx(550e-9 / (4 * 1.333), rel=0.05)


def test_lost_contact_crescent_is_grey_at_the_trailing_edge():
    c, s = scene(0.6, 1e-3)
    img = s.image.astype(float)
    px = s.camera.pixel
    # on the axis, between the rear contact edge (b) and the circle (a): the crescent, image rows above the
    # centre
    row = int(round(299.5 - 0.5 * (s.a + s.b) / px))
    grey = img[row - 1:row + 2, 298:302].mean()
    assert 0.1 * 4095 < grey < 0.9 * 4095
    assert img[300 + int(0.5 * s.a / px), 299] < 0.05 * 4095  # the leading half is in contact


def test_cavity_appears_only_below_the_threshold():
    _, s = scene(1.0, 5e-5, cav=6.0e6)  # paper Fig. 3: Fn = 1 N, v = 0.05 mm/s
    assert s.cavity
    for Fn, v in [(0.6, 1e-6), (0.6, 1e-3), (0.2, 2e-5)]:
        assert not scene(Fn, v, cav=6.0e6)[1].cavity
    assert not scene(1.0, 5e-5, cav=None)[1].cavity


def test_measure_rejects_an_image_without_contact():
    flat = np.full((600, 600), 1500, dtype=np.uint16)
    with pytest.raises(ValueError, match=r"no dark contact region .*does not stand out of the noise"):
        measure(flat, 2e-6, R)
    with pytest.raises(ValueError, match=r"^pixel must be finite and > 0"):
        measure(scene(0.2, 1e-6)[1].image, -1.0, R)


def test_pixel_areas_are_exact():
    """The closed-form areas of a unit pixel inside a disk, and of the crescent (inside the circle,
    x < 0, outside the half-ellipse), against 400 × 400 points per pixel (their own error ≤ ~1/400 of
    the edge length), and the crescent's total area against π a (a − b)/2 to rounding."""
    from poroslide.scenes import _disk_in_rect, crescent_area

    rng = np.random.default_rng(11)
    t = (np.arange(400) + 0.5) / 400 - 0.5
    for rho in (0.7, 3.3, 41.0):
        X, Y = rng.uniform(-rho - 1, rho + 1, (2, 60))
        exact = _disk_in_rect(X - 0.5, X + 0.5, Y - 0.5, Y + 0.5, rho)
        brute = [((x + t[:, None]) ** 2 + (y + t[None, :]) ** 2 < rho * rho).mean()
                 for x, y in zip(X, Y, strict=True)]
        assert np.abs(exact - brute).max() < 4e-3
    a, b = 30.3, 22.7
    X, Y = np.meshgrid(np.arange(-35, 5) + 0.5, np.arange(-35, 35) + 0.5, indexing="ij")
    A = crescent_area(X, Y, a, b)
    assert A.sum() == pytest.approx(np.pi * a * (a - b) / 2, rel=1e-11)
    k = (A > 0) & (A < 1)  # pixels an edge crosses
    s = (np.arange(100) + 0.5) / 100 - 0.5
    xs, ys = X[k][:, None, None] + s[:, None], Y[k][:, None, None] + s[None, :]
    inside = (xs**2 + ys**2 < a * a) & (xs < 0) & ((xs / b) ** 2 + (ys / a) ** 2 > 1)
    assert np.abs(A[k] - inside.mean(axis=(1, 2))).max() < 0.02


@pytest.mark.parametrize("a, b", [(30.3, 22.7), (20.0, 5.5), (80.0, 79.5), (120.3, 119.9), (50.0, 50.0)])
def test_crescent_area_gradient_is_the_areas_derivative(a, b):
    """`crescent_area_grad`'s closed-form derivatives in X, Y, a, b against finite differences of
    `crescent_area` over every pixel the crescent can touch: central ones, and at b = a (a disk: no
    crescent) one-sided ones inside the fit's domain b ≤ a. Each difference within its own error:
    rounding (the areas are differences of disk segments of area ~a²: ≲ 200 a² ε / step) and
    truncation, estimated pixel by pixel from the same difference at twice the step (central: the error
    at step h is a third of the change from 2h; one-sided: equal to it)."""
    from poroslide.scenes import crescent_area, crescent_area_grad

    rng = np.random.default_rng(int(10 * a + b))
    X, Y = np.meshgrid(np.arange(-a - 3, 3), np.arange(-a - 3, a + 3), indexing="ij")
    X, Y = X.ravel() + rng.uniform(-0.5, 0.5), Y.ravel() + rng.uniform(-0.5, 0.5)
    A, dX, dY, da, db = crescent_area_grad(X, Y, a, b)
    assert np.array_equal(A, crescent_area(X, Y, a, b))

    def area(dx=0.0, dy=0.0, d_a=0.0, d_b=0.0):
        return crescent_area(X + dx, Y + dy, a + d_a, b + d_b)

    def central(h):
        return [(area(dx=h) - area(dx=-h)) / (2 * h), (area(dy=h) - area(dy=-h)) / (2 * h),
                (area(d_a=h) - area(d_a=-h)) / (2 * h), (area(d_b=h) - area(d_b=-h)) / (2 * h)]

    def one_sided(h):  # a up and b down: b ≤ a
        return [np.zeros_like(X), np.zeros_like(X), (area(d_a=h) - A) / h, (A - area(d_b=-h)) / h]

    h = 1e-4
    diff, share = (central, 1 / 3) if b < a else (one_sided, 1.0)
    fine, coarse = diff(h), diff(2 * h)
    rounding = 200 * a * a * np.finfo(float).eps / h
    for name, got, ref, ref2 in zip("XYab", (dX, dY, da, db), fine, coarse, strict=True):
        bound = rounding + 1.5 * share * np.abs(ref2 - ref)
        assert np.all(np.abs(got - ref) <= bound), (name, float(np.max(np.abs(got - ref) - bound)))
        assert np.median(bound) < 1e-5  # tight: the derivatives are of order 1 where an edge crosses
    if b == a:
        assert np.abs(da).max() > 0.1 and np.allclose(da, -db, atol=1e-6)  # only a − b matters at b = a


def test_fringe_quadrature_is_converged():
    """`fringe_orders` gives the fringes' pixel means to 5e-5 of the far-field grey against 40 × 40
    Gauss points, at the contact edge (the kink of the gap) and away from it, for pixels of 0.5-2 µm
    and spheres of 5-50 mm."""
    from poroslide.scenes import _fringe_mean, fringe_orders

    for a, R, pixel in [(300, 25.9e-3, 1e-6), (20, 25.9e-3, 2e-6), (150, 5e-3, 1e-6), (60, 50e-3, 2e-6),
                        (200, 25.9e-3, 0.5e-6), (100, 25.9e-3, 2e-6), (50, 5e-3, 2e-6)]:
        q = pixel**2 / (2 * R)
        X, Y = np.meshgrid(np.arange(a - 3, a + 60) + 0.37, np.arange(-40, 40, 3) + 0.21, indexing="ij")
        X, Y = X.ravel(), Y.ravel()
        ref = _fringe_mean(X, Y, a, q, 40)[0]
        n = fringe_orders(np.hypot(X, Y), a, q)
        got = np.empty_like(ref)
        for k in np.unique(n):
            sel = n == k
            got[sel] = _fringe_mean(X[sel], Y[sel], a, q, int(k))[0]
        assert np.abs(got - ref).max() < 5e-5, (a, R, pixel)


def test_rendered_pixels_are_the_pixel_means_of_the_scene():
    """A noise-free rendered image against the scene sampled at 48 × 48 points per pixel (regions by
    point, fringes by point): each pixel agrees to the brute force's own error, and the rear edge on the
    sliding axis (its crescent's integrated grey over its grey) sits where the brute force puts it
    to 0.02 px."""
    from poroslide.contact.branch import contact_at_zeta
    from poroslide.scenes import _fringe, mean_intensity

    c = contact_at_zeta(0.8)
    pixel, R, size = 4e-6, 25.9e-3, 96
    a_px = 31.37
    cam = Camera(size=size, pixel=pixel, photons_full_scale=1e15, read_noise=0.0)
    q = pixel**2 / (2 * R)
    g = float(_fringe(60e-9))
    centres = np.arange(size) - (size - 1) / 2
    rows = np.arange(int(size / 2 - a_px - 4), size // 2)  # the rear half of the sliding axis
    X, Y = np.meshgrid(centres[rows], centres[size // 2 - 3: size // 2 + 3], indexing="ij")
    exact = mean_intensity(X, Y, a_px, c.zeta * a_px, q, g)
    s = (np.arange(48) + 0.5) / 48 - 0.5
    x, y = X[..., None, None] + s[:, None], Y[..., None, None] + s[None, :]
    r2 = x * x + y * y
    contact = (r2 < a_px**2) & ((x >= 0) | ((x / (c.zeta * a_px)) ** 2 + (y / a_px) ** 2 <= 1))
    crescent = (r2 < a_px**2) & ~contact
    point = np.where(crescent, g, np.where(contact, 0.0, _fringe(np.maximum((r2 - a_px**2) * q, 0.0))))
    brute = point.mean(axis=(-1, -2))
    # a straight edge through a pixel: ≤ 1/48 per sample row
    assert np.abs(exact - brute).max() < 2.5 * g / 48
    inner = X[:, 0] > -c.zeta * a_px - 2  # contact to crescent: the rows about the rear edge
    edge_exact = exact[inner].sum(axis=0) / g
    edge_brute = brute[inner].sum(axis=0) / g
    assert np.abs(edge_exact - edge_brute).max() < 0.02
    img = render(c, a0=a_px * pixel / float(c.abar), R=R, p0=1e5, camera=cam).image.astype(float)
    grey = 4095 * cam.background * cam.contrast
    # rounding only
    assert np.abs(img[rows][:, size // 2 - 3: size // 2 + 3] - grey * exact).max() <= 0.5 + 1e-9


QUIET = dict(photons_full_scale=1e15, read_noise=0.0)


def _zeta_scene(zeta, a_px, pixel, camera_kw, seed=0, R=R):
    from poroslide.contact.branch import contact_at_zeta

    c = poroslide.contact_at_velocity(0.5) if zeta >= 1 else contact_at_zeta(zeta)
    size = 600 if a_px < 200 else 800
    cam = Camera(size=size, pixel=pixel, **camera_kw)
    return render(c, a0=a_px * pixel / float(c.abar), R=R, p0=1e5, camera=cam, seed=seed)


@pytest.mark.parametrize("zeta, a_px, pixel_um", [
    (1.0, 50, 2.0), (0.99, 150, 2.0), (0.9, 100, 2.0), (0.7, 200, 1.0), (0.5, 150, 4.0), (0.46, 25, 2.0),
    (0.93, 20, 2.0), (0.8, 60, 0.5), (0.6, 250, 1.0),
])
def test_measure_is_unbiased_on_noise_free_images(zeta, a_px, pixel_um):
    """|a − a_true| and |b − b_true| ≤ 0.05 px (resolved crescents) on noise-free images: the fit of
    the image's forward model has no bias of its own."""
    pixel = pixel_um * 1e-6
    s = _zeta_scene(zeta, a_px, pixel, QUIET)
    m = measure(s.image, pixel, R, crescent_grey=None)
    assert m.converged and abs(m.a - s.a) / pixel <= 0.05
    if m.b_resolved:
        assert abs(m.b - s.b) / pixel <= 0.05
    if (s.a - s.b) / pixel >= 1.5:  # a crescent wider than a pixel row shows its own grey
        assert m.b_resolved and m.crescent


@pytest.mark.parametrize("zeta, a_px",
                         [(0.95, 20), (0.97, 50), (0.98, 100), (0.96, 40), (0.985, 100), (0.99, 150)])
def test_narrow_crescents_are_measured_or_flagged(zeta, a_px):
    """Crescents 1-3 px wide on the axis: b within 0.3 px when resolved; unresolved, its bound
    [b_min, a] holds the truth. With the crescent's grey given (calibrated on wide crescents), b is
    resolved within 0.3 px. Default camera, 3 seeds. Each fit converges: along the valley of a
    crescent whose width and grey the image does not tell apart, it stops once χ² no longer falls."""
    from poroslide.scenes import _fringe

    pixel = 2e-6
    for seed in range(3):
        s = _zeta_scene(zeta, a_px, pixel, {}, seed=seed)
        m = measure(s.image, pixel, R)
        assert m.converged and m.nit < MAX_ITER, (zeta, a_px, seed, m.nit)
        if m.b_resolved:
            assert abs(m.b - s.b) / pixel < 0.3, ((m.b - s.b) / pixel, m)
        else:
            assert m.b_min - 2 * m.a_se <= s.b <= m.a + 2 * m.a_se
        g = measure(s.image, pixel, R, crescent_grey=float(_fringe(60e-9)))
        assert g.b_resolved and abs(g.b - s.b) / pixel < 0.3
        assert g.converged and g.nit < MAX_ITER, (zeta, a_px, seed, g.nit)


#: Images of the paper's set-up on which the iteration used to reach MAX_ITER: (load [N], v [m/s],
#: noise seed), drawn by the default calibration on images. Crescents within one pixel row (their
#: width × grey alone is seen) and crescents of no grey (their b is not seen).
VALLEYS = [(0.05, 4.5299442732137085e-06, 6455325849065524600), (0.05, 5e-06, 2652998464325831923),
           (0.6, 1e-06, 8462444265732272117), (0.6, 2e-06, 3551867972076009274)]


@pytest.mark.parametrize("Fn, v, seed", VALLEYS)
def test_a_valley_the_image_does_not_determine_ends_the_iteration(Fn, v, seed):
    """On an undetermined crescent the fit converges (χ² no longer falls) before MAX_ITER, reports b
    unresolved with a bound that holds the truth, and a within 4 of its standard errors."""
    from poroslide.contact import contact_at_velocity
    from poroslide.material import Material
    from poroslide.scenes import expose, intensity

    material = Material(**paper.MATERIAL)
    sc = material.scales(Fn)
    c = contact_at_velocity(v / float(sc.v_c))
    cam = Camera()
    clean = intensity(c, a0=float(sc.a0), R=material.R, p0=float(sc.p0), camera=cam)
    image = expose(*clean, cam, seed).image
    m = measure(image, cam.pixel, material.R)
    assert m.converged and m.nit < MAX_ITER, m.nit
    assert not m.b_resolved
    a_true, b_true = clean[1], clean[2]
    assert abs(m.a - a_true) <= 4 * m.a_se, ((m.a - a_true) / m.a_se)
    assert m.b_min - 2 * m.a_se <= b_true <= m.a + 2 * m.a_se
    assert m.b_min >= MIN_ZETA * m.a * (1 - 1e-12)  # the bound is never wider than the fit's own


def test_standard_errors_follow_the_scatter():
    """Over 24 noise draws of one scene, at the default and a dim camera: the mean error is within 4
    of its SEs (|bias| ≤ 0.01 px), and the spread of the errors matches the reported standard errors
    within 35 %."""
    from poroslide.contact.branch import contact_at_zeta
    from poroslide.scenes import _fringe, expose, intensity

    c = contact_at_zeta(0.8)
    pixel = 2e-6
    for kw in ({}, dict(photons_full_scale=2e3, read_noise=12.0)):
        cam = Camera(pixel=pixel, **kw)
        clean = intensity(c, a0=80 * pixel / float(c.abar), R=R, p0=1e5, camera=cam)
        m = [(measure(expose(*clean, cam, seed).image, pixel, R, crescent_grey=float(_fringe(60e-9))))
             for seed in range(24)]
        for got, true, se in (([x.a for x in m], clean[1], [x.a_se for x in m]),
                              ([x.b for x in m], clean[2], [x.b_se for x in m])):
            err = (np.array(got) - true) / pixel
            se = np.array(se) / pixel
            assert abs(err.mean()) <= max(4 * err.std(ddof=1) / np.sqrt(len(err)), 0.01)
            assert 0.65 < err.std(ddof=1) / se.mean() < 1.35, (err.std(ddof=1), se.mean())


def test_a_dim_low_contrast_contact_is_measured_not_refused():
    """200 photons at full scale and read noise 40: the border's noise is a tenth of the contrast;
    the contact is plain to the eye, and measured with a larger standard error."""
    pixel = 2e-6
    s = _zeta_scene(0.8, 80, pixel, dict(photons_full_scale=200, read_noise=40.0), seed=3)
    m = measure(s.image, pixel, R)
    quiet = measure(_zeta_scene(0.8, 80, pixel, {}, seed=3).image, pixel, R)
    assert abs(m.a - s.a) < 4 * m.a_se + 0.05 * pixel and m.a_se > 3 * quiet.a_se


@pytest.mark.parametrize("Fn", [0.05, 0.6])
@pytest.mark.parametrize("vbar", [3**0.5, 3.0, 30.0])
def test_rear_edge_near_the_friction_peak_is_measured_within_a_twentieth_of_a_pixel(Fn, vbar):
    """Near the friction peak (the data's extra velocities, v/v_c = √3, 3) and far above it."""
    sc = static_scales(Fn=Fn, **PAPER)
    c = poroslide.contact_at_velocity(vbar)
    for seed in range(2):
        s = render(c, a0=float(sc.a0), R=R, p0=float(sc.p0), seed=seed)
        m = measure(s.image, s.camera.pixel, R)
        assert abs(m.a - s.a) < 0.05 * s.camera.pixel and abs(m.b - s.b) < 0.05 * s.camera.pixel, (
            (m.a - s.a) / s.camera.pixel, (m.b - s.b) / s.camera.pixel)
        assert m.crescent


@pytest.mark.parametrize("R, pixel_um, a_px, zeta", [
    (49e-3, 2.0, 31, 0.98),   # a large sphere: the ring shift 2R h½ (px²) exceeds a²; b came out 0
    (49e-3, 2.0, 31, 0.9),
    (25.9e-3, 1.0, 40, 0.85),  # a 6 px crescent taken for a ring edge: b came out 34 px short
    (25.9e-3, 1.0, 40, 0.97),
    (25.9e-3, 2.0, 20, 0.85),
])
def test_a_crescent_inside_the_front_circle_is_not_taken_for_a_ring_edge(R, pixel_um, a_px, zeta):
    """The rear crossing of a crescent lies inside the front circle (rb < a); a ring edge lies at
    √(a² + 2R h½/pixel²) > a. The crossing is classed by the nearer of the two, so that a narrow
    crescent on a small contact or under a large sphere is measured as the step it is."""
    from poroslide.contact.branch import contact_at_zeta

    pixel = pixel_um * 1e-6
    c = contact_at_zeta(zeta)
    a0 = a_px * pixel / float(c.abar)
    scene = render(c, a0=a0, R=R, p0=1e5, camera=Camera(pixel=pixel, photons_full_scale=1e15, read_noise=0.0))
    m = measure(scene.image, pixel, R)
    if (1 - zeta) * a_px >= 2:  # a crescent of 2 px or more is seen as one
        assert m.crescent and m.b_resolved
    if m.b_resolved:
        assert abs(m.b - scene.b) < 0.05 * pixel, (m.b - scene.b) / pixel
    else:
        assert m.b_min <= scene.b <= m.a
    assert abs(m.a - scene.a) < 0.05 * pixel
