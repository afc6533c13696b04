"""RackForceObserver: LQE gain against scipy, eq. 8a, recovery of a rack-force step on its own
model, and the coupled bench run with EpsPlant."""
import math

import numpy as np
import pytest
import scipy.linalg as sl

import cosim
import figures as F
import scenarios as S
import error_budget as EB  # its one_mass: J_1m, i_APA, A_d, B_d by scipy's expm, not the FMU's closed form

PAPER = EB.PAPER
GAIN_NAMES = [["L_phi_phi", "L_phi_omega"], ["L_omega_phi", "L_omega_omega"], ["L_F_phi", "L_F_omega"]]
WEIGHTS = ["sigma_w_phi", "sigma_w_omega", "sigma_w_F", "sigma_v_phi", "sigma_v_omega"]


def defaults(slave):
    names = ["m_r", "J_wh", "i_li0", "J_ba", "i_sc", "J_ro", "i_be", "b_1m", "T_s", *WEIGHTS]
    return dict(zip(names, slave.get(*names)))


@pytest.mark.parametrize("weights,angle_only", [
    ({}, False),
    ({"sigma_w_F": 20.0, "sigma_v_omega": 0.3}, False),
    ({"sigma_w_phi": 1e-5, "sigma_w_omega": 0.02, "sigma_w_F": 0.2, "sigma_v_phi": 2e-4, "T_s": 5e-4}, False),
    ({}, True),
])
def test_gain_matches_scipy_riccati(weights, angle_only):
    obs = cosim.observer(dict(weights, angle_only=angle_only, **PAPER))
    o = defaults(obs)
    j, i_apa, ad, _ = EB.one_mass(o)
    c = np.array([[1.0, 0.0, 0.0]]) if angle_only else np.eye(2, 3)
    r = np.diag([o["sigma_v_phi"] ** 2] if angle_only else [o["sigma_v_phi"] ** 2, o["sigma_v_omega"] ** 2])
    q = np.diag([o["sigma_w_phi"] ** 2, o["sigma_w_omega"] ** 2, o["sigma_w_F"] ** 2])
    p = sl.solve_discrete_are(ad.T, c.T, q, r)
    gain = p @ c.T @ np.linalg.inv(c @ p @ c.T + r)
    got = np.array([obs.get(*row) for row in GAIN_NAMES])[:, : c.shape[0]]
    assert np.allclose(got, gain, rtol=1e-9, atol=0), (got, gain)
    if angle_only:
        assert obs.get("L_phi_omega", "L_omega_omega", "L_F_omega") == [0.0, 0.0, 0.0]
    # eq. 8a and 1g
    assert obs.get("J_1m")[0] == pytest.approx(j, rel=1e-12)
    assert obs.get("i_APA")[0] == pytest.approx(i_apa, rel=1e-12)
    # The poles it reports are those of A_d - A_d L C.
    z = np.linalg.eigvals(ad - ad @ gain @ c)
    freqs = np.sort(np.abs(np.log(z.astype(complex))) / (2 * np.pi * o["T_s"]))
    assert np.allclose(obs.get("pole_1", "pole_2", "pole_3"), freqs, rtol=1e-6)
    obs.free()


MODEL2 = ["m_r", "J_wh", "i_li0", "J_ba", "i_sc", "J_ro", "i_be", "c_sc", "b_sc", "c_be", "b_be", "T_s",
          "sigma_w_xm", "sigma_w_vm", "sigma_w_xr", "sigma_w_vr", "sigma_w_Fr", "sigma_w_dFr", "sigma_v_phi_2",
          "sigma_v_omega_2", "beta_Fr", "beta_dFr"]
L2_ROWS = ["xm", "vm", "xr", "vr", "F", "dF"]


