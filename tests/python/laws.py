"""The exercises' laws re-implemented in Python from the seeds' text (as tests/plugins/ does in C++),
each with a deliberate mistake to switch on: what the tests and the benchmark run."""
import numpy as np

import robosim


class Pid(robosim.Controller):
    """Joint PID of seed 000 ex. 3: F = KP e - KD q' + KI z, z' = e, e = q_d - q."""
    parameters = [robosim.Param("kp", [60.0], "N/m", "proportional gain per joint"),
                  robosim.Param("kd", [20.0], "N s/m", "derivative gain per joint"),
                  robosim.Param("ki", [30.0], "N/(m s)", "integral gain per joint")]
    implements = "pid"

    def __init__(self, kd_factor=1.0):
        self.kd_factor = kd_factor  # 0.5: the derivative gain halved (the mistake)

    def name(self):
        return "py_pid"

    def configure(self, model):
        self.model = model
        self.joints = model.joints
        self.dofs = [model.dof_of_joint(j) for j in self.joints]
        n = len(self.joints)
        self.kp, self.kd, self.ki = (np.broadcast_to(np.asarray(self.p[k], float), (n,)).copy() for k in ("kp", "kd", "ki"))
        self.kd = self.kd * self.kd_factor

    def state(self):
        return [("z_" + j, "m s", "integral of the error") for j in self.model_joints()]

    def signals(self):
        j = self.model_joints()
        return [("e_" + x, "m", "error q_d - q") for x in j] + [("u_i_" + x, "N", "integral action KI z") for x in j]

    def model_joints(self):
        return getattr(self, "joints", None) or ["theta"]

    def compute(self, obs, x, out):
        qd, _, _ = self.model.joint_reference(obs.t)
        out.command[:] = 0
        n = len(self.dofs)
        for j, i in enumerate(self.dofs):
            e = qd[j] - obs.q[i]
            out.command[i] = self.kp[j] * e - self.kd[j] * obs.qd[i] + self.ki[j] * x[j]
            out.state_dot[j] = e
            out.signals[j] = e
            out.signals[n + j] = self.ki[j] * x[j]


class TaskFrameFL(robosim.Controller):
    """Task-frame feedback linearization of seed 000 ex. 2 (the RP robot): with the task frame R,
    a = R^T pdd_d + KD R^T (pd_d - J q') + KP R^T (p_d - p), tau = M J^-1 (R a - Jdot q') + c + g."""
    parameters = [robosim.Param("kp", [4.0, 16.0], "1/s^2", "proportional gain along each task axis"),
                  robosim.Param("kd", [4.0, 8.0], "1/s", "derivative gain along each task axis"),
                  robosim.Param("min_singular_value", 1e-6, "m/rad", "unused here")]
    implements = "task_frame_fl"

    def __init__(self, flip_sign=False):
        self.flip_sign = flip_sign  # R^T where R belongs (the mistake)

    def name(self):
        return "py_fl"

    def request(self):
        return {"frames": ["ee"]}

    def configure(self, model):
        self.model = model
        self.axes = model.point_axes
        self.R, _ = model.task_frame(0.0)
        self.kp = np.asarray(self.p["kp"], float)
        self.kd = np.asarray(self.p["kd"], float)

    def compute(self, obs, x, out):
        f = obs.frame(0)
        pd, vd, ad = self.model.point_reference(obs.t)
        J = f["J"][self.axes, :2]
        p = f["p"][self.axes]
        jdqd = f["Jdot_qd"][self.axes]
        qd = obs.qd[:2]
        R = self.R
        a = R.T @ ad + self.kd * (R.T @ (vd - J @ qd)) + self.kp * (R.T @ (pd - p))
        xr = (R.T if self.flip_sign else R) @ a - jdqd
        out.command[:2] = obs.M[:2, :2] @ np.linalg.solve(J, xr) + obs.bias[:2] - obs.passive[:2]


class SlotineLi(robosim.Controller):
    """Slotine-Li adaptive tracking of seed 003: s = q'_r - q', q'_r = q'_d + Lambda e, Lambda = KD^-1 KP;
    tau = M q''_r + C q'_r + g + KD s + Y rho_hat, rho_hat' = Gamma Y^T s."""
    parameters = [robosim.Param("kp", [100.0], "N m/rad", "diagonal of KP per joint"),
                  robosim.Param("kd", [20.0], "N m s/rad", "diagonal of KD per joint"),
                  robosim.Param("gamma", [1.0], "", "diagonal of the adaptation gain Gamma"),
                  robosim.Param("rho0", [0.0], "", "initial estimate of the coefficients")]
    implements = "slotine_li"

    def __init__(self, transposed=False):
        self.transposed = transposed  # Y's rows paired with the wrong joints (the mistake)

    def name(self):
        return "py_slotine_li"

    def request(self):
        return {"coriolis_products": True}

    def configure(self, model):
        self.model = model
        self.coefficients = model.regressor_coefficients
        n, r = model.nv, len(self.coefficients)
        self.kd = np.broadcast_to(np.asarray(self.p["kd"], float), (n,)).copy()
        self.lam = np.broadcast_to(np.asarray(self.p["kp"], float), (n,)) / self.kd
        self.gamma = np.broadcast_to(np.asarray(self.p["gamma"], float), (r,)).copy()
        self.rho0 = np.broadcast_to(np.asarray(self.p["rho0"], float), (r,)).copy()
        self.names = list(zip(model.dof_names, model.dof_units))

    def state(self):
        return [(c + "_hat", "", "estimate of " + c) for c in getattr(self, "coefficients", [])]

    def signals(self):
        names = getattr(self, "names", [])
        return [("e_" + d, u, "tracking error q_d - q") for d, u in names] + \
               [("s_" + d, u + "/s", "sliding variable") for d, u in names]

    def reset(self, obs, x0):
        x0[:] = self.rho0

    def compute(self, obs, rho, out):
        qd, vd, ad = self.model.joint_reference(obs.t)
        e = qd - obs.q
        vr = vd + self.lam * e
        ar = ad + self.lam * (vd - obs.qd)
        s = vr - obs.qd
        Y = self.model.regressor(obs.q, obs.qd, vr, ar)
        out.command[:] = obs.M @ ar + obs.coriolis_times(vr) + obs.g - obs.passive + self.kd * s + Y @ rho
        if self.transposed:
            Y = Y[::-1]
        out.state_dot[:] = self.gamma * (Y.T @ s)
        n = len(e)
        out.signals[:n] = e
        out.signals[n:] = s
