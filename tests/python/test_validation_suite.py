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
