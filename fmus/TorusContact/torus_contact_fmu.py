"""TorusContact FMU: compliant contact of one torus wheel on the terrain.

Thin wrapper of :func:`wmr_models.compliant_contact.evaluate_contact` on the
terrain of :func:`wmr_models.terrain.load_terrain` (see README.md).
"""

import math

import numpy as np

from wmr_fmi_tools.experiments import WMR3_COMPLIANT
from wmr_fmi_tools.faces import declare_terrain, terrain_from_parameters
from wmr_fmi_tools.fmi import Status
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.compliant_contact import ContactLaw, evaluate_contact, ground_second_form
from wmr_models.torus_wheel import TorusWheel

#: the defaults: the library's records (the lecture's wheel, the contact law)
_WHEEL, _LAW = TorusWheel(), ContactLaw()

XYZ = "xyz"
POSE = tuple(f"c.{c}" for c in XYZ) + tuple(f"axle.{c}" for c in XYZ)
MOTION = POSE + tuple(f"v_c.{c}" for c in XYZ) + tuple(f"w.{c}" for c in XYZ)
FORCE = ("F_t", "F_lat")
#: output names of the contact point and frame (p, n, t, l) and of the force F
FRAME_OUT = tuple(tuple(f"{v}.{c}" for c in XYZ) for v in ("p", "n", "t", "l"))
F_OUT = tuple(f"F.{c}" for c in XYZ)


class _Lazy(dict):
    """Outputs with the contact's part computed on the first read of one of it; a library
    error there is handled as WmrSlave handles one in ``_outputs`` (logged, the outputs
    NaN, the next doStep discarded)."""

    def __init__(self, slave, values: dict) -> None:
        super().__init__(values)
        self._slave = slave

    def __missing__(self, key: str) -> float:
        slave = self._slave
        if key not in slave._specs or slave._specs[key].causality != "output":
            raise KeyError(key)
        try:
            self.update(slave._contact_outputs())
        except ValueError as e:  # a library error: a documented stop, not a crash
            slave._eval_error = str(e)
            slave.log(f"t = {slave._time!r}: outputs undefined: {e}", Status.error)
            self.update({n: math.nan for n, s in slave._specs.items()
                         if s.causality == "output"})
        return self[key]


