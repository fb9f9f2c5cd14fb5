"""Contact images rendered from the model and their measurement (MODEL §5)."""

import numpy as np
import pytest

import poroslide
from poroslide import paper
from poroslide.indentation import static_scales
from poroslide.scenes import Camera, fringe_intensity, measure, render

PAPER = paper.MATERIAL

R = PAPER["R"]


def scene(Fn, v, seed=0, cav=None, camera=Camera()):
    sc = static_scales(Fn=Fn, **PAPER)
    c = poroslide.contact_at_velocity(v / float(sc.v_c))
    return c, render(c, a0=float(sc.a0), R=R, p0=float(sc.p0), cavitation_pressure=cav, seed=seed, camera=camera)


@pytest.mark.parametrize("Fn", [0.05, 0.2, 0.6])
@pytest.mark.parametrize("v", [1e-6, 2e-5, 1e-4, 1e-3])
def test_measurement_recovers_a_and_b_within_one_pixel(Fn, v):
    for seed in range(3):
        c, s = scene(Fn, v, seed)
        m = measure(s.image, s.camera.pixel, R)
        px = s.camera.pixel
        assert abs(m.a - s.a) < px, (m.a - s.a) / px
        assert abs(m.b - s.b) < px, (m.b - s.b) / px
        assert m.crescent == (c.zeta < 0.999)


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
    maxima = k[(smooth[k] > smooth[k - 1]) & (smooth[k] >= smooth[k + 1]) & (smooth[k] > 1.2 * np.median(profile))]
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
    # on the axis, between the rear contact edge (b) and the circle (a): the crescent, image rows above the centre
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
    with pytest.raises(ValueError, match="no dark contact region"):
        measure(flat, 2e-6, R)
    with pytest.raises(ValueError, match=r"^pixel must be finite and > 0"):
        measure(scene(0.2, 1e-6)[1].image, -1.0, R)


def test_supersampled_edge_pixels_are_the_mean_over_the_pixel():
    """Where the anti-aliased image differs from the pixel-centre one (the crescent's and the cavity's
    edges), each pixel equals the block mean of a 4× finer pixel-centre image: the 4 × 4 subsamples
    of a pixel are the centres of the finer pixels. Noise-free camera (12-bit rounding only)."""
    quiet = dict(photons_full_scale=1e12, read_noise=0.0)
    coarse, fine = Camera(size=150, pixel=8e-6, **quiet), Camera(size=600, pixel=2e-6, **quiet)
    sc = static_scales(Fn=1.0, **PAPER)
    c = poroslide.contact_at_velocity(5e-5 / float(sc.v_c))  # paper Fig. 3: crescent and cavity
    shot = lambda cam, k: render(c, a0=float(sc.a0), R=R, p0=float(sc.p0), camera=cam,  # noqa: E731
                                 cavitation_pressure=6.0e6, supersample=k)
    img, centre = shot(coarse, 4).image.astype(float), shot(coarse, 1).image.astype(float)
    block = shot(fine, 1).image.astype(float).reshape(150, 4, 150, 4).mean(axis=(1, 3))
    edge = np.abs(img - centre) > 2  # (elsewhere they differ by the rounding of the noise only)
    assert shot(coarse, 4).cavity and edge.sum() > 50
    assert np.abs(img - block)[edge].max() <= 1.0
    assert np.abs(centre - block)[edge].mean() > 100 * max(np.abs(img - block)[edge].mean(), 0.01)
    # intermediate greys between the dark contact and the crescent: the edge is no longer a stair
    crescent_grey = 4095 * float(fringe_intensity(60e-9))
    assert ((img > 0.2 * crescent_grey) & (img < 0.8 * crescent_grey) & edge).sum() > 10


@pytest.mark.parametrize("Fn", [0.05, 0.6])
@pytest.mark.parametrize("vbar", [3**0.5, 3.0, 30.0])
def test_anti_aliased_rear_edge_is_measured_within_one_pixel(Fn, vbar):
    """Near the friction peak (the data's extra velocities, v/v_c = √3, 3) and far above it."""
    sc = static_scales(Fn=Fn, **PAPER)
    c = poroslide.contact_at_velocity(vbar)
    for seed in range(2):
        s = render(c, a0=float(sc.a0), R=R, p0=float(sc.p0), seed=seed)
        m = measure(s.image, s.camera.pixel, R)
        assert abs(m.a - s.a) < s.camera.pixel and abs(m.b - s.b) < s.camera.pixel, ((m.a - s.a) / s.camera.pixel,
                                                                                       (m.b - s.b) / s.camera.pixel)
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
    if (1 - zeta) * a_px >= 2:  # a crescent of 2 px or more is seen as one (a sub-pixel one reads b ≈ a)
        assert m.crescent
    assert abs(m.b - scene.b) < 1.0 * pixel, (m.b - scene.b) / pixel
    assert abs(m.a - scene.a) < 0.5 * pixel
