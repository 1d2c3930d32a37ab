# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Case description -> OpenFOAM case directory (the only module that knows PyFoam).

Values come from scour.case only; schemes and linear-solver settings that are not
physical parameters live here, next to the dictionaries they belong to.
"""
from __future__ import annotations

from pathlib import Path

from PyFoam.Basics.DataStructures import DictProxy, Vector
from PyFoam.Basics.FoamFileGenerator import FoamFileGenerator

from scour.case import Case, CaseError
from scour.core.atomic import write_text

from . import block_mesh, render_fields


def _dict(entries: dict) -> DictProxy:
    d = DictProxy()
    for k, v in entries.items():
        d[k] = _dict(v) if isinstance(v, dict) else v
    return d


def _write(path: Path, entries: dict, cls: str = "dictionary", location: str = "") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    header = {"version": "2.0", "format": "ascii", "class": cls, "object": path.name}
    if location:
        header["location"] = f'"{location}"'
    text = str(FoamFileGenerator(_dict(entries), header=header))
    write_text(path, "// Written by scour.render_foam from the case description; do not edit.\n"
               + text)


def _vec(v) -> Vector:
    return Vector(*[float(x) for x in v])


def _dimensioned(dims: str, value) -> str:
    return f"{dims} {value!r}"


# The box's faces by the block's vertex numbers (hex 0 1 2 3 4 5 6 7), outward normals.
BOX_FACES = {"xmin": "(0 4 7 3)", "xmax": "(1 2 6 5)", "ymin": "(0 1 5 4)",
             "ymax": "(3 7 6 2)", "zmin": "(0 3 2 1)", "zmax": "(4 5 6 7)"}


def box_patches(dom) -> list:
    """[(name, role, faces, wall velocity)] of a box: the still walls together as
    'walls' (the whole box when nothing is joined or moved, as it always was), a moving
    wall as its own patch named by its face, a joined pair as two cyclic patches named
    by their faces (xmin, xmax), a slip face (domain.slip_faces) as a symmetry patch
    named by its face."""
    still, moving, cyclic, slip = [], [], [], []
    for face, v in dom.wall_velocities.items():
        if face[0] in dom.periodic:
            cyclic.append((face, "cyclic", [BOX_FACES[face]], None))
        elif face in dom.slip_face_list:
            slip.append((face, "symmetry", [BOX_FACES[face]], None))
        elif any(v):
            moving.append((face, "wall", [BOX_FACES[face]], [float(c) for c in v]))
        else:
            still.append(BOX_FACES[face])
    return ([("walls", "wall", still, None)] if still else []) + moving + cyclic + slip


def _write_box_mesh(case: Case, fluid_dir: Path) -> None:
    dom = case.domain
    x0, x1, nc = dom.min_m, dom.max_m, dom.cells
    pts = [(x0[0], x0[1], x0[2]), (x1[0], x0[1], x0[2]), (x1[0], x1[1], x0[2]),
           (x0[0], x1[1], x0[2]), (x0[0], x0[1], x1[2]), (x1[0], x0[1], x1[2]),
           (x1[0], x1[1], x1[2]), (x0[0], x1[1], x1[2])]
    patches = ""
    for name, role, faces, _ in box_patches(dom):
        # a cyclic face's partner is the opposite face of the same axis
        partner = (f"        neighbourPatch {name[0]}{'max' if name.endswith('min') else 'min'};\n"
                   if role == "cyclic" else "")
        patches += (f"    {name}\n    {{\n        type {role};\n{partner}        faces\n"
                    f"        (\n            {' '.join(faces)}\n        );\n    }}\n")
    block_text = (
        "convertToMeters 1;\n"
        "vertices\n(\n" + "".join(f"    ({p[0]!r} {p[1]!r} {p[2]!r})\n" for p in pts) + ");\n"
        f"blocks\n(\n    hex (0 1 2 3 4 5 6 7) ({nc[0]} {nc[1]} {nc[2]}) simpleGrading (1 1 1)\n);\n"
        "edges ();\n"
        "boundary\n(\n" + patches + ");\nmergePatchPairs ();\n")
    path = fluid_dir / "system/blockMeshDict"
    path.write_text("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
                    "    object blockMeshDict;\n}\n// Written by scour.render_foam.\n"
                    + block_text)


def _pile_functions(case: Case) -> dict:
    """Function objects of a pile channel: bed shear stress, time averages from
    flow.average_start_s (U, bed shear), and the pile's force coefficients each step
    (the lift signal gives the shedding frequency)."""
    pile, H, V = case.pile, case.domain.max_m[2], case.flow.mean_velocity_m_s
    y_axis = 0.5 * case.domain.max_m[1]
    lib_fields = ["libfieldFunctionObjects.so"]
    mean = _dict({"mean": "on", "prime2Mean": "off", "base": "time"})
    return {
        "bedShear": {"type": "wallShearStress", "libs": lib_fields, "patches": ["bed"],
                     "writeControl": "writeTime"},
        "averages": {"type": "fieldAverage", "libs": lib_fields,
                     "timeStart": repr(case.flow.average_start_s),
                     "fields": ["U", mean, "wallShearStress", mean],
                     "writeControl": "writeTime"},
        # the `pile` patch holds both piles of a tandem (pile.count = 2): their sum,
        # over one pile's D and D H
        "pileForces": {"type": "forceCoeffs", "libs": ["libforces.so"], "patches": ["pile"],
                       "rho": "rhoInf", "rhoInf": repr(case.fluid.rho_kg_m3),
                       "CofR": Vector(pile.x_m, y_axis, 0.0), "liftDir": Vector(0, 1, 0),
                       "dragDir": Vector(1, 0, 0), "pitchAxis": Vector(0, 0, 1),
                       "magUInf": repr(V), "lRef": repr(pile.diameter_m),
                       "Aref": repr(pile.diameter_m * H),
                       "writeControl": "timeStep", "writeInterval": 1},
    }


# fluid.convection -> the coupled momentum equation's div(alphaPhi,U)
COUPLED_CONVECTION = {"limitedLinear": "Gauss limitedLinearV 1", "linear": "Gauss linear",
                      "upwind": "Gauss upwind"}


def write_case(case: Case, fluid_dir: Path, coupled: bool = True) -> Path:
    """Write constant/ and system/ of the fluid case; returns fluid_dir.

    0/ follows the mesh (write_fields, after blockMesh): the inlet profile is
    given face by face.
    """
    fluid_dir = Path(fluid_dir)
    c, dom, run = case.coupling, case.domain, case.run
    n_steps = int(round(run.end_time_s / c.dt_fluid_s))
    write_every = max(1, int(round(run.write_interval_s / c.dt_fluid_s)))

    # ---- system -----------------------------------------------------------
    _write(fluid_dir / "system/controlDict", {
        "application": "scourFoam" if coupled else "scourFluidFoam",
        "startFrom": "startTime",
        "startTime": 0,
        "stopAt": "endTime",
        # Coupled runs end on YADE's signal; endTime only bounds fluid-only runs.
        "endTime": repr(n_steps * c.dt_fluid_s),
        "deltaT": repr(c.dt_fluid_s),
        "writeControl": "timeStep",
        "writeInterval": write_every,
        "purgeWrite": 0,
        "writeFormat": "ascii",
        # sand beds restart from written fields: full double precision
        "writePrecision": 17 if case.scene.kind == "sand_bed" or case.bed_top_m > 0 else 10,
        "writeCompression": "off",
        "timeFormat": "general",
        "timePrecision": 10,
        "runTimeModifiable": "false",
        # scourFoam stops (FatalError naming the cell) above this |U| (scour/case/guards.py)
        "scourMaxVelocity": repr(case.blowup_velocity_m_s),
        **({"functions": _pile_functions(case)} if case.domain.kind == "pile_channel" else {}),
    })
    pm = case.pile_mesh()
    if pm is None:
        _write_box_mesh(case, fluid_dir)
    else:
        block_mesh.write_block_mesh_dict(pm, fluid_dir)

    linear = "Gauss linear"
    # A box is meshed as one uniform block: its faces are orthogonal, the
    # non-orthogonal correction is zero, and computing it (a gradient per
    # laplacian) is wasted. The O-grid around a pile is not orthogonal.
    sn_grad = "uncorrected" if dom.kind == "box" else "corrected"
    _write(fluid_dir / "system/fvSchemes", {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": linear},
        "divSchemes": {"default": linear,
                       "div(alphaPhi,U)": COUPLED_CONVECTION[case.fluid.convection],
                       # fluid-only runs: bounded second order for RANS and laminar,
                       # LUST (75 % linear) keeps LES from being over-damped
                       "div(phi,U)": ("Gauss LUST grad(U)" if case.fluid.turbulence
                                      in render_fields.LES_MODELS
                                      else "Gauss linearUpwind grad(U)"),
                       "div(phi,k)": "Gauss limitedLinear 1",
                       "div(phi,omega)": "Gauss limitedLinear 1"},
        "laplacianSchemes": {"default": f"Gauss linear {sn_grad}"},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": sn_grad},
        "wallDist": {"method": "meshWave"},
    })
    # Stopping rules from the case ([fluid]): the last PISO corrector converges to
    # pressure_tolerance (continuity), the others to pressure_rel_tol of their start.
    # The smoothers are the ones each domain kind was validated with.
    fl = case.fluid
    p_solver = ({"solver": "PCG", "preconditioner": "DIC"} if fl.pressure_solver == "PCG"
                else {"solver": "GAMG",
                      "smoother": "DICGaussSeidel" if dom.kind == "box" else "GaussSeidel"})
    p_solver.update(tolerance=fl.pressure_tolerance, relTol=fl.pressure_rel_tol)
    p_final = dict(p_solver, relTol=0)
    u_solver = {"solver": "smoothSolver", "smoother": "symGaussSeidel",
                "tolerance": fl.velocity_tolerance, "relTol": 0}
    _write(fluid_dir / "system/fvSolution", {
        "solvers": {"p": p_solver, "pFinal": p_final, "U": u_solver, "UFinal": u_solver,
                    "k": u_solver, "kFinal": u_solver, "omega": u_solver,
                    "omegaFinal": u_solver},
        "PISO": {"nCorrectors": 2, "nNonOrthogonalCorrectors": 0,
                 "pRefCell": 0, "pRefValue": 0, "momentumPredictor": "yes"},
        # The same gradient is asked for several times while its field stands
        # (the convection limiter, the laplacian's correction, the stress term,
        # the fluid sampling): computed once, kept until the field changes
        "cache": {"grad(U)": "", "grad(p)": ""},
    })
    write_decomposition(fluid_dir, run.fluid_ranks)

    # ---- constant -----------------------------------------------------------
    f = case.fluid
    _write(fluid_dir / "constant/transportProperties", {
        "transportModel": "Newtonian",
        "nu": _dimensioned("[0 2 -1 0 0 0 0]", f.nu_m2_s),
    })
    if any(case.flow.body_force_m_s2):
        # read by both solvers (common/createFluidFields.H); no file means zero, so the
        # cases without a body force keep their fluid case byte for byte
        _write(fluid_dir / "constant/bodyForce", {
            "dimensions": "[0 1 -2 0 0 0 0]",
            "value": _vec(case.flow.body_force_m_s2),
        }, cls="uniformDimensionedVectorField", location="constant")
    if coupled:
        # scourFoam's settings, a sub-dictionary per model (the names are its
        # run-time selections); nu is transportProperties' alone
        wall = ({"model": c.wall_lubrication_model,
                 "range": repr(c.wall_lubrication_range),
                 "tangential": c.wall_tangential}
                if c.wall_lubrication_range > 0 else {"model": "none"})
        _write(fluid_dir / "constant/couplingProperties", {
            "rhoFluid": repr(f.rho_kg_m3),
            # caps the explicit wall damping at what one exchange can integrate
            "rhoParticle": repr(case.grains.rho_kg_m3),
            "g": _vec(run.gravity_m_s2),
            "addedMassCoefficient": repr(c.added_mass_coefficient),
            "displacementFlow": "true" if c.displacement_flow else "false",
            "drag": {"model": c.drag, "treatment": c.drag_treatment},
            "kernel": {"voidFraction": c.void_fraction,
                       "sigmaOverCell": repr(c.kernel_sigma_over_cell),
                       "sigmaOverDiameter": repr(c.kernel_sigma_over_diameter),
                       "reuseOverSigma": repr(c.kernel_reuse_over_sigma),
                       "epsMin": repr(c.eps_min)},
            "sampling": {"velocity": c.velocity_sampling},

            "undisturbed": {"correction": c.undisturbed_correction,
                            "length": c.history_length,
                            "exactBlocks": c.history_exact_blocks},
            "history": {"model": c.history_force},
            "wall": wall,
            "forces": {"pressure": "true" if c.pressure_force else "false",
                       "rotationalDrag": "true" if c.rotational_drag else "false"},
            "exchange": {"forceExchange": c.force_exchange,
                         "terminateSignal": c.terminate_signal,
                         # sleep before the count broadcast (idleWait.H)
                         "idleSleepFraction": repr(c.idle_sleep_fraction)},
            "diagnostics": {"checkMomentumBalance":
                            "true" if c.check_momentum_balance else "false"},
            **({"nearBed": near_bed_settings(c, case.scene.seed)} if c.near_bed_profile != "none" else {}),
        })

    _write(fluid_dir / "constant/turbulenceProperties",
           render_fields.turbulence_properties(f.turbulence))
    if coupled and c.turbulence_drag_damping > 0:
        # read by the k-omega SST's fvOptions; the type is libyadeCoupling's (no
        # file: no option, so the cases without it keep their fluid case byte for byte)
        _write(fluid_dir / "system/fvOptions", {
            "grainDamping": {"type": "grainDragDamping", "field": "k",
                             "coefficient": repr(c.turbulence_drag_damping)}})
    return fluid_dir


def near_bed_settings(c, seed: int) -> dict:
    """couplingProperties' nearBed (nearBedProfile.H): the log law at a bed grain's own
    height. z0 is the rough bed's (sediment.roughness_length_m) per unit diameter; the
    surface is where the fluid fraction crosses 0.7 (a solid fraction of half a bulk
    0.6), the reference cell the first one above it at 0.95; the eddies' walk, if
    asked, has T_L = 0.3 k/eps (the usual Lagrangian time of RANS particle
    dispersion) and the case's seed."""
    from scour.case import sediment
    return {"profile": c.near_bed_profile, "kappa": repr(sediment.KAPPA),
            "zeroPlaneOverDiameter": repr(c.near_bed_zero_plane_d50),
            "z0OverDiameter": repr(sediment.roughness_length_m(1.0)),
            "surfaceFluidFraction": "0.7", "clearFluidFraction": "0.95", "maxGain": "20",
            "fluctuations": "true" if c.near_bed_fluctuations else "false",
            "lagrangianTimeScale": "0.3", "seed": seed}


