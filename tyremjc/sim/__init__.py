"""The simulation layer: stepping, the contact rig, inflation, drops, statics and sweeps.

Modules: :mod:`~tyremjc.sim.stepping` (the checked step loop), :mod:`~tyremjc.sim.rig`
(the contact rig shared by drops, statics and what rolls), :mod:`~tyremjc.sim.inflation`,
:mod:`~tyremjc.sim.drop`, :mod:`~tyremjc.sim.statics`, :mod:`~tyremjc.sim.sweep`.
"""
