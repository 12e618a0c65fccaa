"""Session-wide pytest settings.

Hypothesis profiles
-------------------
``ci`` (the default): derandomized (the same examples on every run and every
machine, so a red CI run reproduces locally), no deadline (a 2-core machine under
``-n 2`` is slow and noisy: the default 200 ms deadline flakes), no example
database. ``dev``: random examples, no deadline, for exploring locally:
``HYPOTHESIS_PROFILE=dev pytest ...``.

FMUs
----
Tests marked ``fmu`` need the robot FMUs in ``build/fmus``. When any is collected,
each pytest process (xdist workers included) calls ``wmr_fmi_tools.host.ensure_built``
once before the first test: missing or stale FMUs (older than a source in
``fmus/``, ``wmr_models/``, ``wmr_fmi_tools/`` or ``build_fmus.py``) are rebuilt
under the build lock, or the session stops with a message saying what to run; a
test never skips silently because FMUs are missing. The process then holds the
build lock shared until it exits, so no other process rebuilds the FMUs while it
may load them. Tests marked ``systems`` need ``build/systems/*.ssp`` as well:
``tests/built_systems.py`` builds them the same way (or stops the session naming
``make fmus``).

Exit
----
pythonfmu FMUs embed the running interpreter; their shared libraries stay
loaded for the life of the process (unloading them corrupts the heap, see
cosim/master.py). Tearing the interpreter down under them occasionally aborts
with "corrupted double-linked list" *after* every test has passed and the
summary is printed, which turns a green run into exit status 134. In the main
pytest process we therefore leave with ``os._exit`` once pytest has finished
(results, summary and exit status are final by then). pytest-xdist workers are
left alone: their results are already sent, and xdist ignores how they exit.
"""

from __future__ import annotations

import os
import sys

import pytest
from hypothesis import settings

# The project's wmr_models first, in every pytest process: a pythonfmu FMU imports the
# wmr_models bundled in its resources (a temporary folder, deleted when the instance is
# freed) unless one is already loaded, and a test that loaded an FMU before anything
# imported wmr_models left later imports in that process pointing at a deleted folder.
import wmr_models  # noqa: E402, F401
from wmr_apps.views import register_views  # noqa: E402

# The tests run the master as `wmr-cosim` does: with the robot views registered (the
# scenarios' [animation] table, --animate, --rerun; wmr_apps.cosim_cli).
register_views()

settings.register_profile("ci", derandomize=True, deadline=None, database=None,
                          print_blob=True)
settings.register_profile("dev", deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

_EXIT_STATUS: list[int] = []


def pytest_collection_finish(session: pytest.Session) -> None:
    if any(item.get_closest_marker("fmu") for item in session.items):
        from wmr_fmi_tools.host import ensure_built

        try:
            ensure_built()
        except RuntimeError as exc:
            raise pytest.UsageError(f"FMUs needed by tests marked 'fmu': {exc}") from exc
    if any(item.get_closest_marker("systems") for item in session.items):
        from built_systems import ensure_systems

        try:
            ensure_systems()
        except RuntimeError as exc:
            raise pytest.UsageError(f"build/systems needed by tests marked 'systems': "
                                    f"{exc}") from exc


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    _EXIT_STATUS.append(int(exitstatus))


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config: pytest.Config) -> None:
    if hasattr(config, "workerinput") or not _EXIT_STATUS:
        return
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(_EXIT_STATUS[-1])


@pytest.fixture()
def box(tmp_path, monkeypatch):
    """The bad-input tests' sandbox (tests/badinput_fixtures/harness.py: make_box)."""
    from badinput_fixtures.harness import make_box

    return make_box(tmp_path, monkeypatch)
