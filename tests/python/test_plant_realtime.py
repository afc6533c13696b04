"""EpsPlant's real-time mode (`realtime`, `realtime_substeps`): a fixed number of steps of the
solver's method per communication step, no error control and no rejected step, for rigs with a
hard deadline per step. The same work on every input; accurate and stable enough to use."""
import numpy as np
import pytest

import cosim
import plant_family as PF
import spread

H = 1e-3


def counted_steps(start, inputs, n=400, h=H):
    p = cosim.plant(start)
    try:
        for k in range(n):
            p.set_reals(["T_ha", "T_em_ref", "F_r"], inputs(k * h))
            p.step(h)
        return p.get_integer("solver_steps")
    finally:
        p.free()


def quiet(t):
    return [0.0, 0.0, 0.0]


def violent(t):
    # full motor torque into the end stop, released, reversed, with a fast rack force on top
    return [2.0 * np.sin(2 * np.pi * 7 * t), 5.0 if t < 0.15 else -5.0 * np.sign(np.sin(2 * np.pi * 9 * t)),
            1500.0 * np.sin(2 * np.pi * 23 * t)]


@pytest.mark.parametrize("substeps", [1, 3])
def test_every_step_does_the_same_work_on_a_quiet_and_a_violent_input(substeps):
    # The count of integrator steps, not a timing: with a dead time off the step grid, the
    # adaptive mode needs more steps for the violent input, the real-time mode exactly
    # substeps per communication step on both.
    start = {"T_t": 1.5e-3, "realtime": True, "realtime_substeps": substeps}
    assert counted_steps(start, quiet) == counted_steps(start, violent) == 400 * substeps
    adaptive = {"T_t": 1.5e-3}
    assert counted_steps(adaptive, violent) > counted_steps(adaptive, quiet)


def test_its_accuracy_on_the_family_is_what_docs_plant_md_states():
    # 12 members of the property family at 1 ms, each output against the tight reference over its
    # range. Measured on 36 members (2026-12-17, `python validation/plant_family.py`): one step of
    # RODAS4 per communication step 1.8e-1 at worst (v_r: the 97 Hz ball-screw ringing that a
    # 1 ms step damps), three steps 8.1e-3; bounds with a margin for the members not tried.
    worst = {}
    for n, bound in ((1, 0.3), (3, 1.5e-2)):
        w = (0.0,)
        for seed in range(12):
            m = PF.member(seed)
            e, output = PF.error(PF.run(m, {"realtime": True, "realtime_substeps": n}), PF.run(m, PF.REFERENCE))
            w = max(w, (e, seed, m["kind"], m["set"], output))
        print(f"real-time mode, {n} step(s) of RODAS4 per 1 ms: worst {w[0]:.2e} ({w[1:]})")
        worst[n] = w[0]
        assert w[0] < bound, (n, w)
    assert worst[3] < 0.5 * worst[1], "more substeps must be more accurate"


def extremes():
    """The spread's tolerances all at their lower and all at their upper limits."""
    factors = [f for f in spread.load_tolerances() if f.model == "plant"]
    nominal = spread.nominal_values({p for f in factors for p in f.parameters})
    return [spread.plant_start({f.name: 1.0 + sign * f.rel for f in factors}, factors, nominal) for sign in (-1, 1)]


@pytest.mark.parametrize("case", ["nominal", "suv_heavy_rack", "worn_gear", "spread low", "spread high"])
@pytest.mark.parametrize("h", [1e-3, 10e-3])
def test_an_end_stop_hit_at_full_speed_stays_stable_for_every_parameter_set(case, h):
    # Full motor torque into the stop with no rack load, released after 0.4 s; 1 s at 1 ms
    # and at the 10 ms the README allows for open-loop inputs. Stable: every output finite,
    # the rack no deeper in the stop than the lossless bound allows (test_end_stop_catches_the_rack),
    # and the energy balance closed as the adaptive mode closes it, to 2 % of the work turned over.
    start = {"nominal": {}, "spread low": extremes()[0], "spread high": extremes()[1]}.get(case)
    if start is None:
        start = PF.parameter_set(case)
    p = cosim.plant(dict(start, realtime=True))
    force = p.get("T_em_max")[0] * p.get("i_be")[0] * p.get("i_sc")[0]
    c, x_max = p.get("c_stop")[0], p.get("x_r_max")[0]
    d_bound = (force + np.sqrt(force ** 2 + 2 * c * force * x_max)) / c
    e0 = p.get("E_stored")[0]
    xs = []
    for k in range(int(round(1.0 / h))):
        p.set_reals(["T_em_ref"], [10.0 if k * h < 0.4 else 0.0])
        p.step(h)
        y = p.get("x_r", "v_r", "T_sen", "omega_ro", "E_stored", "W_in", "W_diss")
        assert np.all(np.isfinite(y)), (k, y)
        xs.append(y[0])
    e1, w_in, w_diss = y[4], y[5], y[6]
    p.free()
    assert x_max < max(xs) < x_max + d_bound, (max(xs), x_max, d_bound)
    assert abs((e1 - e0) - (w_in - w_diss)) < 0.02 * (abs(w_in) + w_diss), (e1 - e0, w_in - w_diss)


def test_the_motor_torque_is_exact_in_the_real_time_mode_too():
    # The dead time's change falls inside a step (1.5 ms, 1 ms steps): the motor torque of eq. 2e
    # is still exact at every communication point, as in the adaptive mode.
    tau, dead_time, t0 = 1e-3, 1.5e-3, 0.1
    p = cosim.plant({"realtime": True, "T_t": dead_time, "tau_em": tau})
    worst = 0.0
    for k in range(300):
        t = k * H
        p.set_reals(["T_em_ref"], [1.0 if t >= t0 - 1e-12 else 0.0])
        p.step(H)
        t_end = (k + 1) * H
        expected = 0.0 if t_end <= t0 + dead_time else 1.0 - np.exp(-(t_end - t0 - dead_time) / tau)
        worst = max(worst, abs(p.get("T_em")[0] - expected))
    p.free()
    assert worst < 1e-12, worst
