"""The gear's own mode notched out of the estimate (`mode_filter`, rfo-core/src/mode.rs): where the
rack slides slowly on its falling friction the rotor side rings against the rack side on the ball
screw and belt, and the estimate with it. The notch must find that mode (the worn gear's is not
the model's), take the ring out of the estimate, and leave what the estimate tells below it as
it was. (The filter's laws: mode.rs's unit tests.)"""
import math

import numpy as np

import cosim
import figures as F
import run as R
import scenarios as S

OFF = {"mode_filter": False}
BAND = (50.0, 120.0)  # Hz: where a ring is (the worn gear's mode 74 Hz, the nominal's 95)


def mode_hz(p: dict) -> float:
    """The 2-mass mode from the plant's parameters, computed here on its own: rotor, belt and
    nut at the rack against rack and wheels, on the ball screw and the belt in series."""
    i_sc, i_be = p["i_sc"], p["i_be"]
    i_apa = i_sc * i_be
    c_s = 1.0 / (1.0 / p["c_sc"] + 1.0 / (p["c_be"] * i_sc ** 2))
    m_m = (p["J_ro"] + p["J_ba"] / i_be ** 2) * i_apa ** 2
    m_2 = p["m_r"] + p["i_li0"] ** 2 * p["J_wh"]
    return math.sqrt(c_s * (1.0 / m_m + 1.0 / m_2)) / (2.0 * math.pi)


def plant_values(start: dict) -> dict:
    names = ("i_sc", "i_be", "c_sc", "c_be", "J_ro", "J_ba", "m_r", "i_li0", "J_wh")
    nominal = {v.name: float(v.start) for v in cosim._extracted(cosim.fmu_path("EpsPlant"))[0].modelVariables
               if v.name in names}
    return {**nominal, **{k: v for k, v in start.items() if k in names}}


def coupled(sc, duration, **kw):
    """The run with the filter (the default) and an observer without it on the same signals:
    time, F_r, both estimates and the tracked frequency."""
    out = {k: [] for k in ("time", "F_r", "F_r_est", "F_r_est off", "mode_frequency")}
    for t, u, _, f_est, _, rig, _ in S.steps(sc, duration=duration, also={"off": dict(kw.pop("off_start", {}), **OFF)},
                                             record=("mode_frequency",), **kw):
        out["time"].append(t)
        out["F_r"].append(u[2])
        out["F_r_est"].append(f_est)
        out["F_r_est off"].append(rig.recorded["F_r_est off"])
        out["mode_frequency"].append(rig.recorded["observed"]["mode_frequency"])
    return {k: np.array(v) for k, v in out.items()}


def band_rms(error, h=1e-3, band=BAND):
    spectrum = np.fft.rfft(error)
    f = np.fft.rfftfreq(len(error), h)
    inside = (f >= band[0]) & (f < band[1])
    return math.sqrt(2.0 * np.sum(np.abs(spectrum[inside]) ** 2)) / len(error)


def test_the_worn_gears_ring_is_found_at_its_own_mode_and_taken_out():
    # The worn gear in the car, 8 s of the sweep: the ring where the rack slides slowly (2-8 s).
    # Cold (from the model's mode) the notch must find the gear's own; warm (after the 60 s
    # drive, its friction and mode carried over) the whole error must fall. Measured
    # 2026-12-18: tracked 73.7 Hz (the plant's mode 73.8, the model's 95.3); within 10 Hz of the
    # mode the error 31 -> 8 N cold; warm over the full 30 s 15.6 -> 8.0 %.
    worn = R.parameter_set("worn_gear", cosim.variable_names("EpsPlant"))
    sc = S.SCENARIOS["car_sine_sweep_70"]
    truth, model = mode_hz(plant_values(worn)), mode_hz(plant_values({}))
    assert abs(model - 95.3) < 0.5 and abs(truth - 73.8) < 0.5, (model, truth)
    cold = coupled(sc, 8.0, plant_start=worn)
    assert abs(cold["mode_frequency"][-1] - truth) < 0.03 * truth, (cold["mode_frequency"][-1], truth)
    keep = cold["time"] > 1.0
    ring = (truth - 10.0, truth + 10.0)
    with_notch = band_rms((cold["F_r_est"] - cold["F_r"])[keep], band=ring)
    without = band_rms((cold["F_r_est off"] - cold["F_r"])[keep], band=ring)
    assert with_notch < 0.4 * without, (with_notch, without)
    start = S.warm_start(sc, plant_start=worn)
    # The drive ends on the ring's own frequency, 71.5 Hz: a limit cycle's, a little below
    # the linear mode.
    assert abs(start["mode_frequency_start"] - truth) < 0.05 * truth, start
    warm = coupled(sc, 8.0, plant_start=worn, observer_start=start, off_start=start)
    rms = {k: F.error_figures({"time": warm["time"], "F_r": warm["F_r"], "F_r_est": warm[k]})["rms_rel"]
           for k in ("F_r_est", "F_r_est off")}
    assert rms["F_r_est"] < 0.75 * rms["F_r_est off"], rms


