"""The ``DefaultExperiment`` (start, stop, step) each FMU writes into its model description.

An FMU's default experiment is that of the reference system it is part of, so
that a tool which runs an FMU or one of our systems without being told a step
(FMPy's ``simulate_fmu`` falls back to stop/100, the container tools report
None) uses the step at which the system is right:

- :data:`OMNI3_FLAT`: ``wmr_apps/systems/omni3_flat.py`` (one revolution of the
  reference circle, 16.755 s, at h = 0.25 ms, the step at which the
  slip-traction coupling does not chatter). Written by the omni robot's
  FMUs: Trajectory, the controllers (also the LTI controllers), OmniPlatform,
  WheelTraction, TerrainContact and StabilityMonitor (which the wmr3 system
  uses too; it has no state, and the smaller step is safe in both).
- :data:`WMR3_NOSLIP`: ``wmr_apps/systems/wmr3_noslip.py`` (10 s at h = 0.05 s).
  Written by TorqueProfile and WMR3NoSlip.
- :data:`WMR3_COMPLIANT`: ``wmr_apps/systems/wmr3_compliant.py`` (1 s at h = 0.01 s;
  WMR3Platform integrates the linearised contact and traction inside its step).
  Written by TorusContact and WMR3Platform, which are in no other system; the
  compliant system's WheelTraction, TorqueProfile and StabilityMonitor keep
  their own systems' defaults (our master and the systems state the step).

WMR3Kinematics is in no reference system and writes none. Our master takes
the smallest FMU default step only when a system states no step
(``cosim.run``); every system and scenario of the project states its own.
``tests/test_fmu_default_experiment.py`` keeps these equal to the systems'.
"""

from __future__ import annotations

from .fmi import DefaultExperiment

#: wmr_apps/systems/omni3_flat.py: CIRCLE_STOP_TIME, DEFAULT_STEP
OMNI3_FLAT = DefaultExperiment(start_time=0.0, stop_time=16.755, step_size=2.5e-4)
#: wmr_apps/systems/wmr3_noslip.py: STOP_TIME, DEFAULT_STEP
WMR3_NOSLIP = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=0.05)
#: wmr_apps/systems/wmr3_compliant.py: STOP_TIME, DEFAULT_STEP
WMR3_COMPLIANT = DefaultExperiment(start_time=0.0, stop_time=1.0, step_size=0.01)
