"""The visual layer: off-screen rendering, videos, simulation videos and plots.

Modules: :mod:`~tyremjc.viz.render` (the tyre renderer and mode animations),
:mod:`~tyremjc.viz.video` (MP4/GIF/PNG writing), :mod:`~tyremjc.viz.sim_videos`
(inflation and drop videos), :mod:`~tyremjc.viz.plotting` (matplotlib figures).
"""
