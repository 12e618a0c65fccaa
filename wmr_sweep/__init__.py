"""Sweep engine: grid, list and Monte Carlo designs over any parameters, run serially,
on a local process pool or on Dask distributed, into one results table.

Generic: it knows neither FMI nor robots (``cosim`` and ``wmr_apps.cases`` call
it with their own model functions). ``dask`` is imported only when the Dask
executor is used; ``pyarrow`` only to write Parquet (CSV otherwise).
"""

from .design import DesignError, Run, from_spec, grid, listed, monte_carlo, tied_list
from .engine import SweepError, SweepResult, run_sweep
from .executors import DaskExecutor, ProcessExecutor, SerialExecutor
from .table import read_table
from .task import RunTimeout, execute_run

__all__ = [
    "DaskExecutor", "DesignError", "ProcessExecutor", "Run", "RunTimeout", "SerialExecutor",
    "SweepError", "SweepResult", "execute_run", "from_spec", "grid", "listed", "monte_carlo",
    "read_table", "run_sweep", "tied_list",
]
