"""The Python mirror of the drag laws (scour/case/drag_laws.py, which the guards use before
launch) gives the coefficient the solver's C++ classes compute: libyadeCoupling's
dragModels, printed by foam_coupling/applications/dragLawTable, to 1e-12 relative."""
import subprocess

import pytest

from scour.case import drag_laws

# Re on the slip across every branch: creeping flow, Schiller-Naumann up to and past
# its Re = 1000 switch (Wen-Yu's eps Re crosses it between 1001 and 1100 at eps 0.95),
# the Newton regime; eps on both sides of Ergun / Wen-Yu's 0.8 and down to a dense bed
RE = (1e-4, 0.1, 1.0, 25.0, 500.0, 999.0, 1001.0, 1100.0, 2.0e4)
EPS = (1.0, 0.95, 0.8, 0.79, 0.6, 0.4)
D_M, NU_M2_S, RHO_KG_M3 = 1.8e-3, 1.0e-6, 1000.0      # the demo's grain and water
REL_TOL = 1e-12


@pytest.fixture(scope="module")
def table(built):
    exe = built / "build" / "bin" / "dragLawTable"
    if not exe.exists():
        pytest.fail(f"{exe} is missing; run `make build` (tools/build_foam.sh)")
    pairs = "(" + " ".join(f"({re!r} {eps!r})" for re in RE for eps in EPS) + ")"
    cmd = (f"source {built / 'build' / 'foam_env.sh'} && {exe} -d {D_M!r} "
           f"-nu {NU_M2_S!r} -rho {RHO_KG_M3!r} -pairs '{pairs}'")
    out = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, check=True)
    return [line.split() for line in out.stdout.splitlines()
            if line.strip() and not line.startswith("#")]


def test_every_cpp_drag_law_has_its_mirror(table):
    assert sorted({row[0] for row in table}) == sorted(drag_laws.LAWS)
    assert len(table) == len(drag_laws.LAWS) * len(RE) * len(EPS)


def test_mirror_equals_the_cpp_coefficient(table):
    worst = 0.0
    for law, re, eps, slip, K in table:
        K_cpp = float(K)
        K_py = drag_laws.coefficient_N_s_m(law, D_M, float(slip), float(eps), NU_M2_S,
                                           RHO_KG_M3)
        rel = abs(K_py - K_cpp) / abs(K_cpp)
        assert rel <= REL_TOL, f"{law} at Re {re}, eps {eps}: C++ {K_cpp!r}, Python {K_py!r}"
        worst = max(worst, rel)
    print(f"largest relative difference {worst:.3g}")
