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
