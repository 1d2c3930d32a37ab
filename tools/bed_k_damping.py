# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""An experiment, not a model setting: the periodic bed of cases/bedload-coarse with a
sink on k in the bed (OpenFOAM's scalarSemiImplicitSource, Sp < 0 per second in the
cells below T - 0.5 d50), to test the diagnosis of docs/validation-sediment.md (the
SST k that enters the bed makes it hydraulically too rough).

    /usr/bin/python3 tools/bed_k_damping.py THETA SP_PER_S OUT [section.key=value ...]
e.g. tools/bed_k_damping.py 0.1 -100 runs/damp-0.1 run.end_time_s=4
"""
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from postproc import bedload as pb  # noqa: E402
from scour import case as cm  # noqa: E402
from scour.core.paths import ROOT  # noqa: E402
from scour.launch import run as run_mod  # noqa: E402
from scour.launch.environment import foam_env  # noqa: E402
from scour.launch.prepare import prepare  # noqa: E402
from scour.validate import bedload  # noqa: E402

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"


def main(theta, sp, out, extra):
    case_dir = ROOT / "cases" / "bedload-coarse"
    base = cm.load(case_dir, extra)
    c = cm.load(case_dir, bedload.point_overrides(base, theta) + extra)
    prepare(c, out)
    fl = out / "fluid"
    z_cut = c.scene.bed_thickness_m - 0.5 * c.grains.diameter_m
    (fl / "system/topoSetDict").write_text(HEADER % "topoSetDict" + f"""
actions ( {{ name bed; type cellSet; action new; source boxToCell;
             sourceInfo {{ box (-1 -1 -1) (1 1 {z_cut!r}); }} }}
          {{ name bedZone; type cellZoneSet; action new; source setToCellZone;
             sourceInfo {{ set bed; }} }} );
""")
    (fl / "system/fvOptions").write_text(HEADER % "fvOptions" + f"""
bedDamping
{{
    type scalarSemiImplicitSource; active true; selectionMode cellZone; cellZone bedZone;
    volumeMode specific;
    injectionRateSuSp {{ k ( 0 {sp!r} ); }}
}}
""")
    cd = fl / "system/controlDict"
    cd.write_text(cd.read_text() + '\nlibs ("libfvOptions.so");\n')
    subprocess.run(["topoSet", "-case", str(fl)], env=foam_env(), check=True,
                   stdout=subprocess.DEVNULL)
    run_mod.launch(c, out, prepared=True)
    m = pb.analyse(out, c)
    print({k: m[k] for k in ("shields", "q_star", "q_star_stderr", "q_star_wong_parker",
                             "n_moving_mean", "rate_drift")})


if __name__ == "__main__":
    main(float(sys.argv[1]), float(sys.argv[2]), Path(sys.argv[3]).resolve(), sys.argv[4:])
