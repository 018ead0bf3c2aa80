"""Shared fixtures: keep them small; each test file builds what only it needs."""

from __future__ import annotations

import pytest
from hypothesis import settings

from tyremjc.params import TyreParams

# Property tests run the same examples every time: CI must not depend on luck.
settings.register_profile("deterministic", derandomize=True, deadline=None)
settings.load_profile("deterministic")


@pytest.fixture
def params() -> TyreParams:
    """Table 1 of the paper, in SI."""
    return TyreParams()
