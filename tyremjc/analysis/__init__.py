"""The analysis layer: modes of compiled MuJoCo models from MuJoCo's own linearisation.

Modules: :mod:`~tyremjc.analysis.modal` (``mjd_transitionFD``/``mjd_inverseFD`` and the
modal solvers), :mod:`~tyremjc.analysis.colored_fd` (coloured finite differences),
:mod:`~tyremjc.analysis.formulation_modes` (the constrained modes of a formulation model).
"""
