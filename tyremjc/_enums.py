"""Enums whose members are chosen by name (command line, parameter files)."""

from __future__ import annotations

import enum
from typing import TypeVar

_E = TypeVar("_E", bound="ChoiceEnum")


class ChoiceEnum(enum.Enum):
    """Base of the closed choices of tyremjc (belt, mass, rim, integrator, ...).

    ``parse`` accepts a member or its value (case-insensitive) and raises a ValueError that
    names the choice and lists the valid values.
    """

    @classmethod
    def label(cls) -> str:
        """The parameter name in error messages (the class name in lower case)."""
        return cls.__name__.lower()

    @classmethod
    def parse(cls: type[_E], value: _E | str) -> _E:
        """Returns the member for a member or its value.

        Raises:
            ValueError: For an unknown value, naming the valid ones.
        """
        if isinstance(value, cls):
            return value
        try:
            return cls(str(value).lower())
        except ValueError:
            raise ValueError(
                f"{cls.label()} must be one of {[m.value for m in cls]}, got {value!r}."
            ) from None
