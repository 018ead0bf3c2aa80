"""Exceptions of tyremjc (few, and subclasses of built-ins)."""

from __future__ import annotations

__all__ = ["EquilibriumNotReachedError", "SimulationDivergedError"]


class SimulationDivergedError(RuntimeError):
    """A MuJoCo simulation produced non-finite values or MuJoCo warnings.

    The message names the simulation time, the warnings, and what to try (a smaller
    timestep, more damping, a stiffer or softer contact).
    """


class EquilibriumNotReachedError(RuntimeError):
    """A settling simulation (inflation, static load) did not reach its tolerance in time."""
