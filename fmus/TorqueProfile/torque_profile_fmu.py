"""TorqueProfile FMU: the lecture's open-loop actuator torques tau_i = a_i + b_i t.

No physics: a linear function of the FMU's time (see README.md).
"""

from wmr_fmi_tools.experiments import WMR3_NOSLIP
from wmr_fmi_tools.slave import WmrSlave

#: lecture, curved path on a plane: tau = (-0.5, -0.75, -0.004 t) N m
A_LECTURE = (-0.5, -0.75, 0.0)
B_LECTURE = (0.0, 0.0, -0.004)


class TorqueProfile(WmrSlave):
    author = "wmr-fmi"
    description = "Open-loop actuator torques tau_i = a_i + b_i t (three-wheeled robot)"
    default_experiment = WMR3_NOSLIP  # wmr_fmi_tools.experiments

    def _declare(self):
        for i, (a, b) in enumerate(zip(A_LECTURE, B_LECTURE, strict=True), start=1):
            self.parameter(f"a[{i}]", a, "N.m", -1.0e6, 1.0e6, f"torque {i} at t = 0")
            self.parameter(f"b[{i}]", b, "N.m/s", -1.0e6, 1.0e6, f"rate of change of torque {i}")
        what = ("rear wheel 1 (theta_1)", "rear wheel 2 (theta_2)", "front steering (phi_3)")
        for i in range(1, 4):
            self.output(f"tau[{i}]", "N.m", (), f"torque on {what[i - 1]}: a_{i} + b_{i} t")
        for i in range(1, 4):
            self.output(f"tau_rate[{i}]", "N.m/s", (),
                        f"d tau_{i} / dt = b_{i} (for a first-order hold downstream)")

    def _outputs(self):
        t = self._time
        out = {}
        for i in range(1, 4):
            a, b = self.p(f"a[{i}]"), self.p(f"b[{i}]")
            out[f"tau[{i}]"] = a + b * t
            out[f"tau_rate[{i}]"] = b
        return out
