"""A grain that leaves the fluid mesh: no hang, a warning names it, the run ends."""
from postproc import readers


def test_grain_leaving_the_mesh(run_case):
    d = run_case("leaving_grain")          # raises if the job fails or stalls
    final = readers.read_final(d)
    assert final["lost_bodies"] == [0]
    assert final["exchanges"] == 501   # 0.05 s / 1e-4 s, plus the final state
    yade_log = (d / "log.yade").read_text()
    assert "WARNING body 0 left the fluid domain" in yade_log
    fluid_log = (d / "log.scourFoam.1").read_text()
    assert "outside the fluid mesh" in fluid_log and "index 0" in fluid_log
    assert "YADE ended the run after 501 exchanges" in fluid_log
    # it fell freely after leaving: no fluid force once outside
    z = final["grains"][0]["pos"][2]
    assert z < -0.01
