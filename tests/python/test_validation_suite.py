"""The validation master: every scenario in short form with a stated error bound, its outputs,
and clear errors for misuse of the command line."""
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import figures as F
import scenarios as S
import stability as ST
from blocks import EcuAssist

ROOT = Path(__file__).resolve().parents[2]
RUN = [sys.executable, str(ROOT / "validation" / "run.py")]
PLANT = ST.plant_parameters()

SHORT = json.loads((Path(__file__).parent / "short_runs.json").read_text())
# Bound on the RMS error of each short form (fraction of RMS F_r, nominal sensors): the figure
# measured when the observer last changed (short_runs.json, `validation/run.py all --short`),
# plus 30 %. A regression of the estimate by a third crosses it; the rounding of a changed
# integrator or master does not.
MARGIN = 1.3


@pytest.mark.parametrize("name", [n for n in S.SCENARIOS if n != "kickback_50"])
def test_short_scenario_error_stays_below_its_bound(name):
    sc = S.SCENARIOS[name]
    fig = F.all_figures(S.cosimulate(sc, duration=sc.short_duration))
    print(f"{name}: RMS error {fig['rms_rel']:.4f} of RMS F_r {fig['rms_F_r']:.0f} N")
    assert all_finite(fig), fig
    assert fig["rms_F_r"] > 100.0
    assert fig["rms_rel"] < MARGIN * SHORT[name]["rms_rel"], fig


def all_finite(fig):
    """Every figure is finite, but for the reversal window's error where a run has no reversal."""
    skip = {"rms_rel_reversals"} if fig["reversals"] == 0 else set()
    return all(np.isfinite(v) for k, v in fig.items() if k not in skip)


def car_run(name, **kw):
    sc = S.SCENARIOS[name]
    rig = sc.rig(sc.short_duration)
    for key, value in kw.items():
        setattr(rig, key, value)
    rec = S.cosimulate(sc, duration=sc.short_duration, rig=rig)
    return rec, F.all_figures(rec, sc.special, getattr(rig, "pulse", None))


@pytest.mark.parametrize("name", [s.name for s in S.car_scenarios()])
def test_car_scenarios_show_no_sustained_oscillation(name):
    # The time-domain criterion: below 3 % of T_sen's spectral power above 5 Hz; for the
    # kickback, T_sen settles instead: from 0.5 s after the pulse on, its deviation from the
    # value it settles at stays below 10 % of its peak (the settled value, the torsion bar held
    # twisted by the rack's static friction, is reported beside it in the summary).
    rec, fig = car_run(name)
    assert all_finite(fig), fig
    if name == "kickback_50":
        assert fig["T_sen_decay"] < 0.10, fig
        # The estimate sees the pulse at most 15 ms late. The extended observer overshoots a
        # 20 ms pulse (measured 2217 N for 1484 N: its rate state follows the fast rise and
        # overshoots; the paper's observer, 1507 N); the bound is the measured peak plus 10 %
        # of the pulse, so a worse overshoot fails.
        assert 0.9 * fig["pulse_peak_true"] < fig["pulse_peak_est"] < 1.6 * fig["pulse_peak_true"], fig
        assert 0.0 <= fig["pulse_delay"] <= 0.015, fig
    else:
        assert fig["T_sen_hf_share"] < 0.03, fig


def test_the_bare_boost_curve_oscillates_at_standstill_and_the_ecu_does_not():
    # Without the ECU's compensation the parking loop is a limit cycle near 16 Hz (the first
    # release's parking run: 91 % of T_sen's power above 5 Hz, +-35 N m).
    _, bare = car_run("parking", ecu=EcuAssist.boost_only())
    _, ecu = car_run("parking")
    assert bare["T_sen_hf_share"] > 0.5 and bare["T_sen_peak"] > 20.0, bare
    assert ecu["T_sen_hf_share"] < 0.03 and ecu["T_sen_peak"] < 8.0, ecu


