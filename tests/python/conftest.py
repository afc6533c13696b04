import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation"))

# The slowest tests (each over 5 s here; `make test` prints the ten slowest) run first, so that the
# two pytest-xdist workers finish together instead of one starting a long test at the end.
SLOW_FIRST = (
    # test_ecu.py's group of the two Cortex-M7 tests (cold, with their builds, about 90 s).
    "test_the_core_and_its_c_api_build_for_a_cortex_m_without_std",
    "test_the_cortex_m7_core_is_bit_identical",
    "test_readme_validation_tables_are_current",
    "test_long_weave",
    "test_the_ecu_tables_of_the_readme_and_docs_are_current",
    "test_packaging_without_cross_toolchains",
    # test_spread.py's group of the module fixture `both`, together (it is computed once).
    "test_two_workers_and_serial_give_the_same_table",
    "test_a_killed_worker_s_tasks_are_rerun",
    "test_a_refused_sample_is_a_row_with_the_plants_reason",
    "test_summary_and_plots_are_written",
)


def pytest_collection_modifyitems(config, items):
    def rank(item):
        for i, name in enumerate(SLOW_FIRST):
            if name in item.nodeid:
                return i
        return len(SLOW_FIRST)
    items.sort(key=rank)  # stable: the rest keep their order
