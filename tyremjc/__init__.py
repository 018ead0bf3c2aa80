"""tyremjc: flexible in-plane tyre models in MuJoCo, checked against the analytical ring.

The package is layered (``docs/architecture.md``): :mod:`tyremjc.theory` (ring, elements,
FE, no mujoco), :mod:`tyremjc.model` (configuration and the MuJoCo model),
:mod:`tyremjc.analysis` (modes from MuJoCo's linearisation), :mod:`tyremjc.sim`
(simulations), :mod:`tyremjc.viz` (renders and plots), :mod:`tyremjc.commands` (the CLI).
The most used names are importable from here; the layers load on first use.
"""

import importlib as _importlib
import os as _os
import platform as _platform
from importlib import metadata as _metadata

# Off-screen rendering through EGL unless the user chose a back-end (osmesa, glfw): this must
# happen before mujoco is first imported.
_os.environ.setdefault("MUJOCO_GL", "egl")

from tyremjc import _deprecated
from tyremjc.params import TyreParams as TyreParams
from tyremjc.params import from_paper_units as from_paper_units
from tyremjc.params import load_params as load_params
from tyremjc.theory.ring import ring_modes as ring_modes

# mujoco refuses to import at all under a MUJOCO_GL it does not know, which would break every
# command, even those that never render. Such a value switches rendering off instead (and
# is remembered: tyremjc.viz.renderer.check_gl names it in its one-line error).
_GL_VALID = {"", "enable", "enabled", "on", "true", "1", "glfw"}
_GL_VALID |= {"disable", "disabled", "off", "false", "0"}
_GL_VALID |= {"Linux": {"glx", "egl", "osmesa"}, "Windows": {"wgl"}, "Darwin": {"cgl"}}.get(
    _platform.system(), set()
)
INVALID_MUJOCO_GL = None
if _os.environ["MUJOCO_GL"].lower().strip() not in _GL_VALID:
    INVALID_MUJOCO_GL = _os.environ["MUJOCO_GL"]
    _os.environ["MUJOCO_GL"] = "disable"

try:
    __version__ = _metadata.version("tyremjc")
except _metadata.PackageNotFoundError:  # running from a source tree
    __version__ = "0.0.0+unknown"

# Names loaded on first use (so that ``import tyremjc`` does not import mujoco).
_LAZY_NAMES = {
    "TyreModelConfig": "tyremjc.model.config",
    "Scene": "tyremjc.model.scene",
    "build_model": "tyremjc.model.tyre",
    "build_spec": "tyremjc.model.tyre",
    "modal_analysis": "tyremjc.analysis.modal",
    "DropOptions": "tyremjc.sim.drop",
    "drop_test": "tyremjc.sim.drop",
    "attach": "tyremjc.sim.flex_tyre",
    "FlexibleTyre": "tyremjc.sim.flex_tyre",
    "HubMotion": "tyremjc.sim.flex_tyre",
    "FlexibleTyres": "tyremjc.sim.vehicle_tyres",
}
# The modules of the flat layout before 0.2, by their old names (``from tyremjc import modal``).
_MOVED_MODULES = {
    "reference": "tyremjc.theory.ring",
    "elements": "tyremjc.theory.elements",
    "fe": "tyremjc.theory.fe",
    "modeid": "tyremjc.theory.modeid",
    "sidewall": "tyremjc.theory.sidewall",
    "mjcf_io": "tyremjc.model.mjcf_io",
    "modal": "tyremjc.analysis.modal",
    "colored_fd": "tyremjc.analysis.colored_fd",
    "stepping": "tyremjc.sim.stepping",
    "inflation": "tyremjc.sim.inflation",
    "drop": "tyremjc.sim.drop",
    "statics": "tyremjc.sim.statics",
    "sweep": "tyremjc.sim.sweep",
    "render": "tyremjc.viz.render",
    "video": "tyremjc.viz.video",
    "plotting": "tyremjc.viz.plotting",
}


_deprecated.install()  # ``tyremjc.build`` (0.2) resolves to ``tyremjc.model``, with a warning


def __getattr__(name: str) -> object:
    if name == "build":
        _deprecated.warn_renamed("tyremjc.build", "tyremjc.model")
        return _importlib.import_module("tyremjc.model")
    if name in _LAZY_NAMES:
        return getattr(_importlib.import_module(_LAZY_NAMES[name]), name)
    if name in _MOVED_MODULES:
        return _importlib.import_module(_MOVED_MODULES[name])
    raise AttributeError(f"module 'tyremjc' has no attribute {name!r}")
