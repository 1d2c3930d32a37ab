"""Small inputs shared by the unit and the integration tests (tests/ is on sys.path,
as for conftest)."""
from scour import case as case_mod
from scour.case import pile_mesh as mp
from scour.validate import settling as validate_settling

D, H, V = 0.536, 0.54, 0.326


def small_mesh(**kw):
    """10 D x 6 D channel, pile 3 D from the inlet, 32 cells around: ~4k cells."""
    args = dict(D_m=D, x_m=3 * D, L_m=10 * D, W_m=6 * D, H_m=H, n_perimeter=32,
                n_radial=6, radial_grading=4.0, nz=6, z_grading=5.0,
                n_upstream=5, n_downstream=10, n_side=5)
    args.update(kw)
    return mp.PileMesh(**args)


def e4(*extra):
    """The ten Cate case with E4's fluid."""
    return case_mod.load(validate_settling.CASE_DIR,
                         validate_settling.overrides("E4") + list(extra))
