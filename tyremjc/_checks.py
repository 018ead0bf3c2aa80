"""Validation helpers for option dataclasses: each error names the field and its range."""

from __future__ import annotations

import math

__all__ = ["check_non_negative", "check_positive", "check_real"]


def check_real(name: str, value: object) -> float:
    """``value`` as a finite float; TypeError/ValueError naming ``name`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"{name} must be a real number, got {value!r}.")
    try:
        value = float(value)
    except OverflowError:
        raise ValueError(f"{name} must be finite, got an integer too large for a float.") from None
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}.")
    return value


def check_positive(name: str, value: object) -> float:
    """``value`` as a float in (0, inf); an error naming ``name`` and the range otherwise."""
    value = check_real(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be in (0, inf), got {value!r}.")
    return value


def check_non_negative(name: str, value: object) -> float:
    """``value`` as a float in [0, inf); an error naming ``name`` and the range otherwise."""
    value = check_real(name, value)
    if value < 0:
        raise ValueError(f"{name} must be in [0, inf), got {value!r}.")
    return value
