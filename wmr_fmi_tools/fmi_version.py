"""The FMI version of this copy of the FMU runtime (standard library only).

2 in the source tree; the builder writes 3 into the copy it bundles into an FMI
3.0 FMU (:mod:`wmr_fmi_tools.fmi`). Read by :mod:`wmr_fmi_tools.fmi` (the
pythonfmu binding) and :mod:`wmr_fmi_tools.requirements` (which pythonfmu the
host must import), before numpy or pythonfmu is imported.
"""

#: the FMI version of this copy of the runtime (the builder rewrites this line)
FMI_VERSION = 2
