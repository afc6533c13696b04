"""The binaries for other platforms, run on their platform: win64 under Wine, aarch64-linux under
qemu-aarch64, linux64 natively. `make platform-hosts` builds the replay host
(`tests/replay-host`) for each; it replays the cross-check reference through the FMU's own
binary and runs the misuse rows that need only the logger. A missing toolchain or emulator fails
these tests with the reason; nothing is skipped. The platform table of docs/platforms.md is generated here
(`UPDATE_DOCS=1` rewrites it; otherwise the test fails when it is stale)."""
import io
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
MODELS = ["EpsPlant", "RackForceObserver"]
CROSS = ROOT / "target" / "cross-check" / "fmus" / "2.0" / "cs" / "linux64" / "eps-fmu" / "0.1.0"
TOLERANCE = 1e-9
# FMI version -> (FMU folder, the platform's binaries/ folder name); the FMI 3.0 FMUs carry the
# same binaries under FMI 3.0's platform tuples and are replayed against the same reference.
VERSIONS = {"2.0": FMU_DIR, "3.0": FMU_DIR / "fmi3"}
FOLDER3 = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "aarch64-linux": "aarch64-linux"}

PLATFORMS = {
    "linux64": {
        "host": ROOT / "target" / "tools" / "replay_host",
        "runner": [],
        "built": "cargo, host toolchain (rust-lld)",
        "tested": "natively",
    },
    "win64": {
        "host": ROOT / "target" / "x86_64-pc-windows-gnu" / "tools" / "replay_host.exe",
        "runner": ["wine"],
        "built": "rustup target x86_64-pc-windows-gnu, MinGW-w64 GCC 12 (Debian)",
        "tested": "Wine 8 (Debian), with a test-only bcryptprimitives.dll",
    },
    "aarch64-linux": {
        "host": ROOT / "target" / "aarch64-unknown-linux-gnu" / "tools" / "replay_host",
        "runner": ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"],
        "built": "rustup target aarch64-unknown-linux-gnu, aarch64-linux-gnu-gcc 12 (Debian)",
        "tested": "qemu-aarch64 user mode (Debian)",
    },
}
EXT = {"linux64": "so", "win64": "dll", "aarch64-linux": "so"}

# DLLs of every Windows 10 install that Rust's std and the MinGW runtime import.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll", "bcryptprimitives.dll",
                       "advapi32.dll"}


def need(program):
    path = shutil.which(program)
    assert path, f"{program} is not installed; `make setup` installs it (tools/ensure-system-deps.sh)"
    return path


def fmu_names(path):
    with zipfile.ZipFile(path) as z:
        return z.namelist()


def packed_binary(model, platform, tmp_path, version="2.0"):
    folder = platform if version == "2.0" else FOLDER3[platform]
    with zipfile.ZipFile(VERSIONS[version] / f"{model}.fmu") as z:
        name = f"binaries/{folder}/{model}.{EXT[platform]}"
        assert name in z.namelist(), f"{name} is not in {model}.fmu: `make fmus` skipped {platform} (its output says why)"
        out = tmp_path / f"{model}-{version}.{EXT[platform]}"
        out.write_bytes(z.read(name))
    return out


@pytest.mark.parametrize("model", MODELS)
def test_every_fmu_carries_every_platform_also_inside_the_ssp(model):
    expected = {f"binaries/{p}/{model}.{EXT[p]}" for p in PLATFORMS}
    assert expected <= set(fmu_names(FMU_DIR / f"{model}.fmu"))
    with zipfile.ZipFile(FMU_DIR / "EpsRackForceEstimation.ssp") as ssp:
        inner = zipfile.ZipFile(io.BytesIO(ssp.read(f"resources/{model}.fmu")))
        assert expected <= set(inner.namelist())


@pytest.mark.parametrize("version", list(VERSIONS))
@pytest.mark.parametrize("model", MODELS)
def test_windows_dll_exports_the_fmi2_functions_only_and_imports_system_dlls_only(model, version, tmp_path):
    # (and the FMI 3.0 DLL the fmi3 functions only)
    dll = packed_binary(model, "win64", tmp_path, version)
    text = subprocess.run([need("x86_64-w64-mingw32-objdump"), "-p", str(dll)], capture_output=True, text=True,
                          check=True).stdout
    table = text[text.index("[Ordinal/Name Pointer] Table"):]
    exports = re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table, re.M)
    prefix = "fmi2" if version == "2.0" else "fmi3"
    assert exports and all(e.startswith(prefix) for e in exports), exports
    assert len(exports) == (44 if version == "2.0" else 75), len(exports)
    so = packed_binary(model, "linux64", tmp_path, version)
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    assert sorted(exports) == sorted(line.split()[-1] for line in nm.splitlines())
    imports = {d.lower() for d in re.findall(r"DLL Name: (\S+)", text)}
    foreign = {d for d in imports if d not in WINDOWS_SYSTEM_DLLS and not d.startswith("api-ms-win-")}
    assert not foreign, f"{model}.dll needs DLLs a plain Windows install lacks: {foreign}"


