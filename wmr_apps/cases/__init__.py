"""The monolithic reference cases run by ``wmr-cases`` (:mod:`wmr_apps.cases.cli`).

Importing the package imports every topic module, each of which registers its
cases in :mod:`wmr_apps.cases.registry` (:func:`register`); a new topic module
imports ``register`` from the registry (not from this package: that would be an
import cycle) and is added to the import below. The registry's API is
re-exported here: :func:`all_cases`, :func:`get_case`, :func:`coerce_params`.
"""

from wmr_apps.cases import omni_cases, studies, torus_cases, wmr3_cases
from wmr_apps.cases.registry import Case, CaseFn, all_cases, coerce_params, get_case, register

#: the topic modules whose cases are registered (imported above)
TOPICS = (omni_cases, torus_cases, wmr3_cases, studies)

__all__ = ["TOPICS", "Case", "CaseFn", "all_cases", "coerce_params", "get_case", "register"]
