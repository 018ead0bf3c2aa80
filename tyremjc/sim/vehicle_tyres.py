"""Flexible 3-D tyres on the wheels of one host model: the car's set (:mod:`tyremjc.sim.flex_tyre`).

:class:`FlexibleTyres` has the interface of :class:`tyremjc.sim.point_tyre.PointTyres`
(``ids``, ``fx``, ``fy``, ``fz``, ``alpha``, the power arrays, ``step``), so that the car
(:mod:`tyremjc.sim.vehicle`) runs on either. Each wheel's tyre is its own MuJoCo model,
advanced over each host step after ``mj_step1`` and before ``mj_step2``; with
``workers`` > 1 the tyres of one host step run in threads (MuJoCo's step and the tread's
compiled kernel release Python's lock; the Python between them does not:
``scripts/bench_car.py`` measures whether it pays).
"""

from __future__ import annotations

import concurrent.futures
import math
from collections.abc import Sequence

import mujoco
import numpy as np

from tyremjc.model.config import TyreModelConfig
from tyremjc.params import TyreParams
from tyremjc.sim.cornering import CorneringOptions
from tyremjc.sim.cornering import corner
from tyremjc.sim.flex_tyre import FlexibleTyre
from tyremjc.sim.flex_tyre import HubMotion
from tyremjc.sim.flex_tyre import attach
from tyremjc.sim.flex_tyre import default_tyre
from tyremjc.sim.rolling import RollOptions

__all__ = ["FlexibleTyres"]


class FlexibleTyres:
    """Flexible 3-D tyres on wheel bodies of one host model.

    Args:
        model: The host model.
        wheels: Wheel body names (spin axis the body's y, centre of mass at its origin).
        params: Tyre parameters, one for all or one per wheel.
        tyre: The tyre model (default: the cornering rig's, :func:`default_tyre`).
        built: Tyres already built, one per wheel (then ``params`` and ``tyre`` are not
            used); each is set to the host's step.
        workers: Threads the tyres run in each host step (1: in turn).

    Attributes:
        tyres: The :class:`FlexibleTyre` of each wheel.
        fx, fy, fz, alpha, speed: The last step's ISO road forces [N], slip angle [rad] and
            forward speed [m/s], per wheel.
        power_in: Power the tyre takes from the host (minus the wrench's power on the
            wheel) [W]; power_slide: the tread's dissipation [W]; power_carcass: the
            carcass dampers' [W]; power_storage, power_vertical_damping: zeros (the
            point tyre's terms; in steady running power_in is power_slide +
            power_carcass, ``tests/sim/test_flex_tyre.py``).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        wheels: Sequence[str],
        params: TyreParams | Sequence[TyreParams] | None = None,
        *,
        tyre: TyreModelConfig | None = None,
        built: Sequence[FlexibleTyre] | None = None,
        workers: int = 1,
    ) -> None:
        """Builds one tyre model per wheel (see the class docstring)."""
        if params is None or isinstance(params, TyreParams):
            params = [params] * len(wheels)
        if built is not None and len(built) != len(wheels):
            raise ValueError(f"built must have one tyre per wheel ({len(wheels)}).")
        if len(params) != len(wheels):
            raise ValueError(f"params must have one entry per wheel ({len(wheels)}).")
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ValueError(f"workers must be an integer >= 1, got {workers!r}.")
        self.ids: list[int] = []
        self.tyres: list[FlexibleTyre] = []
        for k, (name, p) in enumerate(zip(wheels, params, strict=True)):
            body, flexible = attach(
                model, name, p, tyre=tyre, built=None if built is None else built[k]
            )
            self.ids.append(body)
            self.tyres.append(flexible)
        n = len(wheels)
        keys = ("fx", "fy", "fz", "alpha", "speed", "power_in", "power_slide", "power_carcass")
        for key in keys:
            setattr(self, key, np.zeros(n))
        self.power_storage = np.zeros(n)
        self.power_vertical_damping = np.zeros(n)
        self.workers = workers
        self._pool = (
            concurrent.futures.ThreadPoolExecutor(max_workers=workers) if workers > 1 else None
        )

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Advances every tyre over the host step; sets the wheels' ``xfrc_applied``.

        The host's kinematics must be current (after ``mj_step1``, as :meth:`step` does).
        """
        hubs = [HubMotion.of_body(model, data, body) for body in self.ids]
        dt = float(model.opt.timestep)
        if self._pool is None:
            wrenches = [t.advance(h, dt) for t, h in zip(self.tyres, hubs, strict=True)]
        else:
            pairs = zip(self.tyres, hubs, strict=True)
            wrenches = list(self._pool.map(lambda th: th[0].advance(th[1], dt), pairs))
        for i, (body, hub, wrench) in enumerate(zip(self.ids, hubs, wrenches, strict=True)):
            data.xfrc_applied[body] = wrench
            iso = self.tyres[i].iso
            self.fx[i], self.fy[i], self.fz[i] = iso["fx"], iso["fy"], iso["fz"]
            self.alpha[i] = iso["alpha"]
            self.speed[i] = float(hub.velocity @ hub.heading)
            power = wrench[:3] @ hub.velocity + wrench[3:] @ hub.angular_velocity
            self.power_in[i] = -float(power)
            self.power_slide[i] = iso["dissipation"]
            self.power_carcass[i] = iso["carcass_dissipation"]

    def step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """One host step: ``mj_step1``, the tyres, ``mj_step2``."""
        mujoco.mj_step1(model, data)
        self.apply(model, data)
        mujoco.mj_step2(model, data)

    def close(self) -> None:
        """Stops the worker threads."""
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


def cornering_stiffness(
    params: TyreParams | None,
    tyre: TyreModelConfig | None,
    load: float,
    speed: float,
    *,
    slip_angle_deg: float = 0.25,
) -> float:
    """One flexible tyre's cornering stiffness on the cornering rig [N/rad], at small alpha.

    -Fy / alpha at ``slip_angle_deg`` (Fy is odd in alpha at zero camber to 1e-13 of its
    peak, docs/cornering.md, so one side suffices); 0.25 deg keeps the brush's
    saturation below 2 % at a car's loads. A 0.5 s run, the last 0.2 s averaged.
    """
    roll = RollOptions(
        tyre=default_tyre() if tyre is None else tyre, speed=speed, load=load, duration=0.5,
        window=0.2,
    )  # fmt: skip
    alpha = math.radians(slip_angle_deg)
    result = corner(params, CorneringOptions(roll=roll, slip_angle=alpha))
    return -result.mean("fy") / alpha
