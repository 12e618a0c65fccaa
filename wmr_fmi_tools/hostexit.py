"""A C host's exit with our FMUs loaded: balance what a scipy C++ static drops too early.

Bundled into every FMU. The cause (found with gdb and valgrind on Ecos 0.7.2's
CLI; read in pythonfmu 0.7.0's ``PyState.hpp`` / ``PySlaveInstance.cpp`` and
scipy's ``_lib/_uarray/_uarray_dispatch.cxx``):

* In a host that is not Python, pythonfmu starts the interpreter itself (on a
  thread of its own) and finalizes it (``Py_Finalize`` on that thread) when
  the destructor of its static ``std::shared_ptr<PyState>`` runs: at the
  host's ``exit()`` (the binary has ``STB_GNU_UNIQUE`` symbols, so ``dlclose``
  never unloads it earlier).
* ``exit()`` runs C++ static destructors in the reverse order of their
  registration, so those of the extension modules the FMU imported (loaded
  after pythonfmu's binary) run *before* the interpreter is finalized.
  scipy's ``_uarray`` (imported with ``scipy.optimize``, ``scipy.signal``,
  ``scipy.fft``) keeps its exception type ``BackendNotImplementedError`` in a
  ``static py_ref``: its destructor drops one reference at ``exit()``, and
  ``Py_Finalize`` drops the same one again (the module's ``m_free``,
  ``globals_free``, resets the same ``py_ref``). The type is freed while the
  module's dict still holds it; the next frees in the garbage collection of
  ``Py_Finalize`` corrupt the heap and the host dies with SIGSEGV (exit status
  139) *after* writing its results (valgrind: "Invalid read ... inside a block
  freed by globals_free"). A Python host finalizes the interpreter before
  ``exit()``, in the right order, so nothing happens there.

The fix (:func:`prepare`, called when an instance is created and when it
terminates): once ``_uarray`` is loaded, register a C exit handler
(``__cxa_atexit``), which therefore runs before ``_uarray``'s static
destructors, and take the one reference that destructor drops (the type lives
on to the end of the process, as every static type does). A Python ``atexit``
callback takes it instead when the interpreter is finalized before ``exit()``,
as in every Python host, and runs the C handler early (``__cxa_finalize`` on
this module's own handle), so it never calls into a finalized interpreter; for the
same reason nothing is registered once Python's exit has begun (a Python host such
as libcosimpy terminates its FMUs while the interpreter is finalized: measured, a
handler registered then ran after ``Py_Finalize`` and crashed the process). Nothing here
exits or touches the host's exit status.
"""

from __future__ import annotations

import atexit
import ctypes
import sys

#: the extension module whose static ``py_ref`` is dropped twice (module docstring)
UARRAY = "scipy._lib._uarray._uarray"

_HANDLER_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
#: this copy's state: the registered handler and everything it needs stays alive here
_state: dict = {"registered": False, "ran": False, "closing": False}


def _closing() -> None:
    """Python ``atexit`` (registered at import, so it runs after every later callback):
    from here on :func:`prepare` registers nothing."""
    _state["closing"] = True


atexit.register(_closing)


def _release(_arg: int | None = None) -> None:
    """One reference more to ``BackendNotImplementedError``, once (the C exit handler, or
    the Python ``atexit`` callback, whichever runs first)."""
    if _state["ran"]:
        return
    _state["ran"] = True
    module = sys.modules.get(UARRAY)
    if module is None:
        return
    try:
        # the reference the static's destructor is about to drop (module docstring)
        ctypes.pythonapi.Py_IncRef(ctypes.py_object(module.BackendNotImplementedError))
    except Exception:  # noqa: BLE001, S110 - an exit handler must not raise
        pass


def _disarm() -> None:
    """Python ``atexit``: the interpreter is being finalized now (a Python host, or
    pythonfmu after the C handler ran), so the C handler must never run later. The
    reference is taken now (in a Python host the static's destructor then drops it at
    ``exit()`` after ``Py_Finalize``, a harmless decrement), and ``__cxa_finalize`` on our
    handle runs the C handler (a no-op by then) and removes it from the C library's list."""
    _release()
    handle = _state.get("handle")
    if handle is not None:
        _state["libc"].__cxa_finalize(ctypes.addressof(handle))


def prepare() -> bool:
    """Register the exit handler once ``_uarray`` is loaded (idempotent); True when
    registered (now or before)."""
    if _state["registered"]:
        return True
    if _state["closing"] or sys.is_finalizing():  # too late for Python's atexit: never
        return False  # register a C handler that nothing would disarm (module docstring)
    if UARRAY not in sys.modules or not sys.platform.startswith("linux"):
        return False
    libc = ctypes.CDLL(None)
    libc.__cxa_atexit.argtypes = [_HANDLER_TYPE, ctypes.c_void_p, ctypes.c_void_p]
    libc.__cxa_atexit.restype = ctypes.c_int
    libc.__cxa_finalize.argtypes = [ctypes.c_void_p]
    libc.__cxa_finalize.restype = None
    handler = _HANDLER_TYPE(_release)
    handle = ctypes.c_char(0)  # a handle of our own (never NULL: NULL would mean "all")
    _state.update(libc=libc, handler=handler, handle=handle)
    if libc.__cxa_atexit(handler, None, ctypes.addressof(handle)) != 0:
        return False
    atexit.register(_disarm)
    _state["registered"] = True
    return True
