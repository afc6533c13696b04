"""EpsPlant physics through the FMU: power balance, force balance, dead time, convergence,
reduced models. Each test states its tolerance and why."""
import numpy as np
import pytest

import cosim

FRICTIONLESS = {k: 0.0 for k in [
    "T_c_sw", "T_s_sw", "F_c_r", "F_s_r", "T_c_ba", "T_s_ba", "T_c_ro", "T_s_ro"]}
UNDAMPED = {k: 0.0 for k in ["b_sw", "b_sen", "b_r", "b_sc", "b_ba", "b_be", "b_ro"]}
NO_STOPS = {"x_r_max": 1.0}
RIGID_RATIOS = {"i_pi": 125.66, "i_sc": 897.6, "i_apa": 2.75 * 897.6}


def run(plant, h, n, inputs):
    """Steps `plant` n times; inputs(t) -> dict of input values held over each step."""
    for k in range(n):
        t = k * h
        for name, value in inputs(t).items():
            plant.set_reals([name], [value])
        plant.step(h)


def test_energy_is_conserved_without_friction_damping_inputs_and_stops():
    # A smooth torque pulse sets the chain moving, then every input is zero. The rack drifts
    # about 54 mm, so m_2(x_r) changes and only the Lagrange term keeps the energy constant.
    # Tolerance 1e-6 (the issue's). Measured at rel_tol 1e-8: 5.2e-12 with the default RODAS4
    # (2026-12-17), 1.6e-7 with RODAS3, whose larger steps damp the undamped 97 Hz and 766 Hz modes
    # a little (L-stability), and 7.5e-9 with ROS2; the 1-mass model, which has no such modes, 8e-14.
    for order in (4, 3, 2, 1):
        p = cosim.plant(dict(FRICTIONLESS, **UNDAMPED, **NO_STOPS, rel_tol=1e-8, model_order=order))
        h = 1e-3
        run(p, h, 300, lambda t: {"T_em_ref": 0.5 * np.sin(np.pi * t / 0.2) ** 2 if t < 0.2 else 0.0})
        e0, x0 = p.get("E_stored", "x_r")
        energy = []
        for _ in range(1000):
            p.step(h)
            energy.append(p.get("E_stored")[0])
        x1 = p.get("x_r")[0]
        drift = np.max(np.abs(np.array(energy) - e0)) / e0
        print(f"order {order}: energy drift {drift:.1e} over 1 s, rack moved {1e3 * (x1 - x0):.1f} mm")
        assert x1 - x0 > 0.01, f"order {order}: the rack should drift (moved {x1 - x0} m)"
        assert drift < 1e-6, f"order {order}: energy drift {drift:.2e} over 1 s"
        assert p.get("W_diss")[0] == 0.0
        p.free()


def test_energy_balance_closes_with_friction_damping_and_end_stop():
    # Nominal plant, driver torque, motor torque and rack force all working, and the rack
    # driven into the end stop. E(t) - E(0) must equal W_in - W_diss. Both sides come from the
    # same integration; the quadrature of the powers is trapezoidal over the internal steps, so
    # the tolerance is 1e-3 of the work turned over (|W_in| + W_diss).
    p = cosim.plant({"rel_tol": 1e-6})
    h = 1e-3
    e0 = p.get("E_stored")[0]

    def inputs(t):
        return {"T_ha": 2.0 * np.sin(2 * np.pi * 0.7 * t), "T_em_ref": 3.0 + 2.0 * np.sin(2 * np.pi * 2.3 * t),
                "F_r": 300.0 * np.sin(2 * np.pi * 5.0 * t)}
    run(p, h, 3000, inputs)
    e1, w_in, w_diss, x_max = *p.get("E_stored", "W_in", "W_diss"), 0.0
    turnover = abs(w_in) + w_diss
    assert w_diss > 10.0
    assert abs((e1 - e0) - (w_in - w_diss)) < 1e-3 * turnover, (e1 - e0, w_in - w_diss, turnover)
    p.free()


