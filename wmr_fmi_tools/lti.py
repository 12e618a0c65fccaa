"""Turn a python-control LTI system into a controller FMU with the controller face.

Python::

    import control
    from wmr_fmi_tools.lti import build_lti_controller
    fmu = build_lti_controller(my_sys, "MyController", "build/fmus")

Command line (repository root)::

    python build_fmus.py lti --model my_controller.py:sys --name MyController

``my_sys`` is a ``control.StateSpace`` or ``control.TransferFunction``,
continuous (``dt = 0``) or discrete (``dt > 0``), whose inputs are the
controller face's fifteen inputs (``x_ref ... psi_ddot_ref, x ... psi_dot``)
and whose outputs are ``tau[1]``, ``tau[2]``, ``tau[3]``: by name (a subset of
the inputs is fine, e.g. only the pose errors' signals) or, without matching
names, by position in that order. See README.md in this folder.
"""

from __future__ import annotations

import json
import runpy
import tempfile
from pathlib import Path
from typing import Any

from wmr_models.lti import LtiModel, from_control, on_face

from .builder import build_fmu
from .faces import CONTROLLER_INPUTS

ROOT = Path(__file__).resolve().parents[1]
#: the wrapper source the generated FMU is made from, and its README
HERE = ROOT / "fmus" / "lti_controller"
TEMPLATE = HERE / "lti_controller_template.py"
FACE_OUTPUTS = ("tau[1]", "tau[2]", "tau[3]")


def _snake(name: str) -> str:
    out = "".join("_" + c.lower() if c.isupper() else c for c in name).lstrip("_")
    return out.replace("__", "_")


def load_system(spec: str) -> Any:
    """The object named by ``FILE.py:ATTR`` (called if it is a function without arguments)."""
    if ":" not in spec:
        raise ValueError(f"--model {spec!r}: expected FILE.py:ATTR")
    path, attr = spec.rsplit(":", 1)
    p = Path(path).resolve()
    if not p.exists():
        raise FileNotFoundError(f"--model {spec!r}: no file {p}")
    namespace = runpy.run_path(str(p), run_name=f"_wmr_lti_model_{p.stem}")
    if attr not in namespace:
        raise AttributeError(f"--model {spec!r}: {p.name} has no attribute {attr!r}")
    obj = namespace[attr]
    return obj() if callable(obj) and not hasattr(obj, "A") and not hasattr(obj, "num") else obj


def build_lti_controller(
    system: Any,
    name: str,
    dest: str | Path = ROOT / "build" / "fmus",
    tau_max: float = 1.0e6,
    description: str | None = None,
) -> Path:
    """Build ``dest/<name>.fmu``, a controller FMU that steps ``system`` (see module docstring).

    Parameters
    ----------
    system:
        ``control.StateSpace`` / ``control.TransferFunction`` (or a
        :class:`wmr_models.lti.LtiModel`), continuous or discrete.
    name:
        FMU and model name, a Python identifier (e.g. ``"MyController"``).
    tau_max:
        Default of the FMU's ``tau_max`` saturation parameter [N.m].

    Returns
    -------
    Path
        The path of the FMU.

    Raises
    ------
    wmr_models.errors.ParameterError
        If the system does not fit the face.
    ValueError
        For a bad name.
    """
    if not name.isidentifier() or not name[0].isupper():
        raise ValueError(f"name {name!r}: use a Python identifier starting with a capital letter")
    model = system if isinstance(system, LtiModel) else from_control(system)
    model = on_face(model, CONTROLLER_INPUTS, FACE_OUTPUTS)
    text = TEMPLATE.read_text(encoding="utf-8")
    kind = f"discrete, dt = {model.dt!r}" if model.is_discrete else "continuous"
    desc = description or (
        f"Linear controller ({kind}, {model.nstates} states) generated from a python-control model"
    )
    text = text.replace("__CLASS__", name).replace("__DESCRIPTION__", desc.replace('"', "'"))
    with tempfile.TemporaryDirectory(prefix=f"wmr_lti_{name}_") as tmp:
        script = Path(tmp) / f"{_snake(name)}_lti_fmu.py"
        script.write_text(text, encoding="utf-8")
        model_file = Path(tmp) / "lti_model.json"
        model_file.write_text(json.dumps({"model": model.to_dict(), "tau_max": float(tau_max)}),
                              encoding="utf-8")
        return build_fmu(name, script, Path(dest), extra=[model_file],
                                    readme=HERE / "README.md")
