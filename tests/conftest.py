"""Shared fixtures: keep them small; each test file builds what only it needs."""

from __future__ import annotations

import pytest

from tyremjc.params import TyreParams


@pytest.fixture
def params() -> TyreParams:
    """Table 1 of the paper, in SI."""
    return TyreParams()
