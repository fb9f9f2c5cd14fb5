"""Shared fixtures: the paper's set-up and material (SI units), from `poroslide.paper`."""

import pytest

from poroslide import paper as _paper


@pytest.fixture
def paper():
    return dict(_paper.MATERIAL)
