"""Richardson extrapolation and the GCI of `scour validate rigid-pile` (three levels)."""
from scour.validate.rigid_pile import grid_uncertainty


def test_second_order_data_give_order_two_and_the_exact_limit():
    cells = [1000, 8000, 64000]                      # r = 2 in each direction
    f = [1.0 + 0.3 * (n ** (-1 / 3)) ** 2 for n in cells]
    g = grid_uncertainty(f, cells)
    assert abs(g["order"] - 2.0) < 1e-9 and abs(g["extrapolated"] - 1.0) < 1e-12
    # GCI = 1.25 |e21 / f1| / (r^p - 1)
    assert abs(g["gci_fine_pct"] - 100 * 1.25 * abs((f[2] - f[1]) / f[2]) / 3) < 1e-9
    assert "note" not in g


def test_unequal_ratios_still_recover_the_order():
    cells = [16200, 38784, 90384]                     # the rigid-pile series' own ratios
    f = [4.5 - 2.0 * (n ** (-1 / 3)) ** 1.5 for n in cells]
    assert abs(grid_uncertainty(f, cells)["order"] - 1.5) < 1e-6


def test_alternating_or_growing_changes_are_said_not_hidden():
    cells = [38784, 90384, 210504]
    g = grid_uncertainty([4.02, 4.29, 4.10], cells)
    assert g["order"] is None and "oscillatory" in g["note"]
    g = grid_uncertainty([3.83, 4.02, 4.29], [16200, 38784, 90384])
    assert "not in the asymptotic range" in g["note"]