@pytest.mark.parametrize("model", MODELS)
def test_aarch64_library_is_aarch64_and_exports_the_fmi2_functions_only(model, tmp_path):
    so = packed_binary(model, "aarch64-linux", tmp_path)
    header = subprocess.run([need("aarch64-linux-gnu-readelf"), "-h", "-d", str(so)], capture_output=True, text=True,
                            check=True).stdout
    assert re.search(r"Machine:\s+AArch64", header), header
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[(\S+)\]", header))
    assert needed <= {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-aarch64.so.1"}, needed
    nm = subprocess.run([need("aarch64-linux-gnu-nm"), "-D", "--defined-only", str(so)], capture_output=True,
                        text=True, check=True).stdout
    names = [line.split()[-1] for line in nm.splitlines()]
    assert len(names) == 44 and all(n.startswith("fmi2") for n in names), names


def run_host(platform, model, version="2.0"):
    spec = PLATFORMS[platform]
    host = spec["host"]
    assert host.exists(), f"{host} is missing: `make platform-hosts` builds it"
    runner = list(spec["runner"])
    env = dict(os.environ)
    if runner:
        runner[0] = need(runner[0])
    if platform == "win64":
        assert (host.parent / "bcryptprimitives.dll").exists(), "the bcryptprimitives.dll stand-in is missing"
        env.update(WINEPREFIX=str(ROOT / "target" / "wine-prefix"), WINEDEBUG="-all",
                   WINEDLLOVERRIDES="mscoree,mshtml=")
    out = subprocess.run(runner + [str(host), str(VERSIONS[version] / f"{model}.fmu"), str(CROSS / model), str(TOLERANCE)],
                         capture_output=True, text=True, env=env, timeout=600)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    m = re.search(r"worst column (\S+): (\S+) of its range .*; (\d+) of (\d+) columns bit-identical", text)
    assert m, text
    checks = re.findall(r"^ok   (.+?):", text, re.M)
    return {"column": m.group(1), "deviation": float(m.group(2)), "identical": int(m.group(3)),
            "columns": int(m.group(4)), "checks": checks, "text": text}


RESULTS = {}


@pytest.mark.parametrize("version", list(VERSIONS))
@pytest.mark.parametrize("platform", list(PLATFORMS))
@pytest.mark.parametrize("model", MODELS)
def test_replay_on_its_platform_meets_the_linux64_reference(platform, model, version):
    r = run_host(platform, model, version)
    print(r["text"])
    assert r["deviation"] <= TOLERANCE
    # The replay and the misuse rows: 9 for FMI 2.0, 10 for FMI 3.0 (Event Mode twice, the null logger).
    assert len(r["checks"]) == (10 if version == "2.0" else 11), r["text"]
    if version == "3.0":
        assert f"on {FOLDER3[platform]} replays" in r["text"], r["text"]
        assert "fmi3UpdateDiscreteStates reports no event" in r["checks"], r["text"]
    RESULTS[(platform, model, version)] = r


def agreement(r):
    if r["identical"] == r["columns"]:
        return "bit-identical"
    exponent = int(np.ceil(np.log10(r["deviation"])))
    return f"{r['identical']} of {r['columns']} columns bit-identical, all within 1e{exponent} of range ({r['column']})"


def platform_table():
    rows = ["| platform (`binaries/`) | built by | tested by | EpsPlant vs linux64 reference | RackForceObserver vs linux64 reference |",
            "|---|---|---|---|---|"]
    for version in VERSIONS:
        for platform, spec in PLATFORMS.items():
            cells = []
            for model in MODELS:
                r = RESULTS.get((platform, model, version)) or run_host(platform, model, version)
                cells.append(agreement(r))
            label = f"`{platform}`" if version == "2.0" else f"`{FOLDER3[platform]}` (FMI 3.0)"
            rows.append(f"| {label} | {spec['built']} | {spec['tested']} | {cells[0]} | {cells[1]} |")
    return "\n".join(rows) + "\n"


def test_the_platform_table_of_the_guide_is_current():
    begin, end = "<!-- platforms:begin -->\n", "<!-- platforms:end -->"
    page_path = ROOT / "docs" / "platforms.md"
    page = page_path.read_text()
    table = platform_table()
    assert begin in page and end in page, "docs/platforms.md lacks the platform table markers"
    current = page[page.index(begin) + len(begin):page.index(end)]
    if current != table:
        if os.environ.get("UPDATE_DOCS") == "1":
            page_path.write_text(page.replace(begin + current, begin + table))
        else:
            pytest.fail("the platform table of docs/platforms.md is stale; rerun with UPDATE_DOCS=1:\n" + table)


def test_packaging_without_cross_toolchains_builds_the_host_binary_and_names_what_it_skipped(tmp_path):
    # A PATH with cargo and the host's tools but neither cross compiler: packaging must build and
    # pack linux64, say which platforms it skipped and why, and the FMU must simulate.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ["cc", "gcc", "ld", "as", "ar", "strip", "nm", "objcopy", "ranlib"]:
        path = shutil.which(tool)
        if path:
            (bin_dir / tool).symlink_to(path)
    cargo_bin = Path(shutil.which("cargo")).parent
    assert not any((cargo_bin / p).exists() for p in ["x86_64-w64-mingw32-gcc", "aarch64-linux-gnu-gcc"])
    env = dict(os.environ, PATH=f"{bin_dir}:{cargo_bin}", EPS_FMU_OUT=str(tmp_path / "out"))
    out = subprocess.run(["cargo", "run", "--profile", "tools", "--quiet", "-p", "packaging", "--features",
                          "eps-fmu/panic-probe"], cwd=ROOT, env=env,
                         capture_output=True, text=True, timeout=900)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert re.search(r"skipped win64: missing .*x86_64-w64-mingw32-gcc", text), text
    assert re.search(r"skipped aarch64-linux: missing .*aarch64-linux-gnu-gcc", text), text
    for model in MODELS:
        fmu = tmp_path / "out" / "fmu" / f"{model}.fmu"
        binaries = {n for n in fmu_names(fmu) if n.startswith("binaries/")}
        assert binaries == {f"binaries/linux64/{model}.so"}, binaries
        result = simulate_fmu(str(fmu), stop_time=0.05, output_interval=1e-3)
        assert np.all(np.isfinite(result[result.dtype.names[1]]))
