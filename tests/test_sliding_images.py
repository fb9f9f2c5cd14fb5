"""κ from the contact shape measured on rendered images, with each image's standard errors: consistent
with κ from indentation and with the truth, on set-ups other than the paper's (MODEL §5-6).

Each set-up draws an indentation dataset (a(t) + Gaussian noise) and a friction dataset whose radii are
measured on contact images (`synthetic.friction_dataset`, radii="scenes"), fits the indentation curves
jointly (`fitting.fit_joint`) and the contact shapes jointly (`sliding_fit.fit_sliding_joint` through the
workflow's table), and compares the two κ (z of the difference of the logarithms) and each with the truth.
"""

import numpy as np
import pandas as pd
import pytest

from poroslide import synthetic
from poroslide.fitting import fit_joint
from poroslide.material import Material
from poroslide.pipeline.derived.sliding import fit_sliding_table
from poroslide.scenes import Camera
from poroslide.sliding_fit import fit_sliding, kappa_consistency

SETUPS = {
    # name: material, loads [mN], velocities [mm/s], pixel [µm]
    "paper": (dict(R=25.9e-3, e0=3.1e-6, E_tilde=43e6, kappa=5.5e-18), (50, 200, 600), (1e-3, 1.0), 2.0),
    "softer, thicker": (dict(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17), (30, 120, 480), (1e-3, 1.0), 2.0),
    "small contacts": (dict(R=5e-3, e0=2e-6, E_tilde=80e6, kappa=1e-18), (10, 40, 100), (2e-4, 0.5), 2.0),
    "permeable": (dict(R=25.9e-3, e0=3.1e-6, E_tilde=43e6, kappa=1e-16), (50, 200, 600), (1e-2, 10.0), 2.0),
    "one load, fine pixels": (dict(R=15e-3, e0=4e-6, E_tilde=30e6, kappa=8e-18), (150,), (1e-3, 1.0), 1.0),
}


def _kappas(name, seed=20180720):
    params, loads_mN, (v_lo, v_hi), pixel_um = SETUPS[name]
    material = Material(**params)
    loads = np.array(loads_mN, float) * 1e-3
    v = np.geomspace(v_lo, v_hi, 10) * 1e-3
    camera = Camera(pixel=pixel_um * 1e-6)
    fr = pd.DataFrame(synthetic.friction_dataset(material, loads, v, noise_Ft_rel=0.03, seed=seed,
                                                 camera=camera,
                                                 near_vc=(3, 2.0)))
    a0_px = [float(material.scales(F).a0) / camera.pixel for F in loads]
    tau_max = max(float(material.scales(F).tau) for F in loads)
    times = np.geomspace(min(0.1, tau_max / 100), max(3000.0, 100 * tau_max), 60)
    ind = synthetic.indentation_dataset(material, loads, times, noise_a_m=0.5e-6, seed=seed)
    curves = [(F, times, ind["a_um"][ind["load_mN"] == F * 1e3] * 1e-6) for F in loads]
    if len(loads) > 1:
        joint = fit_joint(curves, R=material.R, e0=material.e0)
        k_ind, k_ind_se = joint.kappa, joint.kappa_se
        table = fit_sliding_table(fr, R=material.R, e0=material.e0)
        s = table[table.fit == "joint"].iloc[0]
        k_sl, k_sl_se, ok = s.kappa_m4_per_N_s, s.kappa_se_m4_per_N_s, bool(s.success)
    else:
        from poroslide.fitting import fit_load

        f = fit_load(*curves[0][1:], R=material.R, e0=material.e0, Fn=loads[0])
        k_ind, k_ind_se = f.kappa, f.kappa_se
        sl = fit_sliding(fr.v_mm_s * 1e-3, fr.a_um * 1e-6, fr.b_um * 1e-6, R=material.R, e0=material.e0,
                         Fn=loads[0],
                         a_se=fr.a_se_um * 1e-6, b_se=fr.b_se_um * 1e-6, ab_corr=fr.ab_corr)
        k_sl, k_sl_se, ok = sl.kappa, sl.kappa_se, sl.success
    return material, a0_px, (k_ind, k_ind_se), (k_sl, k_sl_se, ok)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(SETUPS))
