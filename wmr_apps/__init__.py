"""The applications of wmr-fmi: what a user runs on the physics, the FMUs and the master.

- :mod:`wmr_apps.cases` (``wmr-cases``): the monolithic reference cases, their
  CLI, the studies and the sweep wiring (on :mod:`wmr_sweep`);
- :mod:`wmr_apps.systems` (``build_fmus.py`` writes ``build/systems/*.ssp``): the
  robots as SSP systems of our FMUs;
- :mod:`wmr_apps.cosim_cli` (``wmr-cosim``): the master's CLI with the robot views
  registered (:mod:`wmr_apps.views`: ``--animate``, ``--rerun``);
- :mod:`wmr_apps.animation`, :mod:`wmr_apps.rerun_log`: a robot's motion drawn as a
  GIF / MP4 (matplotlib) or a Rerun recording.

The layers below know nothing of this package: :mod:`wmr_models` (physics),
:mod:`wmr_fmi_tools` (the FMU toolchain), :mod:`cosim` (the master),
:mod:`wmr_sweep` (the sweep engine); see ``docs/architecture.md``.
"""
