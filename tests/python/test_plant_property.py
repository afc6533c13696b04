"""The plant's accuracy promise on a family of inputs (validation/plant_family.py): every output
within 1e-3 of its range of a tight-tolerance run at the default solver and tolerance, on 100
random members (multi-sines, steps, end-stop hits, long sticking, many reversals; dead times off
the step grid; every packaged parameter set). `make plant-family` runs 500. Members 55 and 115 are two of the ten that the error norm before
2026-12-17 (a creep speed scale of 0.5 m/s) left over the bound."""
import os

import numpy as np
import pytest

import plant_family as PF

MEMBERS = int(os.environ.get("PLANT_FAMILY_MEMBERS", "100"))
BOUND = 1e-3


def worst_over_family(extra, members=MEMBERS):
    results = []
    for seed in range(members):
        m = PF.member(seed)
        reference = PF.run(m, PF.REFERENCE)
        e, output = PF.error(PF.run(m, extra), reference)
        results.append((e, seed, m["kind"], m["set"], output))
    return results


def test_the_default_keeps_every_output_within_1e_3_of_its_range_on_the_family():
    results = worst_over_family({})
    e, seed, kind, set_name, output = max(results)
    print(f"default: worst {e:.2e} of {output}'s range, member {seed} ({kind}, {set_name}); "
          f"median {np.median([r[0] for r in results]):.1e} over {len(results)} members")
    assert e < BOUND, (e, seed, kind, set_name, output)


def test_the_family_finds_what_it_is_for():
    # A planted weakness must show: the first release's solver (ROS2 at 1e-4) misses the bound
    # on the family, by far, so the family's inputs are hard enough to judge a default.
    results = worst_over_family({"solver": 1, "rel_tol": 1e-4}, members=12)
    assert max(results)[0] > 5 * BOUND, max(results)