def test_end_stop_catches_the_rack():
    # 5 N m of motor torque pushes the rack with F = 12.3 kN into the stop at 75 mm. Without
    # losses, the stop's spring (c = 2 MN/m) would take the work F (x_stop + d) at the deepest
    # point: c d^2 / 2 = F (x_stop + d), d = 37 mm. Friction and dampers only lower that.
    p = cosim.plant()
    force, c, x_stop = 5.0 * 2.75 * 897.6, 2e6, 0.075
    d_bound = (force + np.sqrt(force ** 2 + 2 * c * force * x_stop)) / c
    xs = []
    for _ in range(1500):
        p.set_reals(["T_em_ref"], [5.0])
        p.step(1e-3)
        xs.append(p.get("x_r")[0])
    xs = np.array(xs)
    assert x_stop < xs.max() < x_stop + d_bound, (xs.max(), d_bound)
    deepest = int(np.argmax(xs))
    assert xs[deepest:].min() < xs.max() - 1e-3, "the stop should push the rack back"
    p.free()


def test_the_end_stop_never_gives_energy_back():
    # The rack, its dry friction off, thrown at the stop by a motor torque pulse that ends before
    # it gets there: the stop's spring and damper may only take energy. The power dissipated is
    # never negative (the damper pushes only against the motion, in contact), and the rack comes
    # back out slower than it went in. (An energy balance alone cannot see a damper with the wrong
    # sign: the same sign goes into W_diss.) Without dry friction the rack then crosses to the
    # other stop too.
    p = cosim.plant(dict(FRICTIONLESS, rel_tol=1e-7))
    h, x_max = 1e-4, p.get("x_r_max")[0]
    rows = []
    for k in range(11000):
        p.set_reals(["T_em_ref"], [4.0 if k * h < 0.1 else 0.0])
        p.step(h)
        rows.append(p.get("x_r", "v_r", "P_diss", "F_stop"))
    x, v, p_diss, f_stop = np.array(rows).T
    inside = np.abs(x) > x_max
    entries = np.flatnonzero(~inside[:-1] & inside[1:]) + 1
    exits = np.flatnonzero(inside[:-1] & ~inside[1:]) + 1
    assert len(entries) >= 2 and len(exits) >= 2, "the rack should hit both stops and come back out"
    for entry, exit_ in zip(entries, exits):
        v_in, v_out = v[entry - 1], v[exit_]
        print(f"stop at {np.sign(x[entry]):+.0f}: in at {v_in:.3f} m/s, out at {v_out:.3f} m/s")
        assert np.sign(v_in) == np.sign(x[entry]) == -np.sign(v_out)
        assert abs(v_out) < 0.95 * abs(v_in), (v_in, v_out)
    print(f"least dissipated power {p_diss.min():.3g} W, most {p_diss.max():.3g} W")
    assert p_diss.min() >= -1e-9 * np.abs(p_diss).max(), p_diss.min()
    # In contact the stop only pushes the rack back toward the centre (F_stop has F_r's sign:
    # positive pushes toward negative x), never pulls; off the stops it is 0.
    assert np.all(f_stop[inside] * np.sign(x[inside]) >= 0.0) and np.abs(f_stop).max() > 1e3
    assert np.all(f_stop[~inside] == 0.0)
    p.free()


def test_static_force_balance_and_spring_signs():
    # Friction off, damping on: constant T_ha and T_em_ref against F_r = i_pi T_ha + i_APA T_em
    # leave no net force; the chain settles with every spring carrying its share (eq. 2a-2d).
    t_ha, t_em = 1.2, 0.8
    i_pi, i_sc, i_be = 125.66, 897.6, 2.75
    f_r = i_pi * t_ha + i_be * i_sc * t_em
    # While the motor torque is still delayed (T_t + tau = 2 ms) the rack picks up 1.7 mm/s,
    # which the viscous friction (1000 N s/m on 2263 kg) takes 2.3 s per e-fold to remove.
    p = cosim.plant(dict(FRICTIONLESS, rel_tol=1e-8))
    run(p, 10e-3, 2500, lambda t: {"T_ha": t_ha, "T_em_ref": t_em, "F_r": f_r})
    phi_sw, x_r, v_r, phi_ba, phi_ro, t_sen = p.get("phi_sw", "x_r", "v_r", "phi_ba", "phi_ro", "T_sen")
    assert abs(v_r) < 1e-6, v_r
    # Torsion bar carries T_ha (eq. 2a); ball screw carries F_r - i_pi T_sen (eq. 2b);
    # belt carries i_be T_em at the nut (eq. 2d). Tolerance 1e-5 relative after 25 s.
    assert t_sen == pytest.approx(t_ha, rel=1e-5)
    assert 5e7 * (phi_ba / i_sc - x_r) == pytest.approx(f_r - i_pi * t_sen, rel=1e-5)
    assert 1e4 * (phi_ro / i_be - phi_ba) == pytest.approx(i_be * t_em, rel=1e-5)
    p.free()


