#!/usr/bin/env python3
"""Prints the score of a cargo-mutants run from mutants.out/outcomes.json (also of a run that
was time-boxed and stopped early): caught, missed, timeouts, unviable, and the missed mutants."""
import json
import sys
from pathlib import Path

path = Path(sys.argv[1] if len(sys.argv) > 1 else "mutants.out") / "outcomes.json"
if not path.is_file():
    sys.exit(f"no {path}: did cargo mutants run?")
outcomes = json.loads(path.read_text())["outcomes"]
counts, missed = {}, []
for o in outcomes:
    if o.get("scenario") == "Baseline":
        continue
    summary = o.get("summary", "?")
    counts[summary] = counts.get(summary, 0) + 1
    if summary == "MissedMutant":
        m = o["scenario"]["Mutant"]
        missed.append(m.get("name") or f"{m['file']}:{m['span']['start']['line']}: {m.get('replacement', '')}")
caught, miss = counts.get("CaughtMutant", 0), counts.get("MissedMutant", 0)
tested = caught + miss
print(f"mutants tested: {tested} (caught {caught}, missed {miss}, timeouts {counts.get('Timeout', 0)}, "
      f"unviable {counts.get('Unviable', 0)})")
if tested:
    print(f"score: {100.0 * caught / tested:.1f} % caught")
for m in missed:
    print(f"  missed: {m}")
