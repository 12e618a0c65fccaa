"""The FMU toolchain of wmr-fmi: everything between a wrapper script and a checked FMU.

Importing the package first checks the host's Python packages every FMU
imports (:mod:`wmr_fmi_tools.requirements`: numpy, scipy and the pythonfmu of
this copy's FMI version): a wrapper's first ``from wmr_fmi_tools... import``
runs this check, so a missing package fails the instantiation with a message
naming it and the fix before anything imports it.

Modules bundled into FMUs (with the ``wmr_models`` modules a wrapper imports,
under ``resources/_wmr_<tag>/``: :mod:`wmr_fmi_tools.bundle`):

- :mod:`wmr_fmi_tools.slave`: :class:`~wmr_fmi_tools.slave.WmrSlave`, the
  pythonfmu base of every wrapper (declarative variables, cached feedthrough,
  full state, errors; numpy, pythonfmu and the standard library);
- :mod:`wmr_fmi_tools.modeldesc`: the modelDescription.xml patch pythonfmu
  needs (units, ``UnitDefinitions``, ``ModelStructure``) and its normal form;
- :mod:`wmr_fmi_tools.faces`: face tables (a face declared once, e.g. the
  controller face) and the shared declaration helpers; it reads the library's
  records (imports :mod:`wmr_models`: the robot, the terrain, the wheels);
- :mod:`wmr_fmi_tools.experiments`, :mod:`wmr_fmi_tools.fmi`,
  :mod:`wmr_fmi_tools.fmi_version`, :mod:`wmr_fmi_tools.requirements`: the
  default experiments, the pythonfmu binding of the FMI version, the check above;
- :mod:`wmr_fmi_tools.hostexit`: what a C host's ``exit()`` needs (scipy's statics).

Host-side modules (never bundled):

- :mod:`wmr_fmi_tools.builder`: the fresh-process builder and the checks
  (``build_fmus.py`` and the cosim test fixtures use it); :mod:`wmr_fmi_tools.bundle`:
  the project code an FMU carries, under a package name of its build's own;
- :mod:`wmr_fmi_tools.container`: a system as one FMU (fmu-manipulation-toolbox);
- :mod:`wmr_fmi_tools.host`: name-based FMU instances (on the master's FMU host
  :mod:`cosim.host`), reference scenarios and CSV files, build-if-stale;
- :mod:`wmr_fmi_tools.references` (``python -m wmr_fmi_tools.references``):
  the library references ``fmus/<Name>/reference.csv``;
- :mod:`wmr_fmi_tools.docs` (``python -m wmr_fmi_tools.docs``): the variable
  tables of ``fmus/<Name>/README.md``; :mod:`wmr_fmi_tools.env`: what a
  non-Python host needs; :mod:`wmr_fmi_tools.lti`: LTI controller FMUs.

A wrapper imports the toolchain directly, e.g.
``from wmr_fmi_tools.slave import WmrSlave`` and
``from wmr_fmi_tools.faces import declare_face``.
"""

from .requirements import BASE, require

require(BASE, "wmr-fmi FMU")
