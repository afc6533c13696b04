"""The observer's core on the ECU targets (issue 26): it builds for a Cortex-M without std, on a
Cortex-M7 under qemu-system-arm it computes the same bits as on linux64 and as the FMU, and its
f32 step on a Cortex-M4F the same bits as the f32 step on linux64, within 0.05 % of the f64 core
(`make ecu` runs the long form with both records, both boards and both precisions)."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import ecu as ECU

ROOT = Path(__file__).resolve().parents[2]


# The two Cortex-M7 tests write the same library and programs (tools/ecu.sh m7): one xdist group,
# one worker, one after the other.
@pytest.mark.xdist_group("ecu_m7")
def test_the_core_and_its_c_api_build_for_a_cortex_m_without_std():
    # thumbv7em-none-eabihf has no std: a use of std (or of an allocating crate) in rfo-core or
    # rfo-ecu fails this build. It is tools/ecu.sh's build for the Cortex-M7 (the static library in
    # its profile, CPU and target folder, and the C program linked against it), the one the next
    # test runs under qemu, so the two share what they compile.
    out = subprocess.run([str(ROOT / "tools" / "ecu.sh"), "m7"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    assert (ROOT / "target" / "ecu" / "m7" / "run.elf").is_file()


@pytest.mark.xdist_group("ecu_m7")
def test_the_cortex_m7_core_is_bit_identical_with_linux64_and_the_fmu_and_the_m4f_f32_core_close_to_it():
    out = subprocess.run([sys.executable, str(ROOT / "validation" / "ecu.py"), "--short"], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "host core vs FMU: 0 samples differ in F_r_est" in out.stdout, out.stdout
    # Both ways of getting the gain tables: designed on the target, and computed on the host and
    # linked in as a constant (which needs a fraction of the RAM).
    assert "car on m7, design on the MCU: 0 samples differ from the host" in out.stdout, out.stdout
    assert "car on m7, tables in flash: 0 samples differ from the host" in out.stdout, out.stdout
    rows = [line.split("|") for line in out.stdout.splitlines() if line.startswith("| car | m7")]
    assert len(rows) == 2, out.stdout
    for row in rows:
        # The instructions counted (not zero: the calibration worked).
        assert 500 < float(row[7].split("/")[0]) < 1e6, row
    designed, flash = (int(row[11]) for row in rows)
    assert flash < designed / 3, (designed, flash)
    # The f32 step: the same bits on the Cortex-M4F as on linux64, and close to the f64 core's.
    assert "car on m4, f32, tables in flash: 0 samples differ from the host" in out.stdout, out.stdout
    deviation = float(re.search(r"car: f32 core vs f64 core on linux64: worst \|dF_r_est\| ([0-9.]+) %", out.stdout).group(1))
    assert deviation <= 0.05, out.stdout


def test_the_ecu_tables_come_from_these_sources():
    # The tables of docs/ecu.md and the README are `ECU_DOCS=1 make ecu`'s; it records the
    # fingerprint of what decides them (the core, its C API and programs, the FMU the records come
    # from, the harness, the set-up script). A change to any without `make ecu` afterwards fails
    # here; `make docs-check` reruns it all and compares the tables themselves.
    import sources
    recorded = sources.recorded(ECU.RECORD)
    assert recorded is not None, "docs/data/ecu-sources.txt is missing: run `ECU_DOCS=1 make ecu`"
    assert recorded == ECU.fingerprint(), (
        "the ECU tables' sources changed since they were written: run `ECU_DOCS=1 make ecu` and commit "
        "the tables with the change")


def test_the_ecu_fingerprint_covers_every_module_ecu_py_imports():
    import sources
    local, uncovered = sources.uncovered_imports("ecu", ECU.ECU_PATTERNS)
    assert local and not uncovered, sorted(uncovered)


@pytest.mark.skipif(os.environ.get("EPS_DOCS_RERUN") != "1",
                    reason="the full rerun of make ecu's records (about 100 s) is `make docs-check`; make test "
                           "checks the fingerprint")
def test_the_ecu_tables_of_the_readme_and_docs_are_current():
    # A staleness check: the full `make ecu` (both records and the paper's observer, Cortex-M7 and
    # M4F, both ways to the tables; QEMU's instruction count makes every figure reproducible) must
    # give the tables docs/ecu.md and the README carry, and everything bit-identical.
    out = subprocess.run([sys.executable, str(ROOT / "validation" / "ecu.py"), "--check-docs"], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