@pytest.mark.parametrize("dead_time,h", [(1.5e-3, 1e-3), (0.35e-3, 1e-3), (1e-3, 1e-4), (2.5e-3, 1e-3)])
def test_dead_time_is_exact(dead_time, h):
    # T_em_ref steps from 0 to 1 N m at t0; T_em stays exactly 0 until t0 + T_t and then
    # follows the lag 1 - exp(-(t - t0 - T_t) / tau) (eq. 2e), also for T_t not a multiple of h.
    tau, t0 = 1e-3, 10e-3
    p = cosim.plant({"T_t": dead_time, "tau_em": tau})
    n = int(round(30e-3 / h))
    worst = 0.0
    for k in range(n):
        t = k * h
        p.set_reals(["T_em_ref"], [1.0 if t >= t0 - 1e-12 else 0.0])
        p.step(h)
        t_end = (k + 1) * h
        expected = 0.0 if t_end <= t0 + dead_time else 1.0 - np.exp(-(t_end - t0 - dead_time) / tau)
        worst = max(worst, abs(p.get("T_em")[0] - expected))
    assert worst < 1e-12, worst
    p.free()


def test_motor_torque_is_limited():
    p = cosim.plant({"T_em_max": 2.0})
    run(p, 1e-3, 30, lambda t: {"T_em_ref": 10.0})
    assert p.get("T_em")[0] == pytest.approx(2.0, rel=1e-9)
    p.free()


def sweep_inputs(t, hold=10e-3):
    """A torque sweep 0.5-5 Hz with a rack force and a driver torque, held on a `hold` grid."""
    tk = np.floor(t / hold + 1e-9) * hold
    phase = 2 * np.pi * (0.5 * tk + 0.45 * tk ** 2)
    return {"T_em_ref": 1.0 * np.sin(phase), "F_r": 400.0 * np.sin(0.7 * phase), "T_ha": 0.5 * np.cos(0.3 * phase)}


def sampled_run(h, duration=2.0, start=None, hold=10e-3):
    p = cosim.plant(start or {})
    every = int(round(10e-3 / h))
    out = []
    for k in range(int(round(duration / h))):
        for name, value in sweep_inputs(k * h, hold).items():
            p.set_reals([name], [value])
        p.step(h)
        if (k + 1) % every == 0:
            out.append(p.get("x_r", "v_r", "phi_ro", "omega_ro", "T_sen"))
    p.free()
    return np.array(out)


ACCURACY_OUTPUTS = ["phi_sw", "omega_sw", "T_sen", "x_r", "v_r", "phi_ba", "omega_ba", "phi_ro", "omega_ro", "T_em"]


def multi_sine(t):
    """The multi-sine of all three inputs of `make bench`'s accuracy table (benches/speed.rs)."""
    w = lambda f: np.sin(2 * np.pi * f * t)  # noqa: E731
    return {"T_ha": 2.0 * w(0.7) + 0.5 * w(3.1),
            "T_em_ref": 1.5 * w(1.3) + 0.8 * w(7.7) + 0.3 * w(23.0),
            "F_r": 800.0 * w(0.9) + 300.0 * w(5.3) + 100.0 * w(17.0)}


def multi_sine_run(start, duration=3.0, h=1e-3, force_step=0.0):
    p = cosim.plant(dict(start, T_t=1.5e-3))
    out = []
    for k in range(int(round(duration / h))):
        u = multi_sine(k * h)
        u["F_r"] += force_step if k * h >= 1.0 else 0.0
        p.set_reals(["T_ha", "T_em_ref", "F_r"], list(u.values()))
        p.step(h)
        out.append(p.get(*ACCURACY_OUTPUTS))
    p.free()
    return np.array(out)