@pytest.mark.parametrize("name,band", [("parking", (3.0, 8.0)), ("iso13674_weave_100", (1.0, 3.0))])
def test_driver_torque_lies_in_the_band_of_real_cars(name, band):
    _, fig = car_run(name)
    assert band[0] <= fig["T_sen_peak"] <= band[1], fig


def test_grip_loss_shows_in_the_estimate():
    # Ramp steer on mu 0.3: the true rack force peaks and falls while the angle still grows;
    # the estimate must show the same peak (within 5 %), within 20 ms of it (the top is flat, so
    # the estimate's maximum may fall a few ms early), and fall too.
    rec, fig = car_run("ramp_steer_low_mu_80")
    assert fig["F_fall_after_peak"] > 0.2 * abs(fig["F_peak_true"]), fig
    assert abs(fig["F_peak_est"] - fig["F_peak_true"]) < 0.05 * abs(fig["F_peak_true"]), fig
    assert abs(fig["peak_delay"]) <= 0.02, fig
    assert abs(rec["F_r_est"][-1]) < abs(fig["F_peak_est"]) - 0.15 * abs(fig["F_peak_true"])


def test_end_stop_force_is_what_the_estimate_sees_there():
    # In the end stop the stop's force acts on the rack beside F_r: the estimate follows the
    # sum (within 2 % of RMS F_r), not F_r alone (off by more than 4 %).
    _, fig = car_run("parking_end_stop")
    assert fig["t_in_stop"] > 1.0 and fig["F_stop_max"] > 200.0, fig
    assert fig["rms_rel_in_stop_vs_total"] < 0.02 < 0.04 < fig["rms_rel_in_stop"], fig


@pytest.mark.parametrize("name", [s.name for s in S.car_scenarios()])
def test_assist_loop_margins_of_the_linearised_chain(name):
    # Margins from the linearised chain (validation/stability.py: the plant's parameters read
    # from the FMU, driver robot, rack load at two stiffnesses, motor dead time and lag, the
    # ECU's filters and hold) at each operating point of the scenario.
    for t, k, m in ST.scenario_margins(S.SCENARIOS[name], PLANT):
        assert m["gain_margin_db"] >= ST.GAIN_MARGIN_DB, (name, t, k, m)
        assert m["phase_margin_deg"] >= ST.PHASE_MARGIN_DEG, (name, t, k, m)
        assert m["gain_reduction_margin_db"] >= ST.GAIN_MARGIN_DB, (name, t, k, m)


def test_measured_loop_gain_through_the_fmu_matches_the_linearised_chain():
    # Parking at 1 s (rack sliding at about 25 mm/s, the highest assist gain): the loop gain
    # measured through the plant FMU (state save and restore, a pulse on the motor command)
    # agrees with the linear model within 0.5 dB and 3 deg from 10 to 120 Hz (measured: 0.02 dB,
    # 0.2 deg near the crossover), and so do the margins (GM 6 dB, PM 30 deg required).
    sc = S.SCENARIOS["parking"]
    f, measured = ST.measured_loop(sc, 1.0)
    model = ST.linear_loop(ST.operating_point(sc, 1.0), f, PLANT, 0.0)
    band = (f >= 10.0) & (f <= 120.0)
    db = 20 * np.log10(np.abs(measured[band]) / np.abs(model[band]))
    deg = np.degrees(np.angle(measured[band] / model[band]))
    assert np.max(np.abs(db)) < 0.5 and np.max(np.abs(deg)) < 3.0, (np.max(np.abs(db)), np.max(np.abs(deg)))
    m = ST.margins(f, measured)
    assert m["gain_margin_db"] >= ST.GAIN_MARGIN_DB and m["phase_margin_deg"] >= ST.PHASE_MARGIN_DEG, m
    # A smaller pulse gives the same response: the measurement is linear here.
    f2, small = ST.measured_loop(sc, 1.0, pulse=0.005)
    assert np.max(np.abs(small[band] / measured[band] - 1.0)) < 0.02


