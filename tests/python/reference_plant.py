"""A second implementation of the 4-mass plant (eq. 1-6 of the seed paper, sec. 2), independent of
the Rust crate: written in body coordinates straight from the equations, integrated by scipy's
Radau (an implicit Runge-Kutta method of order 5, with a finite-difference Jacobian), the motor
lag solved as a fifth state. It shares nothing with the FMU but the parameter values, which it
reads from the FMU's modelDescription start values. `test_plant_physics.py` holds the FMU against
it.

Bodies p = [phi_sw, x_r, phi_ba, phi_ro]; couplings (eq. 2a-2d): torsion bar on
phi_sw - i_pi x_r, ball screw on phi_ba / i_sc - x_r, belt on phi_ro / i_be - phi_ba; friction of
each body (eq. 4-5) (F_c + (F_s - F_c) e^(-|w|/w_s)) tanh(2 w / w_96) + b w; rack mass
m_r + J_wh i_li(x)^2 with i_li = i_li0 + i_li2 x^2 and its Lagrange term; motor torque
tau_em T_em' = T_em,ref(t - T_t) - T_em (eq. 2e) with the reference limited to +-T_em_max."""
from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp


class ReferencePlant:
    def __init__(self, p: dict):
        self.p = p

    def friction(self, w, c, s, ws, w96, b):
        return (c + (s - c) * math.exp(-abs(w) / ws)) * math.tanh(2.0 * w / w96) + b * w

    def rhs(self, y, t_ha, f_r, t_ref):
        p = self.p
        phi1, x2, phi3, phi4, w1, v2, w3, w4, t_em = y
        e1, e1d = phi1 - p["i_pi"] * x2, w1 - p["i_pi"] * v2
        e2, e2d = phi3 / p["i_sc"] - x2, w3 / p["i_sc"] - v2
        e3, e3d = phi4 / p["i_be"] - phi3, w4 / p["i_be"] - w3
        f1 = p["c_sen"] * e1 + p["b_sen"] * e1d
        f2 = p["c_sc"] * e2 + p["b_sc"] * e2d
        f3 = p["c_be"] * e3 + p["b_be"] * e3d
        i_li = p["i_li0"] + p["i_li2"] * x2 * x2
        m2 = p["m_r"] + p["J_wh"] * i_li * i_li
        dm2 = 2.0 * p["J_wh"] * i_li * 2.0 * p["i_li2"] * x2
        stop = 0.0
        depth = abs(x2) - p["x_r_max"]
        if depth > 0.0:
            stop = math.copysign(max(p["c_stop"] * depth + p["b_stop"] * v2 * math.copysign(1.0, x2), 0.0), x2)
        force1 = t_ha - f1 - self.friction(w1, p["T_c_sw"], p["T_s_sw"], p["omega_s_sw"], p["omega_96_sw"], p["b_sw"])
        force2 = (-f_r + p["i_pi"] * f1 + f2 - stop
                  - self.friction(v2, p["F_c_r"], p["F_s_r"], p["v_s_r"], p["v_96_r"], p["b_r"]) - 0.5 * dm2 * v2 * v2)
        force3 = (-f2 / p["i_sc"] + f3
                  - self.friction(w3, p["T_c_ba"], p["T_s_ba"], p["omega_s_ba"], p["omega_96_ba"], p["b_ba"]))
        force4 = (t_em - f3 / p["i_be"]
                  - self.friction(w4, p["T_c_ro"], p["T_s_ro"], p["omega_s_ro"], p["omega_96_ro"], p["b_ro"]))
        return [w1, v2, w3, w4, force1 / p["J_sw"], force2 / m2, force3 / p["J_ba"], force4 / p["J_ro"],
                (t_ref - t_em) / p["tau_em"]]

    def simulate(self, inputs, h, n, rtol=1e-10, atol=1e-13):
        """Inputs (T_ha, T_em_ref, F_r) = inputs(t) held over each step of h; returns the outputs
        phi_sw, T_sen, x_r, v_r, omega_ro at the end of each of n steps."""
        p = self.p
        limit = p["T_em_max"]
        refs = [max(-limit, min(limit, inputs(k * h)[1])) for k in range(n)]

        def delayed(t):
            # T_em,ref held over each step, delayed by T_t (zero before the first step).
            k = math.floor((t - p["T_t"]) / h + 1e-9)
            return refs[k] if 0 <= k < n else 0.0

        y = np.zeros(9)
        out = []
        for k in range(n):
            t0, t1 = k * h, (k + 1) * h
            t_ha, _, f_r = inputs(t0)
            # The delayed reference changes where t - T_t crosses a step boundary.
            cut = (math.floor((t0 - p["T_t"]) / h + 1e-9) + 1) * h + p["T_t"]
            edges = [t0] + ([cut] if t0 + 1e-12 < cut < t1 - 1e-12 else []) + [t1]
            for a, b in zip(edges, edges[1:]):
                r = delayed(0.5 * (a + b))
                sol = solve_ivp(lambda _t, yy: self.rhs(yy, t_ha, f_r, r), (a, b), y, method="Radau",
                                rtol=rtol, atol=atol)
                if not sol.success:
                    raise RuntimeError(sol.message)
                y = sol.y[:, -1]
            out.append([y[0], p["c_sen"] * (y[0] - p["i_pi"] * y[1]), y[1], y[5], y[7]])
        return np.array(out)