@pytest.mark.parametrize("force_step", [0.0, 200.0], ids=["multi-sine", "with a 200 N step at 1 s"])
def test_the_default_tolerance_keeps_every_output_within_1e_3_of_its_range(force_step):
    # The default solver and rel_tol against the same FMU at rel_tol 1e-10, on a multi-sine of
    # T_ha, T_em_ref and F_r with a motor dead time of 1.5 ms (not a multiple of the 1 ms step, so
    # the delayed reference changes inside each step), and the same with the 200 N step in F_r of
    # issue 25, where the default until 2026-12-17 (RODAS3 at 1e-4) ended 1.75e-3 of T_sen's range
    # off. tests/python/test_plant_property.py holds the default to the bound on a whole family.
    default = multi_sine_run({}, force_step=force_step)
    reference = multi_sine_run({"rel_tol": 1e-10}, force_step=force_step)
    dev = np.max(np.abs(default - reference), axis=0) / np.ptp(reference, axis=0)
    worst = ACCURACY_OUTPUTS[int(np.argmax(dev))]
    print(f"default tolerance: worst {dev.max():.1e} of the range ({worst})")
    assert np.all(dev < 1e-3), f"worst {worst}: {dev.max():.2e}; {dict(zip(ACCURACY_OUTPUTS, dev))}"


def test_the_fmu_matches_an_independent_implementation_of_eq_1_to_6():
    # tests/python/reference_plant.py: the same equations written afresh in body coordinates and
    # integrated by scipy's Radau at rtol 1e-10, against the FMU at rel_tol 1e-10; multi-sine of
    # all three inputs with a 1.5 ms dead time, 0.4 s. Measured: 4.3e-10 of each output's range at
    # most (v_r). Bound 1e-7: 200 times that, and far below what a planted error gives (the rack's
    # static friction wired to its Coulomb level: 3e-3 of v_r's range; a dead time of 1 ms instead
    # of 1.5 ms: 1.2e-2 of T_sen's).
    from fmpy import read_model_description
    from reference_plant import ReferencePlant
    md = read_model_description(str(cosim.fmu_path("EpsPlant")))
    params = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}
    params["T_t"] = 1.5e-3
    n, h = 400, 1e-3
    inputs = lambda t: tuple(multi_sine(t).values())  # noqa: E731
    ref = ReferencePlant(params).simulate(inputs, h, n)
    p = cosim.plant({"T_t": 1.5e-3, "rel_tol": 1e-10, "solver": 3})
    fmu = []
    for k in range(n):
        p.set_reals(["T_ha", "T_em_ref", "F_r"], list(inputs(k * h)))
        p.step(h)
        fmu.append(p.get("phi_sw", "T_sen", "x_r", "v_r", "omega_ro"))
    p.free()
    dev = np.max(np.abs(np.array(fmu) - ref), axis=0) / np.ptp(ref, axis=0)
    print(f"FMU vs independent implementation: {dev.max():.1e} of the range at most")
    assert np.all(dev < 1e-7), dict(zip(["phi_sw", "T_sen", "x_r", "v_r", "omega_ro"], dev))


@pytest.mark.parametrize("solver", [1, 2, 3])
def test_every_solver_converges_to_the_same_trajectory(solver):
    # ROS2, RODAS3 and RODAS4 at a tight tolerance against RODAS4 at 1e-10: the same physics,
    # whatever the method (a wrong tableau or time derivative would leave a gap). Measured:
    # ROS2 1.8e-6, RODAS3 3.6e-8, RODAS4 4.8e-9 of the range.
    run = multi_sine_run({"solver": solver, "rel_tol": 1e-8 if solver == 1 else 1e-9}, duration=1.0)
    reference = multi_sine_run({"solver": 3, "rel_tol": 1e-10}, duration=1.0)
    dev = np.max(np.abs(run - reference) / np.ptp(reference, axis=0))
    print(f"solver {solver}: {dev:.1e} of the range from RODAS4 at 1e-10")
    assert dev < 2e-5, f"solver {solver}: {dev:.2e}"


