"""Shared fixtures: the paper's parameters (SI units)."""

import numpy as np
import pytest

PAPER = dict(R=25.9e-3, e0=3.1e-6, E_tilde=43e6, kappa=5.5e-18)
LOADS = np.array([0.05, 0.2, 0.6])


@pytest.fixture
def paper():
    return dict(PAPER)