def test_kappa_from_measured_shapes_agrees_with_indentation_and_truth(name):
    """|z| < 2 between the sliding and the indentation κ, and the sliding κ within 2 of its SEs of the
    truth (the radii's errors are the images' own, so the SE is not fitted to the residuals)."""
    material, a0_px, (k_ind, k_ind_se), (k_sl, k_sl_se, ok) = _kappas(name)
    assert ok
    if name == "small contacts":
        assert max(a0_px) <= 40  # the set-up it stands for: contacts of at most 40 px radius
    _, z, _ = kappa_consistency(k_sl, k_sl_se, k_ind, k_ind_se)
    assert abs(z) < 2, (name, k_sl, k_sl_se, k_ind, k_ind_se)
    z_truth = np.log(k_sl / material.kappa) / (k_sl_se / k_sl)
    assert abs(z_truth) < 2, (name, k_sl, k_sl_se, material.kappa)


def test_the_images_have_the_crescent_gap_they_are_given():
    """friction_dataset's images are those of `scenes.intensity` with the crescent's water gap it is
    given (the workflow passes the config's scenes.crescent_gap_nm): a gap of other fringe grey gives
    another crescent, and each cached image is the scene drawn with its own gap."""
    from poroslide.contact import contact_at_velocity
    from poroslide.scenes import intensity

    gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    camera = Camera(size=300, pixel=2e-6)
    Fn = 0.1
    sc = gel.scales(Fn)
    v = 30 * float(sc.v_c)  # a crescent well beyond one pixel
    images: dict = {}
    for gap in (60e-9, 25e-9):
        synthetic.friction_dataset(gel, [Fn], [v], noise_Ft_rel=0.0, seed=1, radii="scenes", camera=camera,
                                   crescent_gap=gap, images=images)
    assert len(images) == 2
    contact = contact_at_velocity(v / float(sc.v_c), rtol=1e-10)
    drawn = {}
    for key, (clean, *_) in images.items():
        gap = key[-1]
        ref = intensity(contact, a0=float(sc.a0), R=gel.R, p0=float(sc.p0), camera=camera,
                        crescent_gap=gap)[0]
        # the same scene (its contact solved to rtol 1e-10): equal within the contact's own tolerance
        assert np.max(np.abs(clean - ref)) <= 1e-6, gap
        drawn[gap] = clean
    assert np.max(np.abs(drawn[60e-9] - drawn[25e-9])) > 0.05  # the crescent's grey differs
    with pytest.raises(ValueError, match="crescent_gap"):
        synthetic.friction_dataset(gel, [Fn], [v], noise_Ft_rel=0.0, seed=1, radii="scenes", camera=camera,
                                   crescent_gap=0.0)


def test_a_measurement_that_did_not_converge_is_reported(monkeypatch):
    """friction_dataset acts on each image's `converged` flag: a fit of the radii stopped by its
    iteration cap (here one iteration) gives a DegradedResultWarning naming the image's load and
    velocity; with the library's cap, none."""
    import warnings

    from poroslide import scenes
    from poroslide.errors import DegradedResultWarning

    gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    camera = Camera(size=300, pixel=2e-6)
    Fn = 0.1
    v = [0.5 * float(gel.scales(Fn).v_c), 30 * float(gel.scales(Fn).v_c)]
    args = dict(noise_Ft_rel=0.0, seed=1, radii="scenes", camera=camera)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DegradedResultWarning)
        synthetic.friction_dataset(gel, [Fn], v, **args)
    monkeypatch.setattr(scenes, "MAX_ITER", 1)
    with pytest.warns(DegradedResultWarning, match=r"the image at 100 mN, .* mm/s: the fit of its "
                                                   r"radii stopped unconverged after 1 iterations"):
        synthetic.friction_dataset(gel, [Fn], v, **args)