PILE_ROLES = {"inlet": "inlet", "outlet": "outlet", "sides": "symmetry", "top": "symmetry",
              "bed": "wall", "pile": "wall"}


def write_decomposition(fluid_dir: Path, ranks: int) -> None:
    """system/decomposeParDict: `ranks` slabs along z."""
    _write(Path(fluid_dir) / "system/decomposeParDict", {
        "numberOfSubdomains": ranks,
        "method": "simple",
        "coeffs": {"n": Vector(1, 1, ranks)},
    })


def channel_inflow(case: Case):
    """The pile channel's log-law inflow over the water depth, or a CaseError naming
    flow.mean_velocity_m_s when that current has no log layer (too slow, too shallow
    or too viscous for a turbulent channel flow). `scour check` asks it too."""
    from . import inflow_profile
    H = case.domain.max_m[2] - case.bed_top_m
    try:
        return inflow_profile.LogLawInflow(V_m_s=case.flow.mean_velocity_m_s, H_m=H,
                                           nu_m2_s=case.fluid.nu_m2_s)
    except ValueError as e:
        raise CaseError(f"flow.mean_velocity_m_s = {case.flow.mean_velocity_m_s:g} m/s over "
                        f"the {H:g} m water depth is no turbulent channel flow for the "
                        f"log-law inflow ({e}); raise the velocity or the depth") from None