def model2(o):
    """The 2-mass model of two_mass.rs written out here from its equations (rack coordinates,
    ball screw and belt in series, the disturbance model's decay rates), frictionless: the
    continuous A of state [x_m, v_m, x, v, F_r, F_r'] and i_APA."""
    i_apa = o["i_be"] * o["i_sc"]
    mm = (o["J_ro"] + o["J_ba"] / o["i_be"] ** 2) * i_apa ** 2
    m2 = o["m_r"] + o["i_li0"] ** 2 * o["J_wh"]
    c_belt = o["c_be"] * o["i_sc"] ** 2
    c = 1.0 / (1.0 / o["c_sc"] + 1.0 / c_belt)
    b = o["b_sc"] * (c / o["c_sc"]) ** 2 + o["b_be"] * o["i_sc"] ** 2 * (c / c_belt) ** 2
    a = np.zeros((6, 6))
    a[0, 1] = a[2, 3] = a[4, 5] = 1.0
    a[1, :4] = [-c / mm, -b / mm, c / mm, b / mm]
    a[3, :5] = [c / m2, b / m2, -c / m2, -b / m2, -1.0 / m2]
    a[4, 4], a[5, 5] = -o["beta_Fr"], -o["beta_dFr"]
    return a, i_apa


@pytest.mark.parametrize("start", [
    {},
    {"sigma_v_phi_2": 2e-4, "sigma_w_Fr": 30.0, "beta_dFr": 4.0},
    {"beta_Fr": 2.0, "sigma_v_phi": 1e-3, "c_sc": 3e7, "T_s": 5e-4},
])
def test_extended_observers_sliding_gain_matches_scipy_riccati(start):
    # The model discretised by scipy's expm and solved by scipy's DARE: the FMU's sliding
    # gains L2_* and poles pole2_*.
    obs = cosim.observer(start)
    o = dict(zip(MODEL2, obs.get(*MODEL2)))
    a, i_apa = model2(o)
    ad = sl.expm(a * o["T_s"])
    cm = np.zeros((2, 6))
    cm[0, 0] = cm[1, 1] = i_apa
    q = np.diag([o[w] ** 2 for w in MODEL2[12:18]])
    r = np.diag([o["sigma_v_phi_2"] ** 2, o["sigma_v_omega_2"] ** 2])
    p = sl.solve_discrete_are(ad.T, cm.T, q, r)
    gain = p @ cm.T @ np.linalg.inv(cm @ p @ cm.T + r)
    got = np.array([obs.get(f"L2_{row}_phi", f"L2_{row}_omega") for row in L2_ROWS])
    assert np.allclose(got, gain, rtol=1e-7, atol=0), (got, gain)
    z = np.linalg.eigvals(ad - ad @ gain @ cm)
    freqs = np.sort(np.abs(np.log(z.astype(complex))) / (2 * np.pi * o["T_s"]))
    assert np.allclose(obs.get(*[f"pole2_{k}" for k in range(1, 7)]), freqs, rtol=1e-6)
    obs.free()


# Every friction and viscous term of the extended observer off: its model is then linear.
# The tests on the observer's own model feed its exact signals with no torque sensor (T_sen 0
# while the rotor turns), which the plausibility checks take for a frozen sensor: they test the
# filter, so the frozen check is off there (frozen_time 0); every other check stays on.
NO_TORQUE_SENSOR = {"frozen_time": 0.0}
FRICTIONLESS = {"F_c_r": 0.0, "F_s_r": 0.0, "b_r": 0.0, "T_c_ba": 0.0, "T_s_ba": 0.0, "b_ba": 0.0,
                "T_c_ro": 0.0, "T_s_ro": 0.0, "b_ro": 0.0, **NO_TORQUE_SENSOR}


