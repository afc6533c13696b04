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
# the build script, the locked dependencies) and the harness with its data. The spread's
# percentiles enter the targets table.
PATTERNS = ("src/**/*.rs", "rfo-core/src/**/*.rs", "rfo-core/Cargo.toml", "build.rs", "Cargo.toml", "Cargo.lock",
            *(f"validation/{m}.py" for m in ("run", "cosim", "blocks", "faults", "figures", "scenarios", "stability")),
            "docs/data/spread-percentiles.csv")
# The harness's modules above are what run.py imports (a test holds the list to it); the other
# scripts of validation/ (spread, tuning, ecu, ...) write no table of make demo.


def files(root: Path = ROOT) -> list[Path]:
    found = {p for pattern in PATTERNS for p in root.glob(pattern) if p.is_file()}
    return sorted(found, key=lambda p: p.relative_to(root).as_posix())


def fingerprint(root: Path = ROOT) -> str:
    """SHA-256 over each file's path and contents (line endings as checked out, LF here)."""
    h = hashlib.sha256()
    for p in files(root):
        h.update(p.relative_to(root).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(p.read_bytes()).hexdigest().encode() + b"\n")
    return h.hexdigest()


def write(root: Path = ROOT) -> None:
    RECORD.write_text(f"{fingerprint(root)}\n")


def recorded() -> str | None:
    return RECORD.read_text().strip() if RECORD.is_file() else None