def write_fields(case: Case, fluid_dir: Path) -> None:
    """0/ of the fluid case (needs constant/polyMesh for a pile channel's inlet)."""
    fluid_dir = Path(fluid_dir)
    model = case.fluid.turbulence
    if case.domain.kind == "box":
        patches = box_patches(case.domain)
        start = None
        if case.scene.kind == "periodic_bed" and any(case.flow.body_force_m_s2):
            from . import bed_channel_start
            start = bed_channel_start.fields(case)
            if model not in render_fields.RAS_MODELS:   # only U is a field of every model
                start = {"U": start["U"]}
        render_fields.write_fields(_write, fluid_dir, {p[0]: p[1] for p in patches}, model,
                                   wall_velocity={p[0]: p[3] for p in patches if p[3]},
                                   start=start)
        return
    from . import inflow_profile

    # Over a sand bed the current runs above the bed surface z_b; the inlet faces
    # in the bed get no inflow (the bed is held by the DEM's upstream wall). The bed
    # may be a user's script's (scene.kind none): the fluid needs only its top.
    z_b = case.bed_top_m
    prof = channel_inflow(case)
    faces = inflow_profile.read_patch_faces(fluid_dir)
    inflow = inflow_profile.inlet_values_above(prof, faces, z_b)
    render_fields.write_fields(_write, fluid_dir, PILE_ROLES, model, inflow,
                               at_rest=z_b > 0,
                               crossflow=case.flow.initial_crossflow_m_s)
