"""The fingerprint of the sources the validation's figures come from.

`validation/run.py all --write-docs` records it in docs/data/validation-sources.txt beside the
tables it writes; `make test` compares it with the tree (a change to the models, the observer's
core, the FMI layer or the harness without `make demo` afterwards fails there in a second), and
`make docs-check` reruns the whole validation and compares the tables themselves.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RECORD = ROOT / "docs" / "data" / "validation-sources.txt"
# What decides a figure of the tables: the Rust of both FMUs (the crate, the observer's core,
# the build script, the locked dependencies: `contents`) and the harness with its data. The spread's
# percentiles enter the targets table.
PATTERNS = ("src/**/*.rs", "rfo-core/src/**/*.rs", "rfo-core/Cargo.toml", "build.rs", "Cargo.toml", "Cargo.lock",
            *(f"validation/{m}.py" for m in ("run", "cosim", "blocks", "faults", "figures", "scenarios", "stability")),
            "docs/data/spread-percentiles.csv")
# The harness's modules above are what run.py imports (a test holds the list to it); the other
# scripts of validation/ (spread, tuning, ecu, ...) write no table of make demo.


def files(root: Path = ROOT, patterns=None) -> list[Path]:
    """The files of `patterns` (PATTERNS unless given) under root, in path order."""
    found = {p for pattern in (patterns or PATTERNS) for p in root.glob(pattern) if p.is_file()}
    return sorted(found, key=lambda p: p.relative_to(root).as_posix())


# The workspace's manifest and lock file are read for what decides a figure, not whole: a new
# workspace member, a profile of the tools or a tool's dependency changes no FMU and no core.
# From the manifest: the FMU crate itself (its features, dependencies, build script) and the
# profiles that build the FMUs' and the ECU's libraries (fmu-lib and ecu inherit release).
MANIFEST_KEYS = ("package", "lib", "features", "dependencies", "build-dependencies", "target")
FIGURE_PROFILES = ("release", "fmu-lib", "ecu")
# From the lock file: the packages these crates reach (dependencies of every kind: the lock does not
# tell them apart).
LOCK_ROOTS = ("eps-fmu", "rfo-core", "rfo-ecu")


def manifest_contents(text: str) -> bytes:
    """The part of the workspace's Cargo.toml that decides a figure, canonical (sorted JSON)."""
    import json
    import tomllib
    m = tomllib.loads(text)
    kept = {k: m[k] for k in MANIFEST_KEYS if k in m}
    kept["profile"] = {k: v for k, v in m.get("profile", {}).items() if k in FIGURE_PROFILES}
    return json.dumps(kept, sort_keys=True).encode()


def lock_contents(text: str) -> bytes:
    """The packages of Cargo.lock that LOCK_ROOTS reach, each with its version, source and
    checksum, canonical (sorted JSON)."""
    import json
    import tomllib
    packages = tomllib.loads(text).get("package", [])
    by_name: dict[str, list[dict]] = {}
    for pkg in packages:
        by_name.setdefault(pkg["name"], []).append(pkg)

    def resolve(dep: str) -> dict:
        # "name", "name version" or "name version (source)": the name alone when it is unique.
        name, *rest = dep.split(" ")
        candidates = by_name[name]
        return next(p for p in candidates if not rest or p["version"] == rest[0])

    reached, todo = {}, [p for name in LOCK_ROOTS for p in by_name.get(name, [])]
    while todo:
        pkg = todo.pop()
        key = (pkg["name"], pkg["version"])
        if key not in reached:
            reached[key] = pkg
            todo.extend(resolve(d) for d in pkg.get("dependencies", []))
    return json.dumps([reached[k] for k in sorted(reached)], sort_keys=True).encode()


def contents(root: Path, p: Path) -> bytes:
    """What of file p goes into the fingerprint: the workspace's Cargo.toml and Cargo.lock in
    part (manifest_contents, lock_contents), every other file whole."""
    relative = p.relative_to(root).as_posix()
    if relative == "Cargo.toml":
        return manifest_contents(p.read_text())
    if relative == "Cargo.lock":
        return lock_contents(p.read_text())
    return p.read_bytes()


def fingerprint(root: Path = ROOT, patterns=None) -> str:
    """SHA-256 over each file's path and contents (line endings as checked out, LF here; the
    workspace's manifest and lock file in the part that decides a figure, `contents`)."""
    h = hashlib.sha256()
    for p in files(root, patterns):
        h.update(p.relative_to(root).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(contents(root, p)).hexdigest().encode() + b"\n")
    return h.hexdigest()


def uncovered_imports(script: str, patterns=None, root: Path = ROOT) -> tuple[set[Path], set[Path]]:
    """The modules of validation/ that importing `script` (a module name) loads, and those of them
    the fingerprint of `patterns` does not cover (this module, which decides no figure, aside):
    what a test of a fingerprint's reach asserts empty."""
    import subprocess
    import sys
    code = (f"import sys, {script}; print(chr(10).join(m.__file__ or '' for m in list(sys.modules.values()) "
            "if getattr(m, '__file__', None)))")
    out = subprocess.run([sys.executable, "-c", code], cwd=root / "validation", capture_output=True, text=True,
                         check=True)
    local = {Path(f).resolve() for f in out.stdout.split() if Path(f).resolve().parent == root / "validation"}
    covered = {p.resolve() for p in files(root, patterns)}
    return local, local - covered - {(root / "validation" / "sources.py").resolve()}


def write(root: Path = ROOT) -> None:
    RECORD.write_text(f"{fingerprint(root)}\n")


def block(path: Path, begin: str, end: str, content: str, write: bool, rerun: str) -> bool:
    """Writes `content` between the markers of `path` (`write`), or tells whether it is there
    (else the error says to run `rerun`)."""
    import sys
    text = path.read_text()
    if begin not in text or end not in text:
        print(f"error: {path} has no markers {begin}", file=sys.stderr)
        return False
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    new = f"{head}{begin}\n{content}\n{end}{tail}"
    if write:
        path.write_text(new)
        return True
    if new != text:
        print(f"error: the generated table in {path} is stale; run {rerun}", file=sys.stderr)
        return False
    return True


def recorded(record: Path = RECORD) -> str | None:
    """The fingerprint a record file holds (the validation's unless given), None without the file."""
    return record.read_text().strip() if record.is_file() else None
