"""Tables for people (poroslide.pipeline.figures.tables): digits, units, no index, no nan, text wrapped."""

import math

import numpy as np
import pandas as pd
import pytest

from htmlcheck import problems, soup
from poroslide.pipeline.figures.tables import for_people, number


@pytest.mark.parametrize("x,digits,signed,text", [
    (50.0, 3, False, "50.0"), (0.012345, 3, False, "0.0123"), (43.147e6, 3, False, "4.31 × 10⁷"),
    (5.5e-18, 2, False, "5.5 × 10⁻¹⁸"), (-0.41, 2, True, "−0.41"), (0.41, 2, True, "+0.41"),
    (9.996, 3, False, "10.0"), (99999.6, 3, False, "1.00 × 10⁵"), (0.0, 3, False, "0"),
    (math.nan, 3, False, "—"), (math.inf, 3, False, "—"), (1234.5, 2, False, "1200"),
])
def test_number(x, digits, signed, text):
    assert number(x, digits, signed) == text


def test_number_round_trips_to_the_digits_asked():
    rng = np.random.default_rng(1)
    for x in 10.0 ** rng.uniform(-20, 20, 200) * rng.choice([-1, 1], 200):
        s = (number(x, 4).replace("−", "-").replace(" × 10", "e")
             .translate(str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")))
        # 4 significant digits: half a unit of the 4th, 5e-4 of a mantissa in [1, 10), at most
        assert float(s) == pytest.approx(x, rel=5e-4)


def test_table_for_people():
    long = "differs because " + "the model's exponent is not the paper's " * 8 + "END"
    df = pd.DataFrame({"load_mN": [50.0, np.nan], "E_tilde_Pa": [43.1e6, 43.2e6], "z": [0.5, -1.26],
                       "verdict": ["reproduced", long], "ok": [True, False], "dropped": [1, 2]})
    html = for_people(df, {"load_mN": "load (mN)", "E_tilde_Pa": "Ẽ (Pa)", "z": "z", "verdict": "verdict",
                           "ok": "within 3σ"},
                      digits={"load_mN": "int", "z": 2}, signed={"z"}, missing={"load_mN": "joint"}).to_html()
    doc = soup(html)
    assert [th.get_text() for th in doc.select("thead th")] == ["load (mN)", "Ẽ (Pa)", "z", "verdict",
                                                                "within 3σ"]
    rows = [[td.get_text() for td in tr.find_all("td")] for tr in doc.select("tbody tr")]
    assert rows[0] == ["50", "4.31 × 10⁷", "+0.50", "reproduced", "yes"]
    assert rows[1][:3] == ["joint", "4.32 × 10⁷", "−1.3"]
    assert rows[1][3] == long  # whole, not cut
    assert problems(html) == []
    css = doc.style.get_text()
    assert "text-align: left" in css and "white-space: normal" in css and "white-space: nowrap" in css


def test_unknown_column_is_named():
    with pytest.raises(KeyError, match="no column.s. kappa; the table has a"):
        for_people(pd.DataFrame({"a": [1.0]}), {"kappa": "κ"})


def test_scale_shows_a_column_in_the_headers_unit():
    html = for_people(pd.DataFrame({"d": [2.1e-7]}), {"d": "δ∞ (nm)"}, scale={"d": 1e9}).to_html()
    assert [td.get_text() for td in soup(html).select("tbody td")] == ["210"]


@pytest.mark.parametrize("column,text", [("v_peak_mm_s", "v peak (mm s⁻¹)"), ("E_tilde_se_Pa", "Ẽ SE (Pa)"),
                                         ("tau_s", "τ (s)"), ("kappa_m4_per_N_s", "κ (m⁴ N⁻¹ s⁻¹)"),
                                         ("Ft_over_Fn", "Fₜ/Fₙ"), ("exponent_below", "exponent below"),
                                         ("delta_inf_m", "δ∞ (m)"), ("load_mN", "load (mN)")])
def test_header_from_column_names(column, text):
    from poroslide.pipeline.figures.tables import header

    assert header(column) == text


def test_auto_keeps_a_named_index_as_a_column():
    from poroslide.pipeline.figures.tables import auto

    df = pd.DataFrame({"load_mN": [50.0, 600.0], "tau_s": [11.5, 39.9]}).set_index("load_mN")
    doc = soup(auto(df).to_html())
    assert [th.get_text() for th in doc.select("thead th")] == ["load (mN)", "τ (s)"]
    assert problems(str(doc)) == []


def test_whole_numbers_are_shown_as_integers_unless_digits_are_given():
    df = pd.DataFrame({"load_mN": [50.0, 600.0], "n": [6, 6], "x": [2.0, 3.0]})
    table = for_people(df, {"load_mN": "load (mN)", "n": "replicates", "x": "x"}, digits={"x": 3})
    doc = soup(table.to_html())
    assert [td.get_text() for td in doc.select("tbody td")][:3] == ["50", "6", "2.00"]


# --- the one estimate of the Fₜ(v) exponents, read from the rule's table ------------------------

def _noisy_friction(seed=3, k_rise=0.5, k_fall=-0.3):
    """Friction data with a broken power law per load and 3 % noise, with Pe = v/v_c."""
    rng = np.random.default_rng(seed)
    rows = []
    for load, vc, c in [(50.0, 0.01, 20.0), (200.0, 0.007, 80.0), (600.0, 0.005, 300.0)]:
        v = np.geomspace(1e-3, 1, 13)
        ft = (np.where(v < vc, c * (v / vc) ** k_rise, c * (v / vc) ** k_fall)
              * np.exp(0.03 * rng.standard_normal(13)))
        rows += [dict(load_mN=load, v_mm_s=x, Ft_mN=f, Pe=x / vc) for x, f in zip(v, ft, strict=True)]
    return pd.DataFrame(rows)


def test_ft_exponent_is_the_rules_fit_whether_read_back_from_csv_or_not(tmp_path):
    """`ft_exponent` quotes the shared-slope fit of `regimes.friction_guides` (what the rule writes),
    the same through the CSV the rule writes, with the points of the regime counted over the loads."""
    from poroslide.pipeline.derived.regimes import friction_guides, regime_points, shared_exponent
    from poroslide.pipeline.figures.tables import ft_exponent
    from poroslide.pipeline.workflow import io

    df = _noisy_friction()
    guides = friction_guides(df)
    io.write_csv(guides, tmp_path / "guides.csv")
    back = pd.read_csv(tmp_path / "guides.csv")
    pts = regime_points(df)
    for regime in ("rising", "falling"):
        q = pts[pts.regime == regime]
        e = shared_exponent(q.v_mm_s, q.Ft_mN, q.load_mN)
        got = ft_exponent(guides, regime)
        assert (got["exponent"], got["se"], got["n"], got["n_loads"]) == (e.exponent, e.se, e.n_points, 3)
        again = ft_exponent(back.set_index("load_mN"), regime)  # the CSV keeps 10 significant digits
        assert again["exponent"] == pytest.approx(e.exponent, rel=1e-9)
        assert again["se"] == pytest.approx(e.se, rel=1e-9)
        assert again["n"] == e.n_points


def test_ft_exponent_refuses_slopes_that_are_not_shared_and_gives_nan_without_a_fit():
    from poroslide.pipeline.figures.tables import ft_exponent

    guides = pd.DataFrame(dict(load_mN=[50.0, 200.0], n_rising=[4, 5], exponent_rising=[0.5, 0.51],
                               exponent_rising_se=[0.01, 0.01], n_falling=[1, 2],
                               exponent_falling=[np.nan, np.nan],
                               exponent_falling_se=[np.nan, np.nan]))
    with pytest.raises(ValueError, match="not one slope shared"):
        ft_exponent(guides, "rising")
    none = ft_exponent(guides, "falling")
    assert np.isnan(none["exponent"]) and np.isnan(none["se"]) and none["n"] == 3 and none["n_loads"] == 0
    with pytest.raises(ValueError, match="regime is one of"):
        ft_exponent(guides, "peak")


@pytest.mark.parametrize("x,se,signed,text", [
    (0.4971234, 0.0018, False, "0.4971 ± 0.0018"), (0.25, 0.05, False, "0.250 ± 0.050"),
    (-0.6, 0.05, False, "−0.600 ± 0.050"), (0.497, 0.0018, True, "+0.4970 ± 0.0018"),
    (43.1e6, 62600, False, "(4.3100 ± 0.0063) × 10⁷"), (5.49e-18, 2.01e-20, False, "(5.490 ± 0.020) × 10⁻¹⁸"),
    (4560.0, 123.0, False, "4560 ± 120"), (0.5, 0.00996, False, "0.500 ± 0.010"), (-1e-4, 0.05, False,
                                                                                   "0.000 ± 0.050"),
    (1.0, math.nan, False, "1.00"), (math.nan, 0.1, False, "—"),
    (2.099884e-17, 8.8e-22, False, "(2.09988 ± 0.00009) × 10⁻¹⁷"), (5.5e-18, 1e-26, False,
                                                                    "(5.50000 ± <0.00001) × 10⁻¹⁸"),
])
def test_value_with_its_standard_error(x, se, signed, text):
    """The SE to two significant digits, never rounded to zero (0.0018, not ± 0.00); the value to its
    place."""
    from poroslide.pipeline.figures.tables import with_se

    assert with_se(x, se, signed=signed) == text


def test_value_with_se_keeps_two_digits_of_any_se():
    """Two significant digits of the SE, unless the value would then show more than `MAX_DIGITS`:
    the value then has exactly `MAX_DIGITS`, the SE that decimal place (or '<' one unit of it)."""
    from poroslide.pipeline.figures.tables import MAX_DIGITS, with_se

    rng = np.random.default_rng(3)
    for x, se in zip(rng.normal(0, 1, 200), 10.0 ** rng.uniform(-9, 0, 200), strict=True):
        value, text = with_se(x, se).strip("()").split(" × ")[0].split(" ± ")
        value_digits = value.lstrip("−+").replace(".", "").lstrip("0")
        digits = text.lstrip("<").replace(".", "").lstrip("0")
        assert len(value_digits) <= MAX_DIGITS
        if len(value_digits) < MAX_DIGITS or (len(digits) == 2 and not text.startswith("<")):
            assert len(digits) == 2 and float(text) == pytest.approx(se, rel=0.05 + 1e-12)  # half a unit
        else:  # the SE to the value's last decimal place, never shown as zero
            place = 10.0 ** -(len(value.split(".")[1]) if "." in value else 0)
            assert (text.startswith("<") and se < 0.5 * place) or abs(float(text) - se) <= 0.5 * place


def test_words_join_like_a_sentence():
    from poroslide.pipeline.figures.tables import join_words

    assert [join_words(x) for x in ([], ["a"], ["a", "b"], ["a", "b", "c"])] == ["", "a", "a and b",
                                                                                 "a, b and c"]
