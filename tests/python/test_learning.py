"""The observer that learns its gear (issue 23), coupled to the plant: on a worn gear it finds the
friction level from nominal and the estimate follows, a learning drive's values carried over
start a run where the drive ended, and straight ahead with sensor noise and the vehicle bus
nothing it learned moves. (The laws themselves: learn.rs's unit tests.)"""
import numpy as np
import pytest

import cosim
import figures as F
import run as R
import scenarios as S


LEARNED = list(S.LEARNED)


def plant(name):
    return R.parameter_set(name, cosim.variable_names("EpsPlant")) if name != "nominal" else {}


def learned_after(sc, duration, **kw):
    final = {}
    rec = S.cosimulate(sc, duration=duration, final=final, **kw)
    return rec, final[""]


def second_half(rec):
    h = len(rec["F_r"]) // 2
    part = {k: rec[k][h:] for k in ("time", "F_r", "F_r_est")}
    return F.error_figures(part, skip=part["time"][0])["rms_rel"]


@pytest.mark.parametrize("gear,scale,within", [("worn_gear", 2.0, 0.10), ("nominal", 1.0, 0.03)])
def test_the_friction_level_is_learned_from_nominal_in_the_car(gear, scale, within):
    # 30 s of the car's sweep from nominal (cold): 1.83 on the worn gear (measured 2026-12-17),
    # 1.98 after the 60 s learning drive (the next test).
    sc = S.SCENARIOS["car_sine_sweep_70"]
    rec, learned = learned_after(sc, 30.0, plant_start=plant(gear))
    assert abs(learned["friction_scale"] - scale) < within * scale, learned
    fixed = S.cosimulate(sc, duration=30.0, plant_start=plant(gear), observer_start={"learn_gear": False})
    if gear == "worn_gear":
        # The calibrated friction is 86 % off there; learning brings the second half below 10 %.
        assert second_half(rec) < 0.10 < 0.5 < second_half(fixed)
    else:
        # On the nominal gear learning costs, but at most 1.5 points (measured 1.85 % against 0.71 %
        # with the calibrated friction, 2026-12-17: the load model's misfit where the rack sticks).
        assert second_half(rec) < second_half(fixed) + 0.015


def test_a_learning_drives_values_start_the_next_run_where_it_ended():
    sc = S.SCENARIOS["car_sine_sweep_70"]
    worn = plant("worn_gear")
    warm = S.warm_start(sc, plant_start=worn)
    assert abs(warm["friction_scale_start"] - 2.0) < 0.1, warm
    rec, learned = learned_after(sc, 6.0, plant_start=worn, observer_start=warm)
    cold = S.cosimulate(sc, duration=6.0, plant_start=worn)
    assert F.error_figures(rec)["rms_rel"] < 0.5 * F.error_figures(cold)["rms_rel"]
    assert abs(learned["friction_scale"] - warm["friction_scale_start"]) < 0.05


def test_a_carried_friction_certainty_holds_the_scale_through_a_lane_change():
    # Population sample 79 of make spread (rack friction +29 %: the lane change's worst warm
    # figure in the spread before, 3.5 %): its learning drive's friction scale carried over with
    # how well the drive knew it. Started from the prior instead, the lane change's few seconds
    # of slow sliding, where the load model is least right, moved the scale from 1.195 to 1.13
    # and the estimate by 26 N (measured 2026-12-18: 3.53 % against 1.03 % carried).
    import spread
    task = next(t for t in spread.tasks_for(80, 1, ["iso3888_dlc_80"], False) if t["sample"] == 79)
    sc = S.SCENARIOS["iso3888_dlc_80"]
    warm = spread.warm_starts(task, sc)[""]
    assert 0.0 < warm["friction_scale_sd_start"] < 0.01, warm
    final = {}
    rec = S.cosimulate(sc, plant_start=task["start"], vehicle=task["vehicle"], observer_start=warm, final=final,
                       also={"prior": dict(warm, friction_scale_sd_start=0.0)})
    carried = F.error_figures(rec)["rms_rel"]
    prior = F.error_figures(dict(rec, F_r_est=rec["F_r_est prior"]))["rms_rel"]
    assert carried < 0.015 and prior > 2.0 * carried, (carried, prior)
    assert abs(final[""]["friction_scale"] - warm["friction_scale_start"]) < 0.01, final[""]
    assert abs(final["prior"]["friction_scale"] - warm["friction_scale_start"]) > 0.03, final["prior"]


def test_a_car_without_its_bus_keeps_its_friction_through_the_sweep():
    # Population sample 64 of make spread, steering-only (no v_x, a_y, omega_z), warm. With x,
    # x^3 and v alone the load model cannot follow the car's response, which lags the steer more
    # as the sweep's frequency rises, and the friction scale took the misfit: 1.009 -> 0.934 over
    # the sweep, the estimate 6.1 %. With a_y's stand-in (the rack position lagged by 0.1 s) it
    # stays within 0.01 of where the drive left it (measured 2026-12-18: 2.65 %).
    import spread
    task = next(t for t in spread.tasks_for(65, 1, ["car_sine_sweep_70"], False) if t["sample"] == 64)
    sc = S.SCENARIOS["car_sine_sweep_70"]
    warm = spread.warm_starts(task, sc)["steering"]
    final = {}
    rec = S.cosimulate(sc, plant_start=task["start"], vehicle=task["vehicle"], observer_start=warm, final=final,
                       vehicle_signals=False)
    assert F.error_figures(rec)["rms_rel"] < 0.035
    assert abs(final[""]["friction_scale"] - warm["friction_scale_start"]) < 0.01, (final[""], warm)