def test_validation_tables_come_from_these_sources():
    # A staleness check: the tables of docs/validation.md, docs/observer.md and the README were
    # written (`make demo`) from the sources as they are now. The fingerprint covers the Rust of
    # both FMUs and the harness (validation/sources.py); `make docs-check` reruns everything.
    import sources
    recorded = sources.recorded()
    assert recorded is not None, "docs/data/validation-sources.txt is missing: run `make demo`"
    assert recorded == sources.fingerprint(), (
        "the validation's sources changed since the tables were written: run `make demo` "
        "(validation/run.py all --write-docs) and commit the tables with the change")


def test_the_fingerprint_sees_a_change_in_the_observer(tmp_path):
    # The fingerprint must move when the code behind a figure does (a copy of the tree, one byte of
    # the observer's core or the FMU's observer changed).
    import shutil
    import sources
    for p in sources.files():
        dst = tmp_path / p.relative_to(ROOT)
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(p, dst)
    before = sources.fingerprint(tmp_path)
    target = next(p for p in sources.files(tmp_path) if "rack_force_observer" in p.as_posix() or "rfo-core" in p.as_posix())
    target.write_text(target.read_text() + "\n")
    assert sources.fingerprint(tmp_path) != before, target


def test_the_fingerprint_reads_the_manifest_and_lock_file_for_what_decides_a_figure(tmp_path):
    # Cargo.toml and Cargo.lock count in part (sources.contents): a tool's change stales no table,
    # a change to how the FMUs are built or what they link does.
    import re
    import sources
    manifest, lock = (ROOT / "Cargo.toml").read_text(), (ROOT / "Cargo.lock").read_text()

    def fingerprint(m: str, lk: str) -> str:
        (tmp_path / "Cargo.toml").write_text(m)
        (tmp_path / "Cargo.lock").write_text(lk)
        return sources.fingerprint(tmp_path, ("Cargo.toml", "Cargo.lock"))

    before = fingerprint(manifest, lock)
    assert before == fingerprint(manifest + "\n# a comment\n", lock)
    tool_package = '\n[[package]]\nname = "a-tool"\nversion = "0.1.0"\ndependencies = [\n "serde",\n]\n'
    same = {
        "a new workspace member": manifest.replace('members = [".",', 'members = [".", "tools/new",'),
        "the tools' profile": manifest.replace("[profile.tools]", "[profile.tools]\nincremental = true"),
        "a dev profile": manifest + "\n[profile.dev]\nopt-level = 1\n",
    }
    for what, m in same.items():
        assert m != manifest and fingerprint(m, lock) == before, what
    assert fingerprint(manifest, lock + tool_package) == before, "a package only a tool reaches"
    nalgebra = re.search(r'name = "nalgebra"\nversion = "([^"]+)"', lock)
    moved = {
        "the release profile": (manifest.replace("[profile.release]", "[profile.release]\ndebug = 1"), lock),
        "the FMU crate's dependencies": (manifest.replace('libc = "0.2"', 'libc = "0.2.100"'), lock),
        "a feature": (manifest.replace("panic-probe = []", "panic-probe = []\nextra = []"), lock),
        "nalgebra's locked version": (manifest, lock.replace(nalgebra.group(0),
                                                              nalgebra.group(0).replace(nalgebra.group(1), "0.0.1"))),
    }
    for what, (m, lk) in moved.items():
        assert (m, lk) != (manifest, lock) and fingerprint(m, lk) != before, what


def test_the_fingerprint_covers_every_module_run_py_imports():
    import sources
    local, uncovered = sources.uncovered_imports("run")
    assert local and not uncovered, sorted(uncovered)


@pytest.mark.skipif(os.environ.get("EPS_DOCS_RERUN") != "1",
                    reason="the full rerun (about 4 min) is `make docs-check`; make test checks the fingerprint")
