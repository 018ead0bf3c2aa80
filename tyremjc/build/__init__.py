"""The build layer: configuration, formulations, the MjSpec builder, scene and MJCF I/O.

The names a user needs to build a model::

    from tyremjc.build import TyreModelConfig, build_model

Modules: :mod:`~tyremjc.build.config` (what to build), :mod:`~tyremjc.build.formulation`
(the parsed levers), :mod:`~tyremjc.build.spectrum` (their Bloch spectrum, cap and step),
:mod:`~tyremjc.build.tendons` (element stiffness as tendons), :mod:`~tyremjc.build.tyre`
(the builder), :mod:`~tyremjc.build.formulation_spec` (the formulation's rewrite of the
spec), :mod:`~tyremjc.build.scene` (floor, drum, cleats, road),
:mod:`~tyremjc.build.mjcf_io` (MJCF files, model folders, dm_control).
"""

from tyremjc.build.config import Integrator as Integrator
from tyremjc.build.config import Pretension as Pretension
from tyremjc.build.config import RimMount as RimMount
from tyremjc.build.config import RimParams as RimParams
from tyremjc.build.config import TreadParams as TreadParams
from tyremjc.build.config import TyreModelConfig as TyreModelConfig
from tyremjc.build.formulation import Formulation as Formulation
from tyremjc.build.formulation import parse_formulation as parse_formulation
from tyremjc.build.scene import Cleat as Cleat
from tyremjc.build.scene import Drum as Drum
from tyremjc.build.scene import Floor as Floor
from tyremjc.build.scene import RoadProfile as RoadProfile
from tyremjc.build.scene import Scene as Scene
from tyremjc.build.tyre import build_model as build_model
from tyremjc.build.tyre import build_spec as build_spec