def test_straight_ahead_with_sensor_noise_moves_nothing_learned():
    # 120 s at 100 km/h, the wheel held at the centre: the sensors' noise and quantisation and the
    # bus's noise reach the observer, the rack does not slide. Started warm from a learning drive.
    straight = S.Scenario("straight_100", "Straight ahead at 100 km/h", 120.0, 120.0,
                          lambda d: S.CarRig(100.0, S.hold_straight))
    warm = S.warm_start(S.SCENARIOS["car_sine_sweep_70"])
    rec, learned = learned_after(straight, 120.0, realism=S.Realism(mismatch=False), observer_start=warm)
    for name, start in S.LEARNED.items():
        before, after = warm[start], learned[name]
        assert abs(after - before) <= 0.01 * max(abs(before), 1e-9), (name, before, after)
    assert np.isfinite(rec["F_r_est"]).all()


@pytest.mark.parametrize("j_ro", [1.35e-4, 1.65e-4])
def test_on_the_bench_the_rotor_sides_inertia_is_learned_and_the_estimate_follows(j_ro):
    # Rotor inertia 10 % off (the production tolerance): the rotor side's mass at the rack is
    # 6.2 % off (the nut's share stays). Learned from nominal over the 30 s torque sweep, measured
    # 2026-12-17: 0.938 / 1.061 and 1.6 / 1.45 % against 5.6 / 4.9 % with the inertia not learned.
    sc = S.SCENARIOS["bench_torque_sweep"]
    assert sc.observer_start["learn_inertia"]
    truth = 1.0 + (j_ro - 1.5e-4) / (1.5e-4 + 7e-4 / 2.75 ** 2)
    rec, learned = learned_after(sc, 30.0, plant_start={"J_ro": j_ro})
    assert abs(learned["inertia_scale"] - truth) < 0.01, (truth, learned)
    fixed = S.cosimulate(sc, duration=30.0, plant_start={"J_ro": j_ro}, observer_start={"learn_inertia": False})
    assert F.error_figures(rec)["rms_rel"] < 0.5 * F.error_figures(fixed)["rms_rel"]


def test_on_the_bench_the_learned_load_carries_the_estimate_where_the_rack_sticks():
    # The worn gear (twice the friction) on the bench, warm: where its rack sticks the steering
    # signals cannot tell F_r from friction, and a bench's load is static (a spring and a damper
    # of x and v), which the load model fits: its force is a measurement of F_r there, at the
    # bench's noise (sigma_v_load_bench). Measured 2026-12-18: 2.83 % (issue 23's target 3 %),
    # 10.4 % without the load path (the same run's observer given a noise of 1e6 N), 5.6 % at the
    # car's 300 N.
    sc = S.SCENARIOS["bench_torque_sweep"]
    worn = plant("worn_gear")
    warm = S.warm_start(sc, plant_start=worn)
    rec = S.cosimulate(sc, plant_start=worn, observer_start=warm,
                       also={"no load path": dict(warm, sigma_v_load_bench=1e6)})
    with_load = F.error_figures(rec)["rms_rel"]
    without = F.error_figures(dict(rec, F_r_est=rec["F_r_est no load path"]))["rms_rel"]
    assert with_load < 0.035 and with_load < 0.5 * without, (with_load, without)


def test_a_fit_beyond_its_bounds_is_not_taken_for_the_gears_friction():
    # The bench's force sweep on the nominal gear, its first 12 s: the force sweep's load is no
    # model of x and v, yet the fit is confident (0.65-0.98) from its fifth second to its ninth
    # and puts the friction at its lower bound 0.3 and below (the misfit traded for a negative
    # viscous term). A gear's friction is not a third of its calibration: beyond the bounds the
    # start is used. Measured 2026-12-18: the same as learning off (5.8 N RMS against 5.8 N);
    # with the clamped fit used, 127 N.
    sc = S.SCENARIOS["bench_force_sweep"]
    rec = S.cosimulate(sc, duration=12.0, rig=sc.rig(sc.duration), also={"learning off": {"learn_gear": False}})
    rms = lambda est: float(np.sqrt(np.mean((est[200:] - rec["F_r"][200:]) ** 2)))
    learned, fixed = rms(rec["F_r_est"]), rms(rec["F_r_est learning off"])
    assert learned < 1.2 * fixed + 1.0, (learned, fixed)


def test_in_a_car_the_inertia_is_its_start_value():
    # learn_inertia off (the default): a car's fit takes the tyres' relaxation into the
    # acceleration too, so the bench's value (inertia_scale_start) is used as it is.
    sc = S.SCENARIOS["car_sine_sweep_70"]
    assert not sc.observer_start
    _, learned = learned_after(sc, 6.0, plant_start={"J_ro": 1.65e-4}, observer_start={"inertia_scale_start": 1.06})
    assert learned["inertia_scale"] == 1.06


def test_a_carried_certainty_holds_the_friction_through_steady_sine_steering():
    # validation/steady_sine.py's case (held out of every tuning), 30 s at 1 Hz: learning from
    # nominal takes the friction scale to 0.93 there (the fit's bias on one frequency, docs/
    # observer.md "Steady sine steering"); started with a learning drive's certainty (its SD
    # 0.0035) and the right scale the scale stays within 0.5 % and the estimate within 0.5 points
    # of learning off's (measured 2026-12-18: 1.0001, 0.72 % against 0.53 %).
    import steady_sine as SS
    _, out = SS.run((1.0, "nominal"), duration=30.0, scored_from=10.0)
    (carried, scale), (off, _) = out["carried"], out["off"]
    assert abs(scale - 1.0) < 0.005, out
    assert off < 1.0 and carried < off + 0.5, out
