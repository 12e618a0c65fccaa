"""Views of a run: files drawn from its recorded columns, registered by the application.

The master knows no robots. An application (``wmr_apps.views``) registers a
:class:`ViewTable`: the name of a scenario table (e.g. ``[animation]``), how to
check it, which recorded columns it needs, and the files that can be drawn
from it (:class:`ViewFile`, each a ``wmr-cosim run --OPTION FILE`` option and a
``run_scenario(views={OPTION: FILE})`` entry). A scenario may carry a table
only when a view of that name is registered; :func:`cosim.scenario.load_scenario`
then checks it with :attr:`ViewTable.check` and keeps the table with it, so a
scenario sent to a worker process carries its views (pickled by reference).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

#: ``write(data, spec, path) -> summary entries``: draw ``path`` from the recorded
#: columns ``data`` (``{"time": ..., "instance.variable": ...}``) and the checked table
Writer = Callable[[Mapping[str, np.ndarray], Mapping[str, Any], Path], dict[str, Any]]


@dataclass(frozen=True)
class ViewFile:
    """One file a view table can draw: ``--OPTION FILE`` (``FILE`` inside the output folder)."""

    option: str
    suffixes: tuple[str, ...]
    write: Writer
    #: the file written when the option is given without one (None: a file is required)
    default: str | None = None
    help: str = ""
    #: the summary key the CLI prints after the run (the writer sets it)
    summary_key: str = ""
    #: called before the run when the file is asked for; raises
    #: :class:`cosim.errors.ScenarioError` when it could not be written (a missing package)
    ready: Callable[[], None] | None = None


@dataclass(frozen=True)
class ViewTable:
    """A scenario table (``[name]``) and the files drawn from it."""

    name: str
    #: ``check(table, where) -> plain dict``; raises :class:`cosim.errors.ScenarioError`
    check: Callable[[Mapping[str, Any], str], dict[str, Any]]
    #: the recorded columns (``instance.variable``) a checked table needs
    columns: Callable[[Mapping[str, Any]], list[str]]
    files: tuple[ViewFile, ...]
    #: what the table says, for the error when a file is asked of a scenario without it
    about: str = ""
    #: exceptions of a writer that become a warning in the summary (the run stays as it was)
    errors: tuple[type[Exception], ...] = ()


@dataclass(frozen=True)
class ScenarioView:
    """A scenario's checked table together with its :class:`ViewTable`."""

    table: ViewTable
    spec: dict[str, Any]


_TABLES: dict[str, ViewTable] = {}


def register(table: ViewTable) -> None:
    """Register ``table`` (again under the same name: replaced). Its options must not
    clash with another table's."""
    taken = {f.option: t.name for t in _TABLES.values() if t.name != table.name
             for f in t.files}
    clash = sorted(f.option for f in table.files if f.option in taken)
    if clash:
        raise ValueError(f"view table [{table.name}]: option(s) {clash} are taken by "
                         f"[{taken[clash[0]]}]")
    _TABLES[table.name] = table


def registered() -> dict[str, ViewTable]:
    """The registered view tables by name."""
    return dict(_TABLES)


def view_files() -> dict[str, tuple[ViewTable, ViewFile]]:
    """Every registered file option -> (its table, the file)."""
    return {f.option: (t, f) for t in _TABLES.values() for f in t.files}
