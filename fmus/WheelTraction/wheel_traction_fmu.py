"""WheelTraction FMU: slip -> adhesion -> tractive force of one wheel.

Thin wrapper of :class:`wmr_models.traction.TractionModel` and, with a
relaxation length ``sigma > 0``, of :class:`wmr_models.traction.TransientTraction`
(the slip is then a state advanced exactly over each step with omega and v_roll
held). With a lateral sliding velocity ``v_lat`` != 0 (and sigma = 0):
:func:`wmr_models.traction.combined_slip_traction` (friction circle); with
``v_lat = 0`` the outputs are the longitudinal model's, bit for bit. See README.md.
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import LECTURE_ROBOT
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.traction import (
    V_EPS_DEFAULT,
    Burckhardt,
    Dugoff,
    Pacejka,
    PeakedCurve,
    TractionModel,
    TransientTraction,
    combined_slip_partials,
    combined_slip_traction,
    make_curve,
    peak_of,
    slip_ratio,
    traction_partials,
)

#: the defaults of the adhesion curves: the library's records
_PEAKED, _BURCKHARDT, _PACEJKA, _DUGOFF = PeakedCurve(), Burckhardt(), Pacejka(), Dugoff()
#: model code -> the FMU parameters passed to its adhesion curve
CURVE_PARAMETERS = {
    0: ("mu_peak", "slip_peak", "slide_ratio"),
    1: ("c1", "c2", "c3"),
    2: ("mu_peak", "B", "C", "E"),
    3: ("mu_peak", "c_stiff", "decay"),
}
#: the combined-slip partials beyond dF_t_domega, dF_t_dv_roll (combined_slip_partials order)
#: the law's outputs at the current inputs (besides those and mu_max)
LAW = ("F_t", "slip", "mu", "dF_t_domega", "dF_t_dv_roll", "F_lat")
COMBINED = ("dF_t_dv_lat", "dF_lat_domega", "dF_lat_dv_roll", "dF_lat_dv_lat", "dF_t_dN",
            "dF_lat_dN")


class _Lazy(dict):
    """Outputs with costly parts computed on the first read of one of them: ``fills``
    pairs (names, fill) (the law's outputs: the exchange reads the state output mu_max
    before it sets this step's inputs; the combined-slip partials, 8 law evaluations:
    the omni systems never read them)."""

    def __init__(self, values: dict, *fills) -> None:
        super().__init__(values)
        self._fills = list(fills)

    def __missing__(self, key: str) -> float:
        for k, (names, fill) in enumerate(self._fills):
            if key in names:
                del self._fills[k]
                self.update(fill())
                return self[key]
        raise KeyError(key)


class WheelTraction(WmrSlave):
    author = "wmr-fmi"
    description = "Longitudinal wheel traction F_t = mu(slip) * N (one wheel)"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments
    #: transient slip state kappa (used when sigma > 0)
    STATE = ("_kappa",)

    def _declare(self):
        par = self.parameter
        par("r", LECTURE_ROBOT.geometry.r, "m", 0.0, 10.0, "wheel radius (> 0)")
        par("model", 0, None, 0, 3, "adhesion model: 0 peaked (lecture), 1 Burckhardt, "
            "2 Pacejka, 3 Dugoff", kind="Integer")
        par("mu_peak", _PEAKED.mu_peak, "1", 0.0, 2.0, "peak adhesion (models 0, 2, 3; > 0)")
        par("slip_peak", _PEAKED.slip_peak, "1", 0.0, 1.0, "slip at the peak (model 0; in (0, 1))")
        par("slide_ratio", _PEAKED.slide_ratio, "1", 0.0, 1.0, "mu(1)/mu_peak (model 0; in (0, 1])")
        par("c1", _BURCKHARDT.c1, "1", 0.0, 10.0, "Burckhardt c1 (model 1; > 0)")
        par("c2", _BURCKHARDT.c2, "1", 0.0, 1000.0, "Burckhardt c2 (model 1; > 0)")
        par("c3", _BURCKHARDT.c3, "1", 0.0, 10.0, "Burckhardt c3 (model 1)")
        par("B", _PACEJKA.B, "1", 0.0, 1000.0, "Pacejka stiffness factor (model 2; > 0)")
        par("C", _PACEJKA.C, "1", 0.0, 2.0, "Pacejka shape factor (model 2; in (0, 2])")
        par("E", _PACEJKA.E, "1", -100.0, 1.0, "Pacejka curvature factor (model 2; <= 1)")
        par("c_stiff", _DUGOFF.c_stiff, "1", 0.0, 1000.0,
            "Dugoff stiffness per unit load (model 3; > 0)")
        par("decay", _DUGOFF.decay, "1", 0.0, 1.0,
            "Dugoff friction decay with slip (model 3; in [0, 1))")
        par("v_eps", V_EPS_DEFAULT, "m/s", 0.0, 100.0,
            "slip regularisation speed (> 0): denominator max(|r omega|, |v|, v_eps)")
        par("sigma", 0.0, "m", 0.0, 100.0,
            "relaxation length of the transient slip (0: the lecture's algebraic slip; "
            "> 0: slip is a state, F_t does not feed through from omega, v_roll)")
        self.input("omega", 0.0, "rad/s", "wheel spin rate")
        self.input("v_roll", 0.0, "m/s", "wheel-centre velocity along the rolling direction")
        self.input("N", 0.0, "N", "normal load (negative: lifted off, no force)")
        self.input("v_lat", 0.0, "m/s", "lateral sliding velocity of the contact point "
                   "(combined slip on a friction circle; 0: the longitudinal model, bit for bit)")
        ins = ("omega", "v_roll", "N", "v_lat")
        self.output("F_t", "N", ins, "tractive force along the rolling direction")
        self.output("slip", "1", ("omega", "v_roll"), "slip ratio lambda in [-1, 1] "
                    "(longitudinal, also with v_lat != 0)")
        self.output("mu", "1", ("omega", "v_roll", "v_lat"), "adhesion coefficient used")
        self.output("F_lat", "N", ins, "lateral force, opposing v_lat (0 when v_lat = 0 or "
                    "sigma > 0)")
        self.output("dF_t_domega", "N.s/rad", ins, "dF_t/domega at the current inputs "
                    "(interface Jacobian for OmniPlatform's and WMR3Platform's linearised "
                    "couplings; 0 when sigma > 0)")
        self.output("dF_t_dv_roll", "N.s/m", ins, "dF_t/dv_roll at the current inputs (0 when "
                    "sigma > 0)")
        for name, unit, what in (("dF_t_dv_lat", "N.s/m", "dF_t/dv_lat"),
                                 ("dF_lat_domega", "N.s/rad", "dF_lat/domega"),
                                 ("dF_lat_dv_roll", "N.s/m", "dF_lat/dv_roll"),
                                 ("dF_lat_dv_lat", "N.s/m", "dF_lat/dv_lat"),
                                 ("dF_t_dN", "1", "dF_t/dN (the traction coefficient)"),
                                 ("dF_lat_dN", "1", "dF_lat/dN")):
            # F is linear in N: dF/dN does not depend on N
            dep = ins if name.endswith(("omega", "roll", "lat")) else ("omega", "v_roll", "v_lat")
            self.output(name, unit, dep, f"{what} of the combined-slip law at the current "
                        "inputs (WMR3Platform's linearised coupling; 0 when sigma > 0)")
        self.output("mu_max", "1", (), "largest adhesion coefficient of the curve (the "
                    "coupling's clip)")

    def _build(self):
        model = int(self.p("model"))
        if model not in CURVE_PARAMETERS:
            raise ValueError(f"parameter model = {model} is not allowed; it must be one of "
                             f"{sorted(CURVE_PARAMETERS)}")
        curve = make_curve(model, **{k: self.p(k) for k in CURVE_PARAMETERS[model]})
        self._traction = TractionModel(curve, r=self.p("r"), v_eps=self.p("v_eps"))
        self._mu_max = abs(peak_of(curve)[1])
        sigma = self.p("sigma")
        self._transient = TransientTraction(self._traction, sigma) if sigma > 0.0 else None

    def _initial_state(self):
        self._kappa = 0.0

    def _advance(self, t, h):
        if self._transient is not None:
            self._kappa = self._transient.advance(self._kappa, self.p("omega"),
                                                  self.p("v_roll"), h)

    def _outputs(self):
        if self._transient is not None:
            F, lam, mu = self._transient.evaluate(self._kappa, self.p("N"))
            return {"F_t": F, "slip": lam, "mu": mu, "dF_t_domega": 0.0, "dF_t_dv_roll": 0.0,
                    "F_lat": 0.0, **dict.fromkeys(COMBINED, 0.0), "mu_max": self._mu_max}
        return _Lazy({"mu_max": self._mu_max}, (LAW, self._law_outputs),
                     (COMBINED, self._combined_partials))

    def _law_outputs(self):
        omega, v_roll, N, v_lat = self.p("omega"), self.p("v_roll"), self.p("N"), self.p("v_lat")
        tm = self._traction
        if v_lat == 0.0:
            dw, dv = traction_partials(tm, omega, v_roll, N)
            F, lam, mu = tm.evaluate(omega, v_roll, N)
            return {"F_t": F, "slip": lam, "mu": mu, "dF_t_domega": dw, "dF_t_dv_roll": dv,
                    "F_lat": 0.0}
        F, F_lat, _, _, mu = combined_slip_traction(tm.curve, omega, v_roll, v_lat, N, tm.r,
                                                    tm.v_eps)  # fmt: skip
        lam = slip_ratio(omega, v_roll, tm.r, tm.v_eps)
        # the combined law's partials (traction_partials: v_lat = 0's), all of them now
        part = combined_slip_partials(tm.curve, omega, v_roll, v_lat, N, tm.r, tm.v_eps)
        return {"F_t": F, "slip": lam, "mu": mu, "dF_t_domega": part[0],
                "dF_t_dv_roll": part[1], "F_lat": F_lat,
                **dict(zip(COMBINED, part[2:], strict=True))}

    def _combined_partials(self):
        tm = self._traction
        part = combined_slip_partials(tm.curve, self.p("omega"), self.p("v_roll"),
                                      self.p("v_lat"), self.p("N"), tm.r, tm.v_eps)
        return dict(zip(COMBINED, part[2:], strict=True))
