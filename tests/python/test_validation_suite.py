"""The validation master: every scenario in short form with a stated error bound, its outputs,
and clear errors for misuse of the command line."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import scenarios as S

ROOT = Path(__file__).resolve().parents[2]
RUN = [sys.executable, str(ROOT / "validation" / "run.py")]

# RMS error bounds (fraction of RMS F_r) of the short forms, nominal sensors. Measured values
# are in the README's table; each bound leaves about 30 % margin. The rack-force sweep is the
# estimator's bandwidth at work: at 15 Hz the 50 Hz observer lags.
BOUNDS = {
    "bench_torque_sweep": 0.085,
    "bench_force_sweep": 0.42,
    "car_sine_sweep_70": 0.13,
    "iso7401_step_80": 0.045,
    "iso13674_weave_100": 0.11,
    "parking": 0.065,
}


@pytest.mark.parametrize("name", list(S.SCENARIOS))
def test_short_scenario_error_stays_below_its_bound(name):
    sc = S.SCENARIOS[name]
    fig = S.error_figures(S.cosimulate(sc, duration=sc.short_duration))
    print(f"{name}: RMS error {fig['rms_rel']:.4f} of RMS F_r {fig['rms_F_r']:.0f} N")
    assert np.isfinite(fig["rms_err"]) and fig["rms_F_r"] > 100.0
    assert fig["rms_rel"] < BOUNDS[name], fig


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
