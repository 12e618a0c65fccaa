"""Shared runtime of the WMR FMUs (pythonfmu 0.7.0, FMI 2.0 co-simulation; FMI 3.0 with pythonfmu3).

Every FMU script subclasses :class:`WmrSlave`, declares its variables with
:meth:`WmrSlave.parameter`, :meth:`WmrSlave.input` and :meth:`WmrSlave.output`
and fills four hooks; everything pythonfmu gets wrong for us lives here once
(see ``shared/design/PITFALLS.md``):

* **Model description** (PITFALLS 1-3): :meth:`WmrSlave.to_xml` adds a
  ``unit`` to every Real, ``min``/``max`` to parameters, ``UnitDefinitions``
  with a ``BaseUnit`` for each unit used, explicit ``variability`` and a full
  ``ModelStructure``: each output lists the inputs it depends on (state
  outputs: none), and every output is an ``InitialUnknown`` (depending on its
  inputs and on the parameters).
* **Feedthrough** (PITFALL 4): outputs are computed by :meth:`_outputs` from
  the current state *and the current inputs* when a getter asks for them
  (cached until an input, a parameter or the state changes), never only in
  ``do_step``.
* **Per-instance data** (PITFALL 5): all values live on the instance
  (``self._val``, the state attributes named in ``STATE``), never in module
  globals.
* **Full state** (PITFALL 7): ``_get_fmu_state`` saves parameters, inputs,
  time and every attribute named in ``STATE`` (numpy arrays included) as
  JSON-compatible data; floats round-trip exactly (``repr``), so a rollback
  reproduces a step bit for bit.
* **Missing host packages** fail the instantiation: the package's import
  (``wmr_fmi_tools/__init__.py``) imports numpy, scipy and pythonfmu first, and
  :meth:`WmrSlave.__init__` imports the packages in ``REQUIRES`` (LQRController:
  ``control``); the one message the host gets names the package and the fix
  (:mod:`wmr_fmi_tools.requirements`).
* **A C host's exit**: :mod:`wmr_fmi_tools.hostexit` takes, before ``exit()``, the
  reference a scipy C++ static drops too early (an instance registers it when created
  and when terminated).
* **Errors**: a parameter outside its range is refused when it is set, and
  the library's own validation runs in ``exit_initialization_mode``; both log
  a ``logStatusError`` message that names the variable and the allowed range
  and then raise. pythonfmu 0.7.0 turns *every* Python exception into
  ``fmi2Fatal`` (its C++ layer throws ``fatal_error``; fmi2Error is not
  reachable from Python), so the host sees ``fmi2Fatal`` and must free the
  instance. A non-finite input is logged (``logStatusError``, naming the input)
  when it is set; outputs that depend on it are NaN and the next ``do_step``
  returns ``fmi2Discard`` without touching the state. A library error while
  evaluating outputs (e.g. a singular support polygon) is logged, the outputs
  become NaN and ``do_step`` discards.

**FMI 3.0** (pythonfmu3 0.3.4; the binding in :mod:`wmr_fmi_tools.fmi`): the
same class, the same declarations (Real -> Float64, Integer -> Int32), plus
the ``time`` variable (causality ``independent``) FMI 3.0 requires, the
``get_float64``/``set_float64`` names of the batched Real access, exact
(``repr``) Float64 start values and the FMI 3.0 ``ModelStructure`` (by value
reference). ``do_step`` returning False is ``fmi3Discard`` there too.

This module is bundled into every FMU (``resources/_wmr_<tag>/wmr_fmi_tools/``,
imported by the wrapper: ``from wmr_fmi_tools.slave import WmrSlave``, rewritten by
:mod:`wmr_fmi_tools.bundle`); FMUs of one build share a copy, FMUs of two builds do not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar
from xml.etree.ElementTree import Element

import numpy as np

from . import hostexit
from .fmi import CAUSALITY, FMI_VERSION, TYPES, VARIABILITY, Causality, SlaveBase, Status
from .modeldesc import (
    UNIT_DEFINITIONS,
    add_unit_definitions,
    annotate_variables,
    exact_float_starts,
    replace_model_structure,
)
from .requirements import require

#: the variable class of our Reals (FMI 2.0 Real, FMI 3.0 Float64)
_REAL = TYPES["Real"]


@dataclass(frozen=True)
class VarSpec:
    """Interface data of one FMI variable (what pythonfmu does not write).

    ``depends`` (outputs only): names of the inputs the output depends on
    directly (feedthrough); ``()`` for a pure state output.
    """

    name: str
    causality: str
    kind: str
    variability: str
    unit: str | None
    start: Any
    min: float | None
    max: float | None
    depends: tuple[str, ...]
    description: str


def _encode(value: Any) -> Any:
    """JSON-compatible, exact copy of a state attribute (floats keep all bits)."""
    if isinstance(value, np.ndarray):
        return {"__ndarray__": value.tolist(), "dtype": str(value.dtype), "shape": value.shape}
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [_encode(v) for v in value]
    if isinstance(value, dict):
        return {k: _encode(v) for k, v in value.items()}
    return value


def _decode(value: Any) -> Any:
    if isinstance(value, dict) and "__ndarray__" in value:
        return np.array(value["__ndarray__"], dtype=value["dtype"]).reshape(value["shape"])
    if isinstance(value, dict):
        return {k: _decode(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_decode(v) for v in value]
    return value


class WmrSlave(SlaveBase):
    """Base class of the WMR FMUs: declarative variables, cached feedthrough, full state.

    Subclasses implement:

    * ``_declare()``: register the variables (called from ``__init__``);
    * ``_build()``: construct the library objects from ``self._val``; raise
      :class:`wmr_models.errors.ParameterError` (or another ``ValueError``)
      for bad parameters;
    * ``_initial_state()``: set the state attributes named in ``STATE``;
    * ``_outputs() -> dict``: every output from the state and current inputs;
    * ``_advance(t, h)``: advance the state over one communication step
      (inputs held constant, zero-order hold).
    """

    #: attribute names of the internal state (saved by get/set FMU state)
    STATE: ClassVar[tuple[str, ...]] = ()
    #: host packages (import names) this FMU needs beyond numpy, scipy and pythonfmu;
    #: imported when the instance is created (:mod:`wmr_fmi_tools.requirements`)
    REQUIRES: ClassVar[tuple[str, ...]] = ()

    def __init__(self, **kwargs: Any) -> None:
        require(self.REQUIRES, f"{type(self).__name__} FMU")
        hostexit.prepare()  # a C host's exit() with scipy loaded (wmr_fmi_tools.hostexit)
        super().__init__(**kwargs)
        self._specs: dict[str, VarSpec] = {}
        self._val: dict[str, Any] = {}
        self._cache: dict[str, Any] | None = None
        self._built = False
        self._initialized = False
        self._time = 0.0
        self._bad_inputs: set[str] = set()
        self._eval_error = ""
        self._declare()
        if FMI_VERSION == 3:  # FMI 3.0 wants exactly one independent variable
            self.register_variable(_REAL("time", causality=Causality.independent,
                                         variability=VARIABILITY["continuous"],
                                         description="simulation time",
                                         getter=lambda: self._time), nested=False)
            # pythonfmu3 sets the instance attribute to None; the wrapper's class attribute
            # is the FMU's default experiment (pythonfmu reads the class attribute)
            self.default_experiment = getattr(type(self), "default_experiment", None)

    # ------------------------------------------------------------------ declaration
    def _add(self, spec: VarSpec, getter, setter) -> None:
        if spec.name in self._specs:
            raise ValueError(f"variable {spec.name!r} declared twice")
        if spec.kind == "Real" and spec.unit not in UNIT_DEFINITIONS:
            raise ValueError(f"variable {spec.name!r}: unit {spec.unit!r} not in UNIT_DEFINITIONS")
        self._specs[spec.name] = spec
        cls = TYPES[spec.kind]
        var = cls(
            spec.name,
            causality=CAUSALITY[spec.causality],
            variability=VARIABILITY[spec.variability],
            description=spec.description or None,
            getter=getter,
            setter=setter,
        )
        self.register_variable(var, nested=False)

    def parameter(
        self,
        name: str,
        start: float | int,
        unit: str | None = "1",
        lo: float | None = None,
        hi: float | None = None,
        description: str = "",
        kind: str = "Real",
        variability: str = "fixed",
    ) -> None:
        """Declare a parameter with its range ``[lo, hi]`` (checked when set)."""
        if kind != "Real":
            unit = None
        self._val[name] = start
        spec = VarSpec(name, "parameter", kind, variability, unit, start, lo, hi, (), description)
        self._add(spec, lambda: self._val[name], lambda v: self._set_parameter(name, v))

    def input(
        self, name: str, start: float = 0.0, unit: str = "1", description: str = ""
    ) -> None:
        """Declare a continuous Real input."""
        self._val[name] = float(start)
        spec = VarSpec(name, "input", "Real", "continuous", unit, start, None, None, (),
                       description)
        self._add(spec, lambda: self._val[name], lambda v: self._set_input(name, v))

    def output(
        self,
        name: str,
        unit: str | None = "1",
        depends: tuple[str, ...] | list[str] = (),
        description: str = "",
        kind: str = "Real",
    ) -> None:
        """Declare an output; ``depends`` lists the inputs it feeds through from."""
        if kind != "Real":
            unit = None
        variability = "continuous" if kind == "Real" else "discrete"
        spec = VarSpec(name, "output", kind, variability, unit, None, None, None, tuple(depends),
                       description)
        self._add(spec, lambda: self._get_output(name), None)

    def p(self, name: str) -> Any:
        """Current value of parameter or input ``name``."""
        return self._val[name]

    def vec(self, fmt: str, n: int = 3) -> np.ndarray:
        """Values of ``fmt.format(i)`` for i = 1..n as an array (e.g. ``"tau[{}]"``)."""
        return np.array([self._val[fmt.format(i)] for i in range(1, n + 1)], dtype=float)

    # ------------------------------------------------------------------ setters/getters
    def _fail(self, message: str) -> None:
        self.log(message, Status.error)
        raise ValueError(message)

    def _set_parameter(self, name: str, value: Any) -> None:
        spec = self._specs[name]
        if spec.kind == "String":  # no range; checked by _build (e.g. a terrain file)
            value = str(value)
            if self._initialized and spec.variability == "fixed" and value != self._val[name]:
                self._fail(f"parameter {name} is fixed: it cannot change after initialization")
            self._val[name] = value
            self._built = False
            self._cache = None
            return
        if spec.kind == "Integer":
            value = int(value)
        elif spec.kind == "Boolean":
            value = bool(value)
        else:
            value = float(value)
        lo = -math.inf if spec.min is None else spec.min
        hi = math.inf if spec.max is None else spec.max
        if spec.kind == "Real" and not math.isfinite(value):
            self._fail(f"parameter {name} = {value!r} refused: it must be a finite number "
                       f"in [{lo}, {hi}] [{spec.unit}]")
        if not lo <= value <= hi:
            unit = f" [{spec.unit}]" if spec.unit else ""
            self._fail(f"parameter {name} = {value!r} refused: allowed range is [{lo}, {hi}]{unit}")
        if self._initialized and spec.variability == "fixed" and value != self._val[name]:
            self._fail(f"parameter {name} is fixed: it cannot change after initialization")
        self._val[name] = value
        self._built = False
        self._cache = None

    def _set_input(self, name: str, value: float) -> None:
        value = float(value)
        self._val[name] = value
        self._cache = None
        if math.isfinite(value):
            self._bad_inputs.discard(name)
        else:
            self._bad_inputs.add(name)
            self.log(f"input {name} = {value!r} at t = {self._time!r} is not finite; outputs "
                     f"that depend on it are NaN and the next doStep is discarded",
                     Status.error)

    def _ensure_built(self) -> None:
        if self._built:
            return
        try:
            self._build()
        except ValueError as e:  # ParameterError, SingularGeometryError are ValueErrors
            self._fail(f"{self.modelName} instance {self.instance_name}: bad parameters: {e}")
        self._built = True

    def _get_output(self, name: str) -> Any:
        if self._cache is None:
            self._ensure_built()
            if not self._initialized:
                self._initial_state()
            try:
                cache = self._outputs()
                self._eval_error = ""
            except ValueError as e:  # library errors: a documented stop, not a crash
                self._eval_error = str(e)
                self.log(f"t = {self._time!r}: outputs undefined: {e}", Status.error)
                cache = {n: self._undefined(s) for n, s in self._specs.items()
                         if s.causality == "output"}
            self._cache = cache
        return self._cache[name]

    @staticmethod
    def _undefined(spec: VarSpec) -> Any:
        return {"Real": math.nan, "Integer": 0, "Boolean": False}[spec.kind]

    # ------------------------------------------------------------------ FMI calls
    def exit_initialization_mode(self) -> None:
        self._built = False
        self._ensure_built()
        self._initial_state()
        self._initialized = True
        self._cache = None

    def terminate(self) -> None:
        hostexit.prepare()  # modules imported since the instance was created
        super().terminate()

    def setup_experiment(self, start_time: float, stop_time=None, tolerance=None) -> None:
        self._time = float(start_time)

    def do_step(self, current_time: float, step_size: float) -> bool:
        if self._bad_inputs:
            self.log(f"doStep at t = {current_time!r} discarded: non-finite input(s) "
                     f"{sorted(self._bad_inputs)}", Status.error)
            return False
        if self._eval_error:
            self.log(f"doStep at t = {current_time!r} discarded: {self._eval_error}",
                     Status.error)
            return False
        try:
            self._advance(float(current_time), float(step_size))
        except (ValueError, ArithmeticError, RuntimeError) as e:
            self.log(f"doStep at t = {current_time!r}, h = {step_size!r} failed: {e}",
                     Status.error)
            return False
        self._time = float(current_time) + float(step_size)
        self._cache = None
        return True

    # ------------------------------------------------------------------ batched Real access
    def _real_refs(self) -> dict[int, tuple[str, bool]]:
        """value reference -> (name, is_output) of every Real (built once, after _declare)."""
        refs = self.__dict__.get("_real_ref_map")
        if refs is None:
            refs = {vr: (v.name, self._specs[v.name].causality == "output")
                    for vr, v in self.vars.items()
                    if isinstance(v, _REAL) and v.name in self._specs}
            self._real_ref_map = refs
        return refs

    def get_real(self, vrs):  # noqa: ANN001, ANN201
        """fmi2GetReal without one getter call per variable: outputs come from one cache fill.

        Same values and errors as pythonfmu's per-variable path (a non-Real
        reference raises TypeError).
        """
        refs = self._real_refs()
        out = []
        for vr in vrs:
            ref = refs.get(vr)
            if ref is None:
                raise TypeError(f"Variable with valueReference={vr} is not of type Real!")
            name, is_output = ref
            if is_output:
                cache = self._cache
                out.append(float(cache[name] if cache is not None else self._get_output(name)))
            else:
                out.append(float(self._val[name]))
        return out

    def set_real(self, vrs, values) -> None:  # noqa: ANN001
        """fmi2SetReal: finite inputs are stored directly; the rest goes through the setters."""
        refs = self._real_refs()
        specs = self._specs
        for vr, value in zip(vrs, values, strict=True):
            ref = refs.get(vr)
            if ref is None:
                raise TypeError(f"Variable with valueReference={vr} is not of type Real!")
            name = ref[0]
            value = float(value)
            if specs[name].causality == "input" and value - value == 0.0:  # finite input
                self._val[name] = value
                self._cache = None
                if self._bad_inputs:
                    self._bad_inputs.discard(name)
            else:
                self.vars[vr].setter(value)

    #: the FMI 3.0 names of the same calls (pythonfmu3)
    get_float64 = get_real
    set_float64 = set_real

    # ------------------------------------------------------------------ hooks
    def _declare(self) -> None:
        raise NotImplementedError

    def _build(self) -> None:
        pass

    def _initial_state(self) -> None:
        pass

    def _outputs(self) -> dict[str, Any]:
        raise NotImplementedError

    def _advance(self, t: float, h: float) -> None:
        pass

    # ------------------------------------------------------------------ FMU state
    def _get_fmu_state(self) -> dict[str, Any]:
        return {
            "val": dict(self._val),
            "state": {a: _encode(getattr(self, a, None)) for a in self.STATE},
            "time": self._time,
            "initialized": self._initialized,
            "bad_inputs": sorted(self._bad_inputs),
            "eval_error": self._eval_error,
        }

    def _set_fmu_state(self, state: dict[str, Any]) -> None:
        self._val = dict(state["val"])
        for a in self.STATE:
            setattr(self, a, _decode(state["state"][a]))
        self._time = state["time"]
        self._initialized = state["initialized"]
        self._bad_inputs = set(state["bad_inputs"])
        self._eval_error = state["eval_error"]
        self._built = False
        if self._initialized:
            self._ensure_built()
        self._cache = None

    # ------------------------------------------------------------------ XML
    def to_xml(self, model_options: dict[str, str] | None = None) -> Element:
        root = super().to_xml(model_options or {})
        used = annotate_variables(root, self._specs)
        add_unit_definitions(root, used)
        if FMI_VERSION == 3:  # pythonfmu3 writes 16 significant digits; a double needs 17
            exact_float_starts(root, {n: v for n, v in self._val.items()
                                      if self._specs[n].kind == "Real"})
        specs = list(self._specs.values())
        params = {s.name for s in specs if s.causality == "parameter"}
        outputs, initial = [], []
        for s in specs:
            if s.causality != "output":
                continue
            for d in s.depends:
                if self._specs[d].causality != "input":
                    raise ValueError(f"output {s.name} depends on {d}, which is not an input")
            outputs.append((s.name, s.depends))
            # every output is an InitialUnknown, depending on its inputs and the parameters
            initial.append((s.name, [v.name for v in specs
                                     if v.name in params or v.name in s.depends]))
        replace_model_structure(root, outputs, initial)
        return root

    # ------------------------------------------------------------------ introspection
    @property
    def specs(self) -> dict[str, VarSpec]:
        """The declared variables (for tests and documentation)."""
        return dict(self._specs)