def test_readme_validation_tables_are_current():
    # A staleness check, not a test of correctness: the tables of docs/validation.md and the
    # README's headline table are `validation/run.py all` (full length, every case) verbatim; this
    # reruns it (about 4 min on two cores) and fails when any differs.
    out = subprocess.run([*RUN, "all", "--check-docs", "--out", str(ROOT / "target" / "readme-check")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]


def test_run_writes_plots_csv_and_summary(tmp_path):
    out = subprocess.run([*RUN, "iso7401_step_80", "--short", "--out", str(tmp_path)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    for f in ["iso7401_step_80.png", "iso7401_step_80_in.csv", "iso7401_step_80_out.csv", "summary.md"]:
        assert (tmp_path / f).stat().st_size > 0, f
    header = (tmp_path / "iso7401_step_80_out.csv").read_text().splitlines()[0]
    assert header.startswith("time,") and "F_r_est" in header
    assert "| iso7401_step_80 | nominal |" in (tmp_path / "summary.md").read_text()
    assert "results in" in out.stdout


def test_bode_plot_of_the_force_sweep(tmp_path):
    out = subprocess.run([*RUN, "bench_force_sweep", "--short", "--no-realism", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "bench_force_sweep_bode.png").stat().st_size > 0


@pytest.mark.parametrize("args,message", [
    (["no_such_scenario"], "invalid choice: 'no_such_scenario'"),
    (["parking", "--step", "-1"], "--step -1.0 must be in"),
    (["parking", "--bogus"], "unrecognized arguments: --bogus"),
    (["parking", "--fmu-dir", "/nonexistent"], "not found (build the FMUs"),
])
def test_bad_command_lines_give_a_clear_message_and_no_traceback(args, message, tmp_path):
    out = subprocess.run([*RUN, *args, "--out", str(tmp_path)], capture_output=True, text=True)
    assert out.returncode != 0
    assert message in out.stderr, out.stderr
    assert "Traceback" not in out.stderr


def test_help_lists_the_scenarios():
    out = subprocess.run([*RUN, "--help"], capture_output=True, text=True)
    assert out.returncode == 0
    for name in S.SCENARIOS:
        assert name in out.stdout


def linear_modes():
    """Undamped modes (Hz) of the linearised 4-mass chain at x_r = 0 with the motor working as
    the bench's spring (90 kN/m at the rack), from the generalised eigenproblem K v = w^2 M v."""
    import scipy.linalg as sl
    i_pi, i_sc, i_be = 125.66, 897.6, 2.75
    m = np.diag([0.04, 5.0 + 8.6 ** 2 * 2.0, 7e-4, 1.5e-4])
    k = np.zeros((4, 4))
    for a, b, alpha_a, alpha_b, c in [(0, 1, 1.0, -i_pi, 143.0), (2, 1, 1 / i_sc, -1.0, 5e7), (3, 2, 1 / i_be, -1.0, 1e4)]:
        alpha = np.zeros(4)
        alpha[a], alpha[b] = alpha_a, alpha_b
        k += c * np.outer(alpha, alpha)
    k[3, 3] += 9.0e4 / (i_be * i_sc) ** 2
    return np.sqrt(sl.eigh(k, m, eigvals_only=True)) / (2 * np.pi)


def test_bode_of_the_force_sweep_finds_the_linear_model_resonances():
    # Friction off (a linear plant), rack-force sweep 0-15 Hz in 60 s. The linearised model
    # puts the modes at 1.00 Hz (rigid body on the motor-load spring) and 11.0 Hz (hands-off
    # steering wheel); the sweep's peaks of |x_r/F_r| and |T_sen/F_r| must lie within one
    # analysis band (0.05 Hz wide) plus 3 %. The motor lag shifts the first mode slightly.
    import run as R
    modes = linear_modes()
    nofric = {k: 0.0 for k in ["T_c_sw", "T_s_sw", "F_c_r", "F_s_r", "T_c_ba", "T_s_ba", "T_c_ro", "T_s_ro"]}
    rec = S.cosimulate(S.SCENARIOS["bench_force_sweep"], duration=60.0, plant_start=nofric)
    for name, mode, lo, hi in [("x_r", modes[0], 0.5, 2.0), ("T_sen", modes[1], 8.0, 14.0)]:
        fr, mag = R.frequency_response(rec, name, lo=lo, hi=hi, n=int((hi - lo) / 0.05) + 1)
        peak = fr[np.nanargmax(mag)]
        assert abs(peak - mode) < 0.05 + 0.03 * mode, (name, peak, mode)
    assert abs(modes[2] - 97) < 1 and abs(modes[3] - 766) < 2  # as parameter-sources.md states


def test_the_estimates_frequency_response_recovers_a_known_delay_and_gain():
    """The measurement behind the frequency-response table (figures.estimate_response on the
    exponential 0.2-30 Hz sweep of `bench_force_sweep_30`), on a signal with a known answer: an
    'estimate' that is F_r scaled by 1.12 (+0.98 dB) and delayed by 4 ms (-1.44 deg per Hz), with
    30 N of white noise. The merged bands hold to 0.1 dB and 0.5 deg (the worst at the sweep's
    ends); a flipped cross-spectrum, or the estimate's auto-spectrum in the denominator, fails."""
    from blocks import LogSweep
    h, duration, delay = 1e-3, 60.0, 4
    sweep = LogSweep(750.0, 0.2, 30.0, duration)
    t = np.arange(int(duration / h) + 1) * h
    f_r = np.array([sweep(x) for x in t])
    noise = 30.0 * np.random.default_rng(3).standard_normal(len(t))
    est = 1.12 * np.concatenate([np.zeros(delay), f_r[:-delay]]) + noise
    freqs, ratio = F.estimate_response({"time": t, "F_r": f_r, "F_r_est": est})
    gain = 20 * np.log10(np.abs(ratio))
    phase = np.degrees(np.unwrap(np.angle(ratio)))
    assert freqs[0] < 0.3 and freqs[-1] > 25.0
    assert np.max(np.abs(gain - 20 * np.log10(1.12))) < 0.1, gain
    assert np.max(np.abs(phase + 360.0 * freqs * delay * h)) < 0.5, phase
    figs = F.response_figures(freqs, ratio)
    assert abs(figs["phase_10"] + 14.4) < 0.5 and figs["bandwidth_3db"] == freqs[-1]


def test_the_tuning_replay_reproduces_the_coupled_estimate_and_sees_a_parameter():
    # validation/tuning.py searches weights on replays of recorded observer inputs; its figures
    # speak for the coupled runs only if a replay with the defaults is the coupled F_r_est bit
    # for bit, and a replay with another parameter is not.
    import tuning
    for realism in (False, True):
        rec = tuning.record("bench_torque_sweep", realism, 1.0)
        same = tuning.replay(rec, {})
        assert np.array_equal(same, rec["F_r_est"])
        other = tuning.replay(rec, {"sigma_w_Fr": 30.0})
        assert not np.array_equal(other, same)
    # A parameter the FMU refuses is an infinite error, not an exception.
    assert tuning.rms_error(rec, tuning.replay(rec, {"c_sc": -1.0})) == float("inf")


def test_the_tuning_objectives_weigh_the_cases_they_name():
    import tuning
    start = [c[2] * 0.5 for c in tuning.CASES]  # every case at half its target
    worst_nominal = [f * 1.5 if not c[1] and c[0] == "parking" else f for f, c in zip(start, tuning.CASES)]
    assert tuning.score(worst_nominal, "nominal") == 0.75
    assert tuning.score(worst_nominal, "realism") == 0.5
    assert tuning.score(worst_nominal, "both") == 1.25
    # guarded: the nominal worst while no sensors + mismatch case is more than GUARD worse than
    # at the start; a case 5 % worse adds ten times its excess.
    assert tuning.score(worst_nominal, "guarded", start) == 0.75
    for group in (True, tuning.SENSORS_ONLY):
        worse = [f * 1.05 if c[1] is group and c[0] == "iso3888_dlc_80" else f
                 for f, c in zip(worst_nominal, tuning.CASES)]
        assert abs(tuning.score(worse, "guarded", start) - (0.75 + 10 * (0.05 - tuning.GUARD))) < 1e-12, group
    # the sensors-only cases are guarded but not part of the realism objective's worst
    assert tuning.score(worse, "realism") == 0.5
    better = [f * 0.9 if c[1] else f for f, c in zip(worst_nominal, tuning.CASES)]
    assert tuning.score(better, "guarded", start) == 0.75
    assert {c[1] for c in tuning.CASES} == {False, True, tuning.SENSORS_ONLY}


def steady_gain(block, f, ts=1e-3, cycles=12):
    """Amplitude and phase of a block's steady-state response to a unit sine at f Hz, from a
    sampled run (the block as it runs, not its frequency-response formula)."""
    n = int(round(cycles / f / ts))
    t = np.arange(n) * ts
    y = np.array([block(math.sin(2 * math.pi * f * x)) for x in t])
    keep = t >= t[-1] - 4 / f  # the last four periods
    basis = np.exp(-1j * 2 * np.pi * f * t[keep])
    return 2j * np.mean(y[keep] * basis)  # complex gain against sin


def test_the_ecus_damping_and_filters_are_the_documented_ones():
    # blocks.EcuAssist documents: active damping of 1e-3 N m s/rad at standstill rising to
    # 3e-3 at speed, through a 20 Hz low-pass on the rotor speed; the torque-sensor path a
    # third through a lead (zero 8 Hz, pole 150 Hz, low-pass 120 Hz) and two thirds through a
    # 1.5 Hz low-pass, unity at DC. Measured on the ECU's own samples (T_sen in the dead band
    # for the damping), against those analog filters.
    for speed, d in ((0.0, 1.0e-3), (300.0, 3.0e-3)):
        ecu = EcuAssist()
        slow = steady_gain(lambda w: ecu.command(0.0, w, speed), 0.2)
        assert abs(slow + d) < 0.01 * d, (speed, slow, d)  # -d N m per rad/s, its phase 0
        ecu = EcuAssist()
        corner = steady_gain(lambda w: ecu.command(0.0, w, speed), 20.0)
        assert abs(abs(corner) / d - 1 / math.sqrt(2)) < 0.05, (speed, abs(corner) / d)
    analog = lambda f: (1 / 3 * (1 + 1j * f / 8.0) / ((1 + 1j * f / 150.0) * (1 + 1j * f / 120.0))  # noqa: E731
                        + 2 / 3 / (1 + 1j * f / 1.5))
    for f in (0.05, 1.5, 5.0, 8.0, 20.0, 40.0):
        ecu = EcuAssist()
        measured = steady_gain(ecu.compensate, f)
        assert abs(measured / analog(f) - 1) < 0.05, (f, measured, analog(f))


def test_the_ecu_task_and_the_bus_sample_on_their_period_however_long_the_run():
    # The host steps at t = k h. A running sum of the period drifts from those instants: the
    # ECU's (1 ms) by more than its tolerance at 7.984 s, which skipped a sample there, the bus's
    # (10 ms) at 2172.52 s. Run from 0 past both instants: one ECU sample per step, one bus
    # sample per ten steps.
    from blocks import VehicleBus
    h = 1e-3
    ecu, bus = EcuAssist(), VehicleBus()
    calls = []
    ecu.command = lambda t_sen, omega_ro, speed: calls.append(t_sen) or 0.0
    for k in range(8100):
        ecu(k * h, float(k), 0.0, 0.0)
    assert calls == [float(k) for k in range(8100)]
    bus.rng = type("Quiet", (), {"normal": lambda self, mean, sd: 0.0})()  # the noise's draws: most of a call's time
    taken = 0
    for k in range(2173000):
        before = bus.clock.samples
        bus(k * h, 0.0, 1.0, 0.1)
        taken += bus.clock.samples - before
        assert bus.clock.samples - before == (k % 10 == 0), k
    assert taken == 217300