class TorusContact(WmrSlave):
    author = "wmr-fmi"
    default_experiment = WMR3_COMPLIANT  # wmr_fmi_tools.experiments
    description = "Torus wheel on a terrain: contact point, gap, compliant normal force, slip"
    STATE = ("_uv", "_uv_next")

    def _declare(self):
        declare_terrain(self)
        par = self.parameter
        par("r1", _WHEEL.r1, "m", 0.0, 10.0, "torus tube radius (> 0, < r2)")
        par("r2", _WHEEL.r2, "m", 0.0, 10.0, "torus centre-circle radius (> r1)")
        par("k_n", _LAW.k_n, "N/m", 0.0, 1.0e12, "contact stiffness (> 0)")
        par("c_n", _LAW.c_n, "N.s/m", 0.0, 1.0e12, "contact damping (>= 0)")
        for c in XYZ:
            self.input(f"c.{c}", 0.0, "m", f"wheel centre, {c} in {{0}}")
        for c, a in zip(XYZ, (1.0, 0.0, 0.0), strict=True):
            self.input(f"axle.{c}", a, "1", f"axle direction (any length > 0), {c} in {{0}}")
        for c in XYZ:
            self.input(f"v_c.{c}", 0.0, "m/s", f"wheel centre velocity, {c} in {{0}}")
        for c in XYZ:
            self.input(f"w.{c}", 0.0, "rad/s", f"wheel angular velocity, {c} in {{0}}")
        for n in FORCE:
            self.input(n, 0.0, "N", f"traction force {n} from WheelTraction (for F)")
        out = self.output
        for c in XYZ:
            out(f"p.{c}", "m", POSE, f"ground contact point, {c} in {{0}}")
        for c in XYZ:
            out(f"n.{c}", "1", POSE, f"ground normal at p (towards the wheel), {c}")
        out("gap", "m", POSE, "signed distance wheel-ground (negative: penetration)")
        out("N", "N", MOTION, "normal force max(0, k_n d + c_n d'), 0 off the ground")
        for c in XYZ:
            out(f"t.{c}", "1", POSE, f"rolling direction n x axle / |n x axle|, {c}")
        for c in XYZ:
            out(f"l.{c}", "1", POSE, f"lateral direction t x n, {c}")
        out("v_long", "m/s", MOTION, "wheel-centre velocity along t (WheelTraction v_roll)")
        out("v_surf", "m/s", MOTION, "tread surface speed along t, -(w x (p - c)) . t")
        out("omega_roll", "rad/s", MOTION,
            "v_surf / (r1 + r2): WheelTraction omega for its r = r1 + r2")
        out("v_slip_long", "m/s", MOTION, "slip velocity of the wheel point at p along t")
        out("v_slip_lat", "m/s", MOTION, "slip velocity of the wheel point at p along l "
            "(WheelTraction v_lat)")
        out("r_eff", "m", POSE, "distance of p from the axle line")
        for c in XYZ:
            out(f"F.{c}", "N", MOTION + FORCE,
                f"contact force on the wheel N n + F_t t + F_lat l, {c} in {{0}}")
        out("dN_dgap", "N/m", (), "dN/dgap on the law's contact branch (-k_n; also off the "
            "ground, so that a touch-down inside a step is seen): WMR3Platform's coupling")
        out("dN_dgap_rate", "N.s/m", (), "dN/dgap_rate on the law's contact branch (-c_n)")
        for k in ("xx", "xy", "yy"):
            out(f"kappa_{k}", "1/m", POSE, f"ground's second fundamental form at p, {k} "
                "component on the x, y components of tangent vectors (terrain graph: h_"
                f"{k} / sqrt(1 + |grad h|^2); 0 on a plane): WMR3Platform's local ground")

    def _build(self):
        self._law = ContactLaw(self.p("k_n"), self.p("c_n"))
        if not 0.0 < self.p("r1") < self.p("r2"):
            raise ValueError(f"parameters r1 = {self.p('r1')!r}, r2 = {self.p('r2')!r} m are "
                             "not allowed: a torus needs 0 < r1 < r2")
        self._ground = terrain_from_parameters(self)

    def _initial_state(self):
        self._uv = None  # Newton's start for this step (None: below the wheel centre)
        self._uv_next = None  # the contact found at the last output evaluation

    def _contact(self):
        """The contact at the current motion inputs (kept while they stay the same: the
        exchange sets F_t, F_lat after them, which changes F only)."""
        key = (tuple(self._val[k] for k in MOTION), None if self._uv is None
               else tuple(self._uv))
        memo = getattr(self, "_memo", None)
        if memo is not None and memo[0] == key and memo[1] is self._ground:
            return memo[2]
        c = np.array(key[0][0:3])
        res = evaluate_contact(self.p("r1"), self.p("r2"), self._ground, self._law, c,
                               key[0][3:6], key[0][6:9], key[0][9:12], self._uv)
        self._memo = (key, self._ground, res)
        return res

    def _outputs(self):
        """The law's slopes now (state outputs: the exchange reads them before it sets this
        step's inputs); the rest on the first read of one of it (:class:`_Lazy`)."""
        return _Lazy(self, {"dN_dgap": -self._law.k_n, "dN_dgap_rate": -self._law.c_n})

    def _geometry_outputs(self):
        """The outputs that depend on the motion inputs only (kept with the contact)."""
        memo = getattr(self, "_out_memo", None)
        res = self._contact()
        if memo is not None and memo[0] is res:
            return memo[1], res
        cp, vel = res.point, res.vel
        out = {"gap": cp.gap, "N": res.N, "v_long": vel.v_long, "v_surf": vel.v_surf,
               "omega_roll": vel.v_surf / (self.p("r1") + self.p("r2")),
               "v_slip_long": vel.v_slip_long, "v_slip_lat": vel.v_slip_lat,
               "r_eff": cp.r_eff}
        out.update(zip(("kappa_xx", "kappa_xy", "kappa_yy"),
                       ground_second_form(self._ground, cp.p), strict=True))
        frame = (cp.n.tolist(), cp.t.tolist(), cp.l.tolist())
        for names, v in zip(FRAME_OUT, (cp.p.tolist(),) + frame, strict=True):
            out.update(zip(names, v, strict=True))
        self._out_memo = (res, out, frame)
        return out, res

    def _contact_outputs(self):
        out, res = self._geometry_outputs()
        self._uv_next = res.point.uv
        n, t, l = self._out_memo[2]
        N, F_t, F_lat = res.N, self.p("F_t"), self.p("F_lat")
        out = dict(out)
        out.update(zip(F_OUT, (N * n[k] + F_t * t[k] + F_lat * l[k] for k in range(3)),
                       strict=True))
        return out

    def _advance(self, t, h):
        # warm start of the next contact search (the result does not depend on it
        # beyond Newton's 1e-13 m)
        self._uv = self._uv_next if self._uv_next is not None else self._contact().point.uv
