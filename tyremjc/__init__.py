"""tyremjc: flexible in-plane tyre models in MuJoCo, checked against the analytical ring."""

import os as _os
from importlib import metadata as _metadata

# Off-screen rendering through EGL unless the user chose a back-end (osmesa, glfw): this must
# happen before mujoco is first imported.
_os.environ.setdefault("MUJOCO_GL", "egl")

from tyremjc.params import TyreParams as TyreParams
from tyremjc.params import from_paper_units as from_paper_units
from tyremjc.params import load_params as load_params
from tyremjc.reference import ring_modes as ring_modes

try:
    __version__ = _metadata.version("tyremjc")
except _metadata.PackageNotFoundError:  # running from a source tree
    __version__ = "0.0.0+unknown"