@pytest.mark.parametrize("rel_tol,bound", [(1e-5, 1e-3), (1e-8, 1e-6)])
def test_communication_steps_from_10us_to_10ms_agree(rel_tol, bound):
    # The same inputs (held on a 10 ms grid) with 10 ms, 1 ms and 10 us communication steps.
    # Internal steps are error-controlled, so only the forced step boundaries differ and the
    # runs agree to the integrator's global error, which shrinks with rel_tol: measured with the
    # default solver (RODAS4, 2026-12-17) 9.3e-5 of each output's range at 1e-5 and 1.1e-7 at 1e-8;
    # the bounds are ten times that (RODAS3, the default before: 2.8e-3 and 1.1e-6; ROS2, the
    # first release's: 3e-3 and 3.1e-6).
    runs = {h: sampled_run(h, start={"rel_tol": rel_tol}) for h in (10e-3, 1e-3, 1e-5)}
    scale = np.ptp(runs[1e-5], axis=0)
    for h in (10e-3, 1e-3):
        dev = np.max(np.abs(runs[h] - runs[1e-5]), axis=0) / scale
        print(f"rel_tol {rel_tol:g}, h = {h:g} s: {dev.max():.1e} of the range from 10 us steps")
        assert np.all(dev < bound), f"h = {h}: {dev}"


def test_halving_the_step_with_inputs_sampled_each_step():
    # Inputs sampled at every communication point: halving the step from 1 ms to 0.5 ms moves
    # the zero-order hold of the inputs by a quarter of a millisecond; at 5 Hz that is 0.8 % of
    # an amplitude. Bound: 1.5 % of each output's range, and 0.5 ms to 0.25 ms halves it.
    runs = {h: sampled_run(h, start={"rel_tol": 1e-7}, hold=h) for h in (1e-3, 0.5e-3, 0.25e-3)}
    scale = np.ptp(runs[0.25e-3], axis=0)
    coarse = np.max(np.abs(runs[1e-3] - runs[0.5e-3]), axis=0) / scale
    fine = np.max(np.abs(runs[0.5e-3] - runs[0.25e-3]), axis=0) / scale
    assert np.all(coarse < 1.5e-2), coarse
    assert np.all(fine < 0.65 * coarse), (coarse, fine)


def test_no_nan_and_no_blow_up_from_10us_to_10ms():
    for h in (1e-5, 1e-4, 1e-3, 1e-2):
        r = sampled_run(h, duration=1.0)
        assert np.all(np.isfinite(r))
        assert np.max(np.abs(r[:, 0])) < 0.075 + 0.037  # end stop bound, see test_end_stop


def rack_force_response(order, f):
    """Phasor of x_r per 100 N of a sine F_r at f Hz (friction off: a linear plant), from a
    least-squares fit of the last half of the run (sine, cosine, offset and drift)."""
    p = cosim.plant(dict(FRICTIONLESS, model_order=order, rel_tol=1e-7, **NO_STOPS))
    periods = 30 if f > 1 else 4
    h = min(1e-3, 1 / (f * 50))
    ts, xs = [], []
    for k in range(int(round(periods / f / h))):
        t = k * h
        p.set_reals(["F_r"], [100.0 * np.sin(2 * np.pi * f * (t + h / 2))])
        p.step(h)
        ts.append(t + h)
        xs.append(p.get("x_r")[0])
    p.free()
    ts, xs = np.array(ts), np.array(xs)
    m = ts > ts[-1] - periods / 2 / f
    a = np.column_stack([np.sin(2 * np.pi * f * ts[m]), np.cos(2 * np.pi * f * ts[m]), np.ones(m.sum()), ts[m]])
    c = np.linalg.lstsq(a, xs[m], rcond=None)[0]
    return c[0] + 1j * c[1]


def test_reduced_models_agree_at_low_frequency_and_depart_near_the_modes_they_neglect():
    # Relative to the 4-mass model (measured ratios in brackets):
    # 0.5 Hz: all within 1 % (1.000, 1.000, 1.001): the rigid-body motion dominates.
    # 11 Hz (hands-off steering wheel): the 1-mass model, with a rigid column, is off by more
    #   than half (0.12); the 2- and 3-mass models keep the wheel and stay within 25 % (0.91).
    # 97 Hz (ball screw): the 3-mass model, rigid ball screw, is off by 5x or more (0.012).
    # 766 Hz (belt): the 2-mass model, rigid belt, departs several times more than the 3-mass
    #   model does (0.089 against 0.685).
    r = {f: {o: rack_force_response(o, f) for o in (4, 3, 2, 1)} for f in (0.5, 11.0, 97.0, 766.0)}
    ratio = {f: {o: abs(r[f][o] / r[f][4]) for o in (3, 2, 1)} for f in r}
    assert all(abs(ratio[0.5][o] - 1) < 0.01 for o in (3, 2, 1)), ratio[0.5]
    assert ratio[11.0][1] < 0.5 and all(abs(ratio[11.0][o] - 1) < 0.25 for o in (3, 2)), ratio[11.0]
    assert ratio[97.0][3] < 0.2, ratio[97.0]
    assert abs(np.log(ratio[766.0][2])) > 3 * abs(np.log(ratio[766.0][3])), ratio[766.0]


