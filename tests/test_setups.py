"""End to end on set-ups other than the paper's (tests/setups.py): the quick workflow, built in a
scratch copy with -j2, on fixed set-ups and on two drawn from the current commit, then structural
checks of every figure and page (build finished, no paper literal, data inside the axes, no legend
over data, no debug output, claims that agree with the data, scenes from the data, real-data
products). A failure prints the set-up, its seed and the command that replays it:

    POROSLIDE_SETUP_SEED=1234 python -m pytest -m slow tests/test_setups.py -k drawn
    python -m pytest -m slow 'tests/test_setups.py::test_setup[real-below-minimal]'
"""

import sys
import warnings
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import setups  # noqa: E402

pytestmark = pytest.mark.slow

CASES = [pytest.param(s, id=s.id) for s in setups.FIXED] + \
    [pytest.param(s, id=f"drawn{k}-seed{s.seed}") for k, s in enumerate(setups.drawn_per_commit(2))]


def test_fixed_setups_cover_the_brief():
    fixed = setups.FIXED
    paper_loads = set(setups.PAPER_LOADS_MN)
    assert any(s.mode == "synthetic" and s.regime == "across" and len(s.loads_mN) == 3
               and not set(s.loads_mN) & paper_loads for s in fixed)
    assert any(s.mode == "real" and s.regime == "below" for s in fixed)
    assert any(s.mode == "real" and s.regime == "above" and len(s.loads_mN) == 5 for s in fixed)
    assert any(s.mode == "synthetic" and len(s.loads_mN) == 1 for s in fixed)
    for s in fixed + setups.drawn_per_commit(2):
        lo, hi = s.pe_range()
        sc = s.scales()
        assert s.t_min_s < sc.tau.min() / 10 and sc.tau.max() * 10 < s.t_max_s, s.describe()
        assert (sc.a0 < s.R_m / 10).all() and (sc.a0 > 3 * s.e0_m).all(), s.describe()
        if s.regime == "below":
            assert hi < 1, s.describe()
        if s.regime == "across":
            assert lo <= 0.15 and hi >= 10, s.describe()


def test_draws_are_reproducible(monkeypatch):
    assert setups.draw(1234).describe() == setups.draw(1234).describe()
    assert setups.draw(1234).config() == setups.draw(1234).config()
    monkeypatch.setenv("POROSLIDE_SETUP_SEED", "77,78")
    assert setups.commit_seeds() == [77, 78]
    assert [s.seed for s in setups.drawn_per_commit()] == [77, 78]


@pytest.mark.parametrize("setup", CASES)
def test_setup(setup, tmp_path, request):
    if setup is setups.SMALL_BUILD:  # built once, as conftest's small_build, which other modules read too
        build = request.getfixturevalue("small_build")
        run = setups.Run.of_build(setup, build.path, request.getfixturevalue("small_config"))
    elif setup is setups.REAL_BUILD:  # built once, as conftest's other_run, which other modules read too
        run = setups.Run.load(request.getfixturevalue("real_build"))
    else:
        run = setups.run(setup, tmp_path / setup.id)
    found, unchecked = setups.problems(run)
    for note in unchecked:
        warnings.warn(f"{setup.id}: {note}", stacklevel=1)
    print(f"{setup.describe()}: built and checked in {run.seconds:.0f} s")
    assert not found, setups.report(run, found)


@pytest.mark.parametrize("sentence, flagged", [
    ("the measured ζ decreases monotonically with velocity, whereas the paper's rises", True),
    ("the paper's ζ rises; these data: ζ decreases monotonically with velocity", True),
    ("the model's ζ decreases monotonically with velocity, whereas the paper's ζ falls to about 0.7 and "
     "rises again; the note in the figure says what these data show", False),
    ("the paper's ζ decreases monotonically, whereas here it does not", False),
])
def test_a_zeta_sentence_is_judged_by_the_clause_that_says_it(sentence, flagged):
    """Fig. 5's text speaks of the model, the paper and the data in one sentence: only a clause about
    the data is checked against the data (here one load whose ζ rises beyond the resolution)."""
    from types import SimpleNamespace

    import numpy as np

    d = SimpleNamespace(by_load={30.0: SimpleNamespace(zeta=np.array([1.0, 0.8, 0.9]))},
                        tol={30.0: np.full(3, 0.01)})
    assert bool(setups._claim_zeta(sentence, sentence, d)) is flagged
