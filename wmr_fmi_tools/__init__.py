"""The FMU toolchain of wmr-fmi: everything between a wrapper script and a checked FMU.

Modules (the first three are bundled into every FMU under ``resources/``
and import only numpy, pythonfmu and the standard library):

- :mod:`wmr_fmi_tools.slave`: :class:`WmrSlave`, the pythonfmu base of every
  wrapper (declarative variables, cached feedthrough, full state, errors);
- :mod:`wmr_fmi_tools.modeldesc`: the modelDescription.xml patch pythonfmu
  needs (units, ``UnitDefinitions``, ``ModelStructure``) and its normal form;
- :mod:`wmr_fmi_tools.faces`: face tables (a face declared once, e.g. the
  controller face) and the shared declaration helpers;
- :mod:`wmr_fmi_tools.builder`: the fresh-process builder and the checks
  (``build_fmus.py`` and the cosim test fixtures use it);
- :mod:`wmr_fmi_tools.host`: name-based FMU instances (on the master's FMU host
  :mod:`cosim.host`), reference scenarios and CSV files, build-if-stale;
- :mod:`wmr_fmi_tools.references` (``python -m wmr_fmi_tools.references``):
  the library references ``fmus/<Name>/reference.csv``;
- :mod:`wmr_fmi_tools.docs` (``python -m wmr_fmi_tools.docs``): the variable
  tables of ``fmus/<Name>/README.md``.

Wrappers keep importing ``from wmr_fmu_base import WmrSlave``: ``wmr_fmu_base``
is a top-level module of the project (and of every FMU's resources) that
re-exports :mod:`wmr_fmi_tools.slave` and :mod:`wmr_fmi_tools.faces`.
"""
