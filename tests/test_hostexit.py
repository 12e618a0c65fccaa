"""``wmr_fmi_tools.hostexit`` in a Python host (a C host: test_host_ecos_clean_env.py).

A fresh interpreter imports scipy.optimize (which loads scipy's ``_uarray``),
registers the exit handler and exits normally. Checked: the handler registers
only once ``_uarray`` is loaded, takes its reference exactly once (at Python's
``atexit``, while the interpreter is whole: the reference count of
``BackendNotImplementedError`` is one higher then), the C handler is consumed
before ``Py_Finalize`` (it never runs into a finalized interpreter), and the
process exits with its own status (3 here, from ``sys.exit``); and nothing is
registered once Python's exit has begun.
"""

from __future__ import annotations

import subprocess
import sys

CHILD = r"""
import atexit, sys
from wmr_fmi_tools import hostexit
first = hostexit.prepare()          # _uarray not loaded yet: nothing to do
import scipy.optimize               # loads scipy._lib._uarray._uarray
exc = sys.modules[hostexit.UARRAY].BackendNotImplementedError
before = sys.getrefcount(exc)
def report():                       # registered before prepare: runs after its callback
    print(first, hostexit._state["registered"], hostexit._state["ran"],
          sys.getrefcount(exc) - before, flush=True)
atexit.register(report)
assert hostexit.prepare() and hostexit.prepare()  # idempotent
sys.exit(3)
"""


def test_python_host_takes_the_reference_once_and_keeps_its_status():
    proc = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 3, proc.stderr[-2000:]
    assert proc.stdout.split() == ["False", "True", "True", "1"]


LATE = r"""
import atexit
import scipy.optimize
def late():  # runs after hostexit's own atexit callback: Python's exit has begun
    print("late", hostexit.prepare(), flush=True)
atexit.register(late)
from wmr_fmi_tools import hostexit
"""


def test_nothing_registers_once_python_exits():
    """An FMU terminated while the interpreter is being finalized (libcosimpy frees its
    execution then) must not register a C handler: nothing would disarm it, and it would
    run after ``Py_Finalize`` (measured: SIGSEGV in PyGILState_Ensure, status 139)."""
    proc = subprocess.run([sys.executable, "-c", LATE], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.split() == ["late", "False"]