FRICTION_LAWS = {  # body: (Coulomb, static, Stribeck speed, speed at 96 %, viscous) names, ratio to the rack
    "column": (("T_c_sw", "T_s_sw", "omega_s_sw", "omega_96_sw", "b_sw"), 125.66),
    "rack": (("F_c_r", "F_s_r", "v_s_r", "v_96_r", "b_r"), 1.0),
    "nut": (("T_c_ba", "T_s_ba", "omega_s_ba", "omega_96_ba", "b_ba"), 897.6),
    "rotor": (("T_c_ro", "T_s_ro", "omega_s_ro", "omega_96_ro", "b_ro"), 2.75 * 897.6),
}


def friction_law(w, coulomb, static, stribeck, speed_96, viscous):
    """Eq. 4 / 5, written here from the paper."""
    return (coulomb + (static - coulomb) * np.exp(-np.abs(w) / stribeck)) * np.tanh(2.0 * w / speed_96) + viscous * w


@pytest.mark.parametrize("body", list(FRICTION_LAWS))
def test_each_bodys_friction_law_is_eq_4_5_with_its_parameters(body):
    # Rigid chain (model_order 1), every friction off but one body's, with its viscous part
    # raised so that it matters at the speeds reached; no end stop, constant rack mass. A slow
    # motor-torque sine moves the chain through sticking, Stribeck, Coulomb and viscous speeds.
    # Then W_diss grows by that body's friction power only: per 0.2 ms step, dW/h must equal
    # F_b(w) w at the step's mean body speed w from eq. 4-5 and the body's own parameters.
    # Measured: within 5e-4 of each step's power away from the reversals (4 speeds at 96 %: the
    # mean-speed rule's error, which falls with h^2);
    # wiring the static level to the Coulomb level, or dropping the viscous term, is off by
    # 10-60 % at some samples.
    names, ratio = FRICTION_LAWS[body]
    start = {n: 0.0 for law, _ in FRICTION_LAWS.values() for n in (law[0], law[1], law[4])}
    plant = cosim.plant({"model_order": 1, "x_r_max": 100.0, "i_li2": 0.0, "rel_tol": 1e-9})
    defaults = dict(zip(names, plant.get(*names)))
    plant.free()
    law = dict(defaults)
    law[names[4]] = defaults[names[4]] * 20.0
    p = cosim.plant(dict(start, model_order=1, x_r_max=100.0, i_li2=0.0, rel_tol=1e-9, **law))
    h, n = 2e-4, 20000
    speed, work = np.zeros(n + 1), np.zeros(n + 1)
    speed[0], work[0] = p.get("v_r")[0], p.get("W_diss")[0]
    for k in range(n):
        p.set_reals(["T_em_ref"], [3.0 * np.sin(2 * np.pi * 0.5 * k * h)])
        p.step(h)
        speed[k + 1], work[k + 1] = p.get("v_r", "W_diss")
    p.free()
    w = ratio * 0.5 * (speed[1:] + speed[:-1])  # the body's mean speed over each step
    power = np.diff(work) / h
    expected = friction_law(w, *(law[k] for k in names)) * w
    moving = np.abs(w) > 4 * law[names[3]]
    scale = np.max(np.abs(expected))
    assert moving.sum() > 0.5 * n and scale > 0.0
    err = np.max(np.abs(power[moving] - expected[moving]) / np.maximum(np.abs(expected[moving]), 1e-4 * scale))
    print(f"{body}: worst relative deviation {err:.2e} (largest friction power {scale:.1f} W)")
    assert err < 1e-3
    # The regimes were visited: the Stribeck range (w near the Stribeck speed) and the
    # viscous range (the viscous part above a fifth of the Coulomb level).
    stribeck = moving & (np.abs(w) < 3 * law[names[2]])
    assert stribeck.sum() >= 10
    assert np.max(np.abs(w)) * law[names[4]] > 0.2 * law[names[0]]
