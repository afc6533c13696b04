"""The parameter-spread study (validation/spread.py) in small: 4 samples, 2 short scenarios, on a
2-worker Dask LocalCluster and serially: the same figures bit for bit, the percentile table and the
plots written, and a plant that refuses its parameters reported as a row, not a crash."""
import math

import pytest

import spread

SCENARIOS = ["bench_torque_sweep", "parking"]
INVALID = {"m_r": -1.0}


# The study both ways takes about 20 s: every test of it is one xdist group (`make test` runs
# `--dist loadgroup`), on one worker, one after another (conftest's order), so it is computed once.
@pytest.fixture(scope="module")
def both(tmp_path_factory):
    out_serial = tmp_path_factory.mktemp("serial")
    out_dask = tmp_path_factory.mktemp("dask")
    serial = spread.study(4, 3, SCENARIOS, True, "serial", out=out_serial, extra=[INVALID], progress=False)
    dask = spread.study(4, 3, SCENARIOS, True, "dask", workers=2, out=out_dask, extra=[INVALID], progress=False)
    return (serial, out_serial), (dask, out_dask)


@pytest.mark.xdist_group("spread_both")
def test_two_workers_and_serial_give_the_same_table_bit_for_bit(both):
    (_, out_serial), (dask, out_dask) = both
    assert (out_serial / "spread.csv").read_text() == (out_dask / "spread.csv").read_text()
    assert "2 worker(s)" in dask[1]


@pytest.mark.xdist_group("spread_both")
def test_a_refused_sample_is_a_row_with_the_plants_reason(both):
    (serial, _), _ = both
    rows = serial[0]
    bad = [r for r in rows if r["sample"] < 0]
    assert len(bad) == len(SCENARIOS)
    for r in bad:
        assert r["status"] == "refused" and "m_r" in r["reason"], r
        assert math.isnan(r["rms_extended"])
    good = [r for r in rows if r["sample"] >= 0]
    assert len(good) == 4 * len(SCENARIOS) and all(r["status"] == "ok" for r in good)
    assert all(0 < r["rms_extended"] < 1 and 0 < r["rms_paper"] < 1 for r in good)


@pytest.mark.xdist_group("spread_both")
def test_summary_and_plots_are_written(both):
    (_, out), _ = both
    text = (out / "summary.md").read_text()
    for s in SCENARIOS:
        for observer in spread.FIGURES:
            assert f"| {s} | {observer} |" in text
    assert "| P50 | P95 | P99 | max |" in text and "refused" in text
    for name in ["error_distribution.png", "sensitivity.png", "spread.csv"]:
        assert (out / name).stat().st_size > 1000


def test_samples_are_drawn_within_their_tolerances_and_independently_of_order():
    factors = spread.load_tolerances()
    samples = [spread.draw(i, 5, factors) for i in range(200)]
    for f in factors:
        x = [s[f.name] for s in samples]
        assert min(x) >= 1 - f.rel - 1e-12 and max(x) <= 1 + f.rel + 1e-12, f
        assert max(x) - min(x) > f.rel, f  # the spread is used, not a constant
    assert spread.draw(7, 5, factors) == samples[7]
    assert spread.draw(7, 6, factors) != samples[7]


@pytest.mark.xdist_group("spread_both")
def test_a_killed_worker_s_tasks_are_rerun_and_the_table_stays_the_same(both, tmp_path):
    # One of the two worker processes is killed (SIGKILL) after two of the five tasks (a sample
    # each) are done, while each worker runs one; its nanny restarts it and Dask re-runs what it held.
    (_, out_serial), _ = both
    spread.study(4, 3, SCENARIOS, True, "dask", workers=2, out=tmp_path, extra=[INVALID], progress=False,
                 kill_a_worker_after=2)
    assert (tmp_path / "spread.csv").read_text() == (out_serial / "spread.csv").read_text()


# Sample 3 of seed 1, drawn on 2026-12-17 (numpy 2.4.6's PCG64 from default_rng([seed, index]); the
# car's tolerances of issue 23 included): a draw that depends on anything but (seed, index,
# tolerances) changes these.
PINNED = {"ball_screw_stiffness": 0.9917381483614433, "belt_stiffness": 1.012164569633504,
          "column_friction": 0.9735727653444255, "motor_dead_time": 1.1648052883232858,
          "motor_time_constant": 1.134728557349344, "nut_friction": 0.7576357613001671,
          "rack_friction": 1.001592462686757, "rack_mass": 1.0193239166991275, "rotor_friction": 1.0594238572792352,
          "rotor_inertia": 0.9441033637969071, "torsion_bar_stiffness": 0.9847374068130594,
          "vehicle_front_cornering_stiffness": 1.0684173791127982, "vehicle_mass": 0.9787992037472449,
          "vehicle_rear_cornering_stiffness": 0.9903581661429702, "vehicle_trail": 1.0257025461500886,
          "viscous_damping": 1.2068419709964777, "wheel_inertia": 0.9553756143102902,
          # the grip runs' tyre (appended 2026-12-17: the factors above are drawn as before)
          "wheel_tyre_curvature": 0.7021279748784284, "wheel_tyre_shape": 0.9788538059220393,
          "wheel_tyre_trail_shape": 1.0974654448946934}


def test_a_pinned_sample_draws_the_stored_factors_in_this_process_and_in_a_dask_worker():
    import os
    from dask.distributed import Client, LocalCluster
    factors = spread.load_tolerances()
    assert spread.draw(3, 1, factors) == PINNED
    paths = [str(spread.HERE), *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
    os.environ["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0",
                      silence_logs=40) as cluster, Client(cluster) as client:
        assert client.submit(spread.draw, 3, 1, factors, pure=False).result() == PINNED


def test_a_samples_warm_car_starts_from_the_inertia_its_gears_bench_drive_learned():
    # The end-of-line story of learn_inertia: the bench drive learns the rotor side's inertia, the
    # car's learning drive and its warm runs start from it (the car does not learn it). A rotor
    # 10 % heavier than nominal (6.2 % of the rotor side's mass): learned 1.06 on the bench.
    import scenarios as S
    task = {"start": {"J_ro": 1.65e-4}, "vehicle": {}, "short": False}
    spread._WARM.clear()
    bench = spread.warm_starts(task, S.SCENARIOS["bench_torque_sweep"])[""]
    car = spread.warm_starts(task, S.SCENARIOS["car_sine_sweep_70"])
    assert abs(bench["inertia_scale_start"] - 1.062) < 0.01, bench
    for label in ("", "steering"):
        assert car[label]["inertia_scale_start"] == bench["inertia_scale_start"], (label, car[label])