def test_below_the_mode_the_estimate_is_what_it_was_and_the_frequency_the_models():
    # The nominal gear, bench and car: no ring, so the notch stays at the model's mode, and the
    # lead keeps the estimate's phase below it: worse by at most 0.05 points than the estimate
    # without the filter (measured 2026-12-18 at full length: bench 1.41 / 1.46 %, car 0.905 /
    # 0.903 %; the short runs here 1.84 / 1.89 %).
    model = mode_hz(plant_values({}))
    for name in ("bench_torque_sweep", "car_sine_sweep_70"):
        sc = S.SCENARIOS[name]
        rec = coupled(sc, sc.short_duration)
        assert abs(rec["mode_frequency"][-1] - model) < 0.03 * model, (name, rec["mode_frequency"][-1])
        rms = {k: F.error_figures({"time": rec["time"], "F_r": rec["F_r"], "F_r_est": rec[k]})["rms_rel"]
               for k in ("F_r_est", "F_r_est off")}
        assert rms["F_r_est"] < rms["F_r_est off"] + 5e-4, (name, rms)


def test_off_it_tells_no_frequency_and_the_papers_observer_has_none():
    sc = S.SCENARIOS["bench_torque_sweep"]
    for start in (OFF, R.PAPER):
        out = []
        for _, _, _, _, _, rig, _ in S.steps(sc, duration=0.5, observer_start=start, record=("mode_frequency",)):
            out.append(rig.recorded["observed"]["mode_frequency"])
        assert max(out) == 0.0, start


def series_stiffness(p: dict) -> float:
    return 1.0 / (1.0 / p["c_sc"] + 1.0 / (p["c_be"] * p["i_sc"] ** 2))


def test_the_worn_gears_stiffness_is_read_from_its_mode_and_a_design_for_it_follows_the_gear():
    # The bench's torque sweep on the worn gear, cold: once the gear rings (from about 12 s) the
    # stiffness its mode says is within 8 % of the truth (measured 2026-12-18: 0.598-0.639 from
    # 20 s on, the truth 0.600). A run designed for that stiffness (stiffness_scale_start, what a
    # later run starts from) follows the gear: 31.7 % with the model's stiffness, 8.8 % with 0.62
    # (full length, friction learned).
    worn = R.parameter_set("worn_gear", cosim.variable_names("EpsPlant"))
    truth = series_stiffness(plant_values(worn)) / series_stiffness(plant_values({}))
    assert abs(truth - 0.600) < 0.005, truth
    sc = S.SCENARIOS["bench_torque_sweep"]
    out = []
    for _, _, _, _, _, rig, _ in S.steps(sc, duration=30.0, plant_start=worn, record=("stiffness_scale",)):
        out.append(rig.recorded["observed"]["stiffness_scale"])
    late = np.array(out[20000:])
    assert np.all(np.abs(late - truth) < 0.08 * truth), (late.min(), late.max(), truth)
    start = {"friction_scale_start": 2.0}
    errors = {}
    for scale in (1.0, 0.61):
        rec = S.cosimulate(sc, duration=30.0, plant_start=worn, observer_start=dict(start, stiffness_scale_start=scale))
        errors[scale] = F.error_figures(rec)["rms_rel"]
    assert errors[0.61] < 0.5 * errors[1.0], errors


def test_within_its_tolerance_the_gears_stiffness_is_the_models():
    # The ring tells the stiffness to some 5-10 % (a limit cycle's frequency), so nothing within
    # 10 % of the model's is taken: on the nominal gear stiffness_scale stays 1.
    for name in ("bench_torque_sweep", "car_sine_sweep_70"):
        sc = S.SCENARIOS[name]
        out = []
        for _, _, _, _, _, rig, _ in S.steps(sc, duration=sc.short_duration, record=("stiffness_scale",)):
            out.append(rig.recorded["observed"]["stiffness_scale"])
        assert max(out) == min(out) == 1.0, (name, min(out), max(out))
