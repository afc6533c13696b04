"""`validation/steady_sine.py --fit-bias`: its offline refit of the learning's regression must
find a friction scale that is in the data, and its friction regressor must be the observer's."""
import math

import numpy as np

import steady_sine as SS


def test_the_regressor_is_the_observers_dry_friction_at_the_rack():
    p = SS.observer_parameters()
    i_apa = p["i_sc"] * p["i_be"]
    # Sliding fast, only the Coulomb levels are left: the 1-mass model's T_c_1m (a parameter of
    # its own, the sum F_c_r / i_APA + T_c_ba / i_be + T_c_ro) at the rack.
    fast = SS.nominal_friction(p, np.array([0.2, -0.2]))
    assert np.allclose(fast, [p["T_c_1m"] * i_apa, -p["T_c_1m"] * i_apa], rtol=1e-5)
    slow = SS.nominal_friction(p, np.array([1e-4]))[0]
    assert 0.0 < slow < p["T_s_1m"] * i_apa


def test_the_refit_finds_the_scale_and_the_load_that_made_the_data():
    p = SS.observer_parameters()
    t = np.arange(0.0, 30.0, 1e-3)
    # A rack on two frequencies (so that friction and the speed term are told apart) and a
    # bus whose signals follow it.
    x = 2e-3 * np.sin(2 * math.pi * 0.7 * t) + 1e-3 * np.sin(2 * math.pi * 1.9 * t)
    v = np.gradient(x, 1e-3)
    rec = {"v": v, "x": x, "a_y": 800.0 * x, "omega_z": 40.0 * x + 2.0 * v}
    y = 1.3 * SS.nominal_friction(p, v) + 2e5 * x + 3000.0 * v
    assert abs(SS.refit(rec, y, p) - 1.3) < 1e-6
    assert abs(SS.refit(rec, y + 0.2 * SS.nominal_friction(p, v), p) - 1.5) < 1e-6