@pytest.mark.parametrize("beta_dFr", [None, 0.0])
def test_extended_observers_frequency_response_on_its_own_model_is_the_linear_filters(beta_dFr):
    # The frictionless observer fed by its own model (rotor angle and speed of the 2-mass
    # chain driven by F_r = 500 N sin(2 pi f t), held over each sample): F_r_est after each
    # step is the Kalman predictor's x^-_{k+1}[4], so F_r_est / F_r is the transfer function
    # of the loop [plant; predictor] built here from the FMU's own gain L2_* (the Riccati test
    # above checks that gain on its own). This checks the FMU's time update and output, the
    # decay rates included, against the linear filter at three frequencies, and shows the gain
    # that the rate state's decay (default 15 1/s) takes out of the estimate near 10 Hz. The
    # notch at the gear's mode is off: it is the filter's output, not the predictor's (with it
    # the gain at 5 Hz is 0.0025 dB above, its lead's residue; mode.rs's tests hold it).
    start = {**FRICTIONLESS, "mode_filter": False}
    if beta_dFr is not None:
        start["beta_dFr"] = beta_dFr
    obs = cosim.observer(start)
    o = dict(zip(MODEL2, obs.get(*MODEL2)))
    gain = np.array([obs.get(f"L2_{row}_phi", f"L2_{row}_omega") for row in L2_ROWS])
    a, i_apa = model2(o)
    h = o["T_s"]
    ad = sl.expm(a * h)
    e = sl.expm(np.pad(a[:4, :5], ((0, 1), (0, 0))) * h)  # the chain with F_r held over the sample
    phi, gam = e[:4, :4], e[:4, 4]
    cm = np.zeros((2, 6))
    cm[0, 0] = cm[1, 1] = i_apa
    cp = cm[:, :4]
    loop = np.block([[phi, np.zeros((4, 6))], [ad @ gain @ cp, ad @ (np.eye(6) - gain @ cm)]])
    into = np.concatenate([gam, np.zeros(6)])
    out = loop[8]  # x^-_{k+1}[4]: the predictor's F_r after the step

    def linear(f):
        z = np.exp(2j * np.pi * f * h)
        return out @ np.linalg.solve(z * np.eye(10) - loop, into)

    measured = {}
    for f in (2.0, 5.0, 10.0):
        n = int(round(12 / f / h))
        x = np.zeros(4)
        f_r, est = np.zeros(n), np.zeros(n)
        for k in range(n):
            f_r[k] = 500.0 * math.sin(2 * math.pi * f * k * h)
            obs.set_reals(["T_em", "T_sen", "phi_ro", "omega_ro"], [0.0, 0.0, i_apa * x[0], i_apa * x[1]])
            obs.step(h)
            est[k] = obs.get("F_r_est")[0]
            x = phi @ x + gam * f_r[k]
        # the last six periods, past the transient: one Fourier coefficient each
        basis = np.exp(-2j * np.pi * f * np.arange(n - n // 2) * h)
        measured[f] = (est[n // 2:] @ basis) / (f_r[n // 2:] @ basis)
        want = linear(f)
        assert abs(20 * np.log10(abs(measured[f] / want))) < 2e-3, (f, measured[f], want)
        assert abs(np.degrees(np.angle(measured[f] / want))) < 0.05, (f, measured[f], want)
    obs.free()
    gain_10 = 20 * np.log10(abs(measured[10.0]))
    # Measured once (the defaults of 2026-12-15): +1.11 dB at 10 Hz with the default decay, +1.26 dB
    # with F_r'' = w.
    assert (1.0 < gain_10 < 1.15) if beta_dFr is None else (1.2 < gain_10 < 1.3), gain_10


def test_rack_force_step_on_its_own_model_has_no_steady_state_error():
    # The 1-mass model of the observer (friction and motor lag off), simulated exactly here:
    # F_r steps from 0 to 800 N at 0.1 s while 0.2 N m of motor torque acts.
    start = {"T_c_1m": 0.0, "T_s_1m": 0.0, "tau_em": 0.0, "T_t": 0.0, **PAPER, **NO_TORQUE_SENSOR}
    obs = cosim.observer(start)
    o = defaults(obs)
    _, _, ad, bd = EB.one_mass(o)
    h = o["T_s"]
    slowest = obs.get("pole_1")[0]
    x = np.zeros(3)
    est = []
    for k in range(400):
        t = k * h
        x[2] = 800.0 if t >= 0.1 else 0.0
        obs.set_reals(["T_em", "T_sen", "phi_ro", "omega_ro"], [0.2, 0.0, x[0], x[1]])
        obs.step(h)
        est.append(obs.get("F_r_est")[0])
        x = ad @ x + bd * 0.2
    est = np.array(est)
    t = np.arange(400) * h
    # Settling: within 2 % after 8 time constants of the slowest pole (about 26 ms at the
    # defaults' 48 Hz); exact at the end.
    settle = 0.1 + 8 / (2 * np.pi * slowest)
    assert np.all(np.abs(est[t >= settle] - 800.0) < 16.0), est[t >= settle][:5]
    assert abs(est[-1] - 800.0) < 1e-6 * 800.0
    assert np.all(np.abs(est[t < 0.1]) < 1e-6)  # only rounding: the model here is scipy expm
    obs.free()


def bench(duration=30.0, observer_start=None, **kw):
    """The paper's observer (observer_model 1) on the coupled bench torque sweep."""
    start = dict(PAPER, **(observer_start or {}))
    return S.error_figures(S.cosimulate(S.SCENARIOS["bench_torque_sweep"], duration=duration,
                                        observer_start=start, **kw))


def test_coupled_bench_sweep_tracks_and_friction_compensation_matters():
    # 4-mass plant and observer at nominal parameters, bench torque sweep 0-3 Hz at 0.1 Hz/s,
    # 1 ms. Measured: RMS error 6.0 % of RMS F_r with compensation, 40 % without. The issue's
    # target is 3 %; the rest is the plant's compliance: at every reversal the rack sticks
    # while the rotor winds the ball screw, and the release rings the 97 Hz ball-screw mode,
    # which a rigid 1-mass model takes for rack force. validation/error_budget.py measures it:
    # even an oracle friction compensation leaves 3.24 % at the best weights its search finds. Bound: 7 %.
    with_fc = bench()
    without = bench(observer_start={"friction_compensation": False})
    print(f"RMS error {with_fc['rms_rel']:.4f} with, {without['rms_rel']:.4f} without compensation")
    assert with_fc["rms_rel"] < 0.07, with_fc
    assert without["rms_rel"] > 5 * with_fc["rms_rel"], (with_fc, without)


def test_angle_only_mode_tracks():
    fig = bench(duration=10.0, observer_start={"angle_only": True})
    assert fig["rms_rel"] < 0.10, fig


def test_estimate_converges_as_the_sample_period_shrinks():
    # The same frictionless bench run with T_s = communication step = 1, 0.5, 0.25 ms: the
    # estimate's error falls with the sample period (the weights are per sample, so they are
    # scaled to keep the continuous-time noise intensities).
    nofric = {k: 0.0 for k in ["T_c_sw", "T_s_sw", "F_c_r", "F_s_r", "T_c_ba", "T_s_ba", "T_c_ro", "T_s_ro"]}
    errs = []
    for ts in (1e-3, 0.5e-3, 0.25e-3):
        scale = np.sqrt(ts / 1e-3)
        start = {**PAPER, "T_s": ts, "T_c_1m": 0.0, "T_s_1m": 0.0, "sigma_w_phi": 1e-6 * scale,
                 "sigma_w_omega": 1e-3 * scale, "sigma_w_F": 1.0 * scale}
        errs.append(S.error_figures(S.cosimulate(S.SCENARIOS["bench_torque_sweep"], h=ts, duration=6.0,
                                                 plant_start=nofric, observer_start=start))["rms_rel"])
    assert errs[1] < errs[0] and errs[2] < errs[1], errs


def test_error_budget_replica_reproduces_the_fmu():
    # validation/error_budget.py replays a recorded coupled run through variants of the
    # observer; its numpy/scipy replica must give the FMU's F_r_est sample for sample, and its
    # oracle friction (the plant's own laws at the true body speeds) must be the plant's.
    rec, p = EB.record(4, duration=3.0)
    replica = EB.Replica(p).run(rec)
    scale = np.max(np.abs(rec["F_r"]))
    assert np.max(np.abs(replica - rec["F_r_est"])) < 1e-9 * scale
    # An oracle that ignores the nut and rotor (or a wrong ratio) would miss by > 1e-2 N m.
    rigid_like = EB.dry_friction(rec["omega_ro"], p["T_c_1m"], p["T_s_1m"], p["omega_s_1m"], p["omega_96_1m"])
    moving = np.abs(rec["omega_ro"]) > 50.0
    assert np.max(np.abs(rec["oracle_friction"][moving] - rigid_like[moving])) < 1e-3
    # Away from reversals the plant's friction is the 1-mass law's sum; at a reversal it is not.
    assert np.max(np.abs(rec["oracle_friction"] - rigid_like)) > 0.05


@pytest.mark.parametrize("name", [n for n in S.SCENARIOS if n != "kickback_50"])
def test_extended_observer_beats_the_papers_on_every_short_scenario(name):
    # observer_model 2 (the default) against observer_model 1 on the same coupled run, nominal
    # sensors: the extended observer's RMS error is below the paper's in every scenario (the
    # kickback, whose F_r is a pulse on nothing, is judged by its pulse figures instead).
    sc = S.SCENARIOS[name]
    ext = S.error_figures(S.cosimulate(sc, duration=sc.short_duration))
    paper = S.error_figures(S.cosimulate(sc, duration=sc.short_duration, observer_start=PAPER))
    assert ext["rms_rel"] < paper["rms_rel"], (ext, paper)


def test_extended_observer_recovers_a_rack_force_step_on_a_frictionless_plant():
    # The 4-mass plant without friction on the bench, held by the motor as a spring-damper: a
    # rack-force step of 500 N is recovered within 2.4 % after 0.1 s and 1 % at 0.4 s (measured 1.8 % and 0.7 %: the
    # step rings the bench's 1 Hz mode and the column's 11 Hz mode, which the observer sees only
    # through T_sen, and its rack mass leaves out the linkage's growth with x_r).
    from blocks import MotorLoad
    load = MotorLoad()
    nofric = {k: 0.0 for k in ["T_c_sw", "T_s_sw", "F_c_r", "F_s_r", "T_c_ba", "T_s_ba", "T_c_ro", "T_s_ro"]}
    step = S.Scenario("step", "step", 0.6, 0.6, lambda d: (
        lambda t, y, h: (0.0, load.torque(y["phi_ro"], y["omega_ro"]), 500.0 if t >= 0.2 else 0.0)))
    observer = {k: 0.0 for k in ["F_c_r", "F_s_r", "T_c_ba", "T_s_ba", "T_c_ro", "T_s_ro"]}
    rec = S.cosimulate(step, duration=0.6, plant_start=nofric, observer_start=observer)
    after = rec["time"] >= 0.3
    print("step error after 0.1 s:", np.max(np.abs(rec["F_r_est"][after] - 500.0)), "at the end:", rec["F_r_est"][-1] - 500.0)
    assert np.max(np.abs(rec["F_r_est"][after] - 500.0)) < 12.0, rec["F_r_est"][after][:5]
    assert abs(rec["F_r_est"][-1] - 500.0) < 5.0


def test_the_extended_observers_bench_error_is_the_racks_friction():
    # The error budget's finding (validation/error_budget.py, extended rows): on the bench torque
    # sweep the rack's dry friction is most of the extended observer's error (full length: 2.08 %
    # nominal, 0.49 % without it, 0.28 % without any dry friction). Short run here.
    rows = dict(EB.extended_rows("bench_torque_sweep", 6.0)[:4])
    nominal = rows["nominal: 4-mass plant, observer on nominal parameters"]
    floor = rows["no dry friction anywhere (plant and observer): the linear estimator's floor"]
    without_rack = rows["without the rack's dry friction (plant and observer)"]
    assert floor < without_rack < 0.5 * nominal, rows


def test_the_stick_noise_keeps_the_sliding_gain_and_quiets_the_estimate_at_standstill():
    # sigma_v_stick adds the friction linearisation's uncertainty where the friction is steep:
    # sliding gains untouched; at standstill with the quantised sensors (the rack in its
    # steepest friction) the estimate is quieter than without it (measured once, 2026-12-15:
    # 0.60 N against 0.98 N).
    names = [f"L2_{row}_{m}" for row in L2_ROWS for m in ("phi", "omega")]
    gains = {}
    for stick in (0.0, 2e-4):
        obs = cosim.observer({"sigma_v_stick": stick})
        gains[stick] = obs.get(*names)
        obs.free()
    assert gains[0.0] == gains[2e-4]
    noise = {}
    sc = S.ESTIMATE_RUNS["standstill"]
    for stick in (0.0, 2e-4):
        rec = S.cosimulate(sc, duration=sc.short_duration, observer_start={"sigma_v_stick": stick}, realism=S.Realism())
        noise[stick] = F.estimate_noise(rec)
    assert noise[2e-4] < 0.75 * noise[0.0], noise
