"""``wmr-cosim``: the master's CLI (:mod:`cosim.cli`) with the robot views registered.

The master knows no robots; this entry registers :mod:`wmr_apps.views`
(``--animate``, ``--rerun`` and the scenarios' ``[animation]`` table) and
:mod:`wmr_apps.checks` (``terrain`` files read before the run) and then
runs :func:`cosim.cli.main` / :func:`cosim.cli.console_main` unchanged.
"""

from __future__ import annotations

from cosim import cli
from wmr_apps.checks import register_checks
from wmr_apps.views import register_views


def main(argv: list[str] | None = None) -> int:
    """:func:`cosim.cli.main` with the robot views and checks registered."""
    register_views()
    register_checks()
    return cli.main(argv)


def console_main() -> None:
    """Entry point of the ``wmr-cosim`` console script (:func:`cosim.cli.console_main`)."""
    register_views()
    register_checks()
    cli.console_main()


if __name__ == "__main__":
    console_main()
