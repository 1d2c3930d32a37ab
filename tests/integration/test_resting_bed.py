"""1,024 grains resting on the floor in quiescent water: each grain's fluid force
is its buoyancy and the fluid stays at rest."""
import numpy as np

from postproc import readers


def test_force_is_buoyancy_and_fluid_at_rest(run_case):
    d = run_case("resting_bed")
    c = readers.read_case(d)
    p = readers.read_particles(d)
    assert len(p) >= 1000
    V = np.pi * p["d_m"] ** 3 / 6
    B = c["fluid"]["rho_kg_m3"] * V * 9.81
    F = np.column_stack([p["F_x_N"], p["F_y_N"], p["F_z_N"]])
    rel = np.linalg.norm(F - np.column_stack([0 * B, 0 * B, B]), axis=1) / B
    print(f"max |F - buoyancy| / buoyancy = {rel.max():.2e}")
    assert rel.max() < 0.01
    # the bed really is in the fluid: fluid fraction below 1 where grains sit
    assert p["eps"].max() < 0.99
    U = readers.read_field(d, "U")
    print(f"max |U| = {np.abs(U).max():.2e} m/s")
    assert np.linalg.norm(U, axis=1).max() < 1e-6
    alpha = readers.read_field(d, "alpha")
    assert alpha.min() < 0.95 and alpha.max() == 1.0
    b = readers.read_balance(d)
    assert np.all(b[:, 1] == len(p))


def test_paraview_export(run_case):
    import pyvista as pv
    from postproc import export
    d = run_case("resting_bed", "run.write_interval_s=0.005")
    s = export.export(d)
    assert s["grains"] == 1024 and s["vtk_files"] == 2
    cloud = pv.read(d / "vtk" / "grains_0.01.vtp")
    assert cloud.n_points == 1024
    assert np.allclose(cloud["F_N"][:, 2], 1000.0 * np.pi * cloud["diameter_m"] ** 3 / 6 * 9.81,
                       rtol=1e-6)
    assert (d / "fluid" / "fluid.foam").exists()



def test_kept_kernel_weights_match_fresh_ones(run_case):
    """coupling.kernel_reuse_over_sigma: a grain keeps its kernel weights while it
    stays within that fraction of sigma of where they were made. With 0 only a
    grain that has not moved at all keeps them (these grains come to rest exactly
    after about 20 exchanges); with 0.05 they are kept from the second exchange,
    while the grains still settle. Either way the kernel keeps every grain's
    volume (kept weights stay normalised) and the field is the fresh one to the
    tolerance's order."""
    import re
    kernel = ("coupling.void_fraction=kernel", "coupling.velocity_sampling=kernel")
    exact = run_case("resting_bed", *kernel)
    kept = run_case("resting_bed", *kernel, "coupling.kernel_reuse_over_sigma=0.05",
                    out=exact.parent / "resting_bed_kept")

    def kept_counts(d):
        log = (d / "log.scourFoam.1").read_text()
        return [int(m) for m in re.findall(r"kernel weights kept (\d+)", log)]
    n_exact, n_kept = kept_counts(exact), kept_counts(kept)
    print(f"weights kept per exchange, exact: {n_exact[:24]}; within 0.05 sigma: {n_kept[:6]}")
    assert n_exact[0] == 0 and n_kept[0] == 0            # the first exchange makes them all
    assert max(n_exact[:10]) == 0                          # still moving: made afresh
    assert min(n_kept[1:]) == 1024 and n_exact[-1] == 1024
    c = readers.read_case(exact)
    p = readers.read_particles(kept)
    v_grains = float(np.sum(np.pi * p["d_m"] ** 3 / 6))
    span = np.subtract(c["domain"]["max_m"], c["domain"]["min_m"])
    v_cell = float(np.prod(span / np.asarray(c["domain"]["cells"])))
    a0 = readers.read_field(exact, "alpha")
    a1 = readers.read_field(kept, "alpha")
    assert a0.min() < 0.9 and a1.min() > c["coupling"]["eps_min"]   # no floor clipping
    for a in (a0, a1):
        assert abs(float(np.sum(1 - a)) * v_cell / v_grains - 1) < 1e-9
    print(f"alpha: min {a0.min():.4f}, max |kept - exact| = {np.abs(a1 - a0).max():.2e}")
    assert np.abs(a1 - a0).max() < 5e-3
