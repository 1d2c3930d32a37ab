# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Case description -> a DPMFoam case (OpenFOAM v1912's own Euler-Lagrange solver).

For `scour bench settling`: the same box, mesh, fluid, sphere, start point, gravity,
time step and end time as one of our single-sphere cases, but DPMFoam's own particle
model, modelled on the baseline in ../shared/baselines/dpmfoam (its README and
template/): sphereDrag + gravity (with buoyancy) + pressureGradient, cellPoint
sampling, semi-implicit momentum source, PIMPLE 1 outer / 2 pressure correctors,
and a Hertz spring-dashpot wall contact that stops the sphere at the floor.

The fluid fraction: DPMFoam sets alpha_c = max(1 - theta, 1 - alphaMax), theta being
the particle volume put in the one cell that holds the centre. Its default
(alphaMax 0.99) runs away at every cell-face crossing on these meshes, so the
baseline's best stable setting is alphaMax = 1e-6, which pins alpha_c at 1: a
point particle with two-way momentum coupling. That is the default here
(ALPHA_MAX_UNITY); pass alpha_max=0.99 for DPMFoam's own default.

All dictionaries are plain text from nested Python values (see _entries); the test
reads them back with PyFoam.
"""
from __future__ import annotations

import math
from pathlib import Path

from scour.case import Case
from scour.core.atomic import write_text

ALPHA_MAX_UNITY = 1e-6     # alpha_c >= 1 - 1e-6: the fluid fraction forced to 1
ALPHA_MAX_DEFAULT = 0.99   # DPMFoam's usual value (runs away here, see the baseline)
PHASE = "water"            # DPMFoam's continuous-phase name (fields U.water, alpha.water)
# A centre exactly on a cell face/vertex is ambiguous for the cell search; move it by
# this much (the baseline used 0.1500001 m for the paper box's axis).
FACE_NUDGE_M = 1e-7

# DPMFoam's contact: Hertz, E = 1e8 Pa, nu 0.35 (sphere) / 0.23 (wall), dashpot
# alpha = 2 (dry restitution ~0.002: the sphere stops at first contact; baseline note 6).
SPHERE_YOUNG_PA, SPHERE_POISSON = 1e8, 0.35
WALL_YOUNG_PA, WALL_POISSON, WALL_DASHPOT_ALPHA, WALL_FRICTION = 1e8, 0.23, 2.0, 0.3

BANNER = "// Written by scour.render_dpmfoam from the case description; do not edit.\n"


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "(" + " ".join(_fmt(x) for x in v) + ")"
    return str(v)


def _entries(d: dict, indent: int = 0) -> str:
    """OpenFOAM dictionary text: dict -> sub-dictionary, None -> bare keyword
    (`gravity;`), list/tuple -> (a b c), anything else -> `key value;`."""
    pad = " " * indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append(f"{pad}{k}\n{pad}{{\n{_entries(v, indent + 4)}{pad}}}\n")
        elif v is None:
            out.append(f"{pad}{k};\n")
        else:
            out.append(f"{pad}{k} {_fmt(v)};\n")
    return "".join(out)


def _write(path: Path, cls: str, entries: dict, location: str = "") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    header = {"version": "2.0", "format": "ascii", "class": cls}
    if location:
        header["location"] = f'"{location}"'
    header["object"] = path.name
    write_text(path, BANNER + "FoamFile\n{\n" + _entries(header, 4) + "}\n\n" + _entries(entries))


def start_position(case: Case) -> list:
    """The sphere centre, moved by FACE_NUDGE_M off any cell face it sits on."""
    dom = case.domain
    p = [float(x) for x in case.scene.centre_m]
    for k in range(3):
        h = dom.cell_size_m[k]
        s = (p[k] - dom.min_m[k]) / h
        if abs(s - round(s)) * h < 1e-9:
            p[k] += FACE_NUDGE_M
    return p


def write_case(case: Case, case_dir: Path, *, alpha_max: float = ALPHA_MAX_UNITY,
               drag: str = "sphereDrag", end_time_s: float | None = None,
               write_interval_s: float | None = None) -> dict:
    """Write 0/, constant/ and system/ of a DPMFoam case for a single-sphere case.

    end_time_s defaults to case.run.end_time_s; write_interval_s (fields and the
    lagrangian positions) to 0.1 s or the end time if shorter. Returns what was
    written: cells, dt_s, end_time_s, write_interval_s, start_m, alpha_max, drag.
    """
    if case.scene.kind != "single_sphere":
        raise ValueError(f"DPMFoam bench cases are single spheres, not {case.scene.kind!r}")
    case_dir = Path(case_dir)
    dom, f, g = case.domain, case.fluid, case.grains
    dt = case.coupling.dt_fluid_s
    end = case.run.end_time_s if end_time_s is None else end_time_s
    n_steps = int(round(end / dt))
    end = n_steps * dt
    wint = min(0.1, end) if write_interval_s is None else write_interval_s
    wint = max(1, int(round(wint / dt))) * dt
    start = start_position(case)

    # ---- system -----------------------------------------------------------
    _write(case_dir / "system/controlDict", "dictionary", {
        "application": "DPMFoam",
        "startFrom": "startTime", "startTime": 0,
        "stopAt": "endTime", "endTime": repr(end),
        "deltaT": repr(dt),
        # timeStep control: runTime control with a float interval can skip a write
        "writeControl": "timeStep", "writeInterval": int(round(wint / dt)),
        "purgeWrite": 0, "writeFormat": "ascii", "writePrecision": 12,
        "writeCompression": "off", "timeFormat": "general", "timePrecision": 10,
        "runTimeModifiable": "false", "adjustTimeStep": "no",
        # OpenFOAM's own clocks (uniform/profiling at each write): where DPMFoam's
        # time goes, for the side-by-side profile in scour bench settling
        "profiling": {"active": "true", "cpuInfo": "false", "memInfo": "false",
                      "sysInfo": "false"},
    }, "system")
    x0, x1, nc = dom.min_m, dom.max_m, dom.cells
    verts = [(x0[0], x0[1], x0[2]), (x1[0], x0[1], x0[2]), (x1[0], x1[1], x0[2]),
             (x0[0], x1[1], x0[2]), (x0[0], x0[1], x1[2]), (x1[0], x0[1], x1[2]),
             (x1[0], x1[1], x1[2]), (x0[0], x1[1], x1[2])]
    _write(case_dir / "system/blockMeshDict", "dictionary", {
        "convertToMeters": 1,
        "vertices": "\n(\n" + "".join(f"    {_fmt([float(c) for c in v])}\n" for v in verts) + ")",
        "blocks": f"\n(\n    hex (0 1 2 3 4 5 6 7) ({nc[0]} {nc[1]} {nc[2]}) "
                  "simpleGrading (1 1 1)\n)",
        "edges": "()",
        "boundary": "\n(\n"
                    "    bottom { type wall; faces ((0 3 2 1)); }\n"
                    "    top    { type wall; faces ((4 5 6 7)); }\n"
                    "    walls  { type wall; faces ((0 1 5 4) (2 3 7 6) (1 2 6 5) (3 0 4 7)); }\n"
                    ")",
        "mergePatchPairs": "()",
    }, "system")
    U, a = f"U.{PHASE}", f"alpha.{PHASE}"
    _write(case_dir / "system/fvSchemes", "dictionary", {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": "Gauss linear"},
        "divSchemes": {
            "default": "none",
            f"div(alphaPhi.{PHASE},{U})": "Gauss linearUpwindV unlimited",
            f"div((({a}*nuEff.{PHASE})*dev2(T(grad({U})))))": "Gauss linear",
        },
        "laplacianSchemes": {"default": "Gauss linear corrected"},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "corrected"},
    }, "system")
    _write(case_dir / "system/fvSolution", "dictionary", {
        "solvers": {
            "p": {"solver": "GAMG", "tolerance": 1e-7, "relTol": 0.01,
                  "smoother": "GaussSeidel"},
            "pFinal": {"solver": "GAMG", "tolerance": 1e-7, "relTol": 0,
                       "smoother": "GaussSeidel"},
            f'"{U}.*"': {"solver": "smoothSolver", "smoother": "symGaussSeidel",
                         "tolerance": 1e-7, "relTol": 0},
        },
        "PIMPLE": {"nOuterCorrectors": 1, "nCorrectors": 2, "momentumPredictor": "yes",
                   "nNonOrthogonalCorrectors": 0, "pRefCell": 0, "pRefValue": 0},
        "relaxationFactors": {},
    }, "system")

    # ---- constant -----------------------------------------------------------
    _write(case_dir / "constant/transportProperties", "dictionary", {
        "continuousPhase": PHASE,
        f"rho.{PHASE}": repr(float(f.rho_kg_m3)),
        "transportModel": "Newtonian",
        "nu": repr(f.nu_m2_s),
    }, "constant")
    _write(case_dir / f"constant/turbulenceProperties.{PHASE}", "dictionary",
           {"simulationType": "laminar"}, "constant")
    _write(case_dir / "constant/g", "uniformDimensionedVectorField", {
        "dimensions": "[0 1 -2 0 0 0 0]",
        "value": [float(x) for x in case.run.gravity_m_s2],
    }, "constant")
    write_text(case_dir / "constant/kinematicCloudPositions",
               BANNER + "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
               "    class vectorField;\n    object kinematicCloudPositions;\n}\n\n"
               f"(\n{_fmt(start)}\n)\n")
    # Longest contact-free distance the pair search needs: one diameter.
    d = g.diameter_m
    _write(case_dir / "constant/kinematicCloudProperties", "dictionary", {
        "solution": {
            "active": True, "coupled": True, "transient": "yes",
            "cellValueSourceCorrection": "off",
            "interpolationSchemes": {f"rho.{PHASE}": "cell", U: "cellPoint",
                                     f"mu.{PHASE}": "cell", "DUcDt": "cellPoint"},
            "integrationSchemes": {"U": "Euler"},
            "sourceTerms": {"schemes": {"U": "semiImplicit 1"}},
        },
        "constantProperties": {
            "parcelTypeId": 1, "rhoMin": 1e-15, "minParcelMass": 1e-15,
            "rho0": float(g.rho_kg_m3),
            "youngsModulus": SPHERE_YOUNG_PA, "poissonsRatio": SPHERE_POISSON,
            "constantVolume": False,
            "alphaMax": float(alpha_max),
        },
        "subModels": {
            "particleForces": {drag: None, "gravity": None,
                               "pressureGradient": {"U": U}},
            "injectionModels": {"sphere": {
                "type": "manualInjection", "massTotal": 0, "parcelBasisType": "fixed",
                "nParticle": 1, "SOI": 0, "positionsFile": '"kinematicCloudPositions"',
                "U0": [float(v) for v in case.scene.velocity_m_s],
                "sizeDistribution": {"type": "fixedValue",
                                     "fixedValueDistribution": {"value": float(d)}},
            }},
            "dispersionModel": "none",
            # Fallback only (the centre crossing a wall face); the contact model acts first.
            "patchInteractionModel": "standardWallInteraction",
            "standardWallInteractionCoeffs": {"type": "rebound", "e": 0, "mu": 0},
            "heatTransferModel": "none",
            "surfaceFilmModel": "none",
            "collisionModel": "pairCollision",
            "pairCollisionCoeffs": {
                "maxInteractionDistance": float(d),
                "writeReferredParticleCloud": "no",
                "pairModel": "pairSpringSliderDashpot",
                "pairSpringSliderDashpotCoeffs": {
                    "useEquivalentSize": "no", "alpha": 0.02, "b": 1.5, "mu": 0.1,
                    "cohesionEnergyDensity": 0, "collisionResolutionSteps": 12},
                "wallModel": "wallSpringSliderDashpot",
                "wallSpringSliderDashpotCoeffs": {
                    "useEquivalentSize": "no", "collisionResolutionSteps": 12,
                    "youngsModulus": WALL_YOUNG_PA, "poissonsRatio": WALL_POISSON,
                    "alpha": WALL_DASHPOT_ALPHA, "b": 1.5, "mu": WALL_FRICTION,
                    "cohesionEnergyDensity": 0},
                "U": U,
            },
            "stochasticCollisionModel": "none",
            "radiation": "off",
        },
        "cloudFunctions": {},
    }, "constant")

    # ---- 0 --------------------------------------------------------------------
    walls = ("bottom", "top", "walls")
    _write(case_dir / f"0/{U}", "volVectorField", {
        "dimensions": "[0 1 -1 0 0 0 0]",
        "internalField": "uniform (0 0 0)",
        "boundaryField": {w: {"type": "noSlip"} for w in walls},
    }, "0")
    _write(case_dir / "0/p", "volScalarField", {
        "dimensions": "[0 2 -2 0 0 0 0]",
        "internalField": "uniform 0",
        "boundaryField": {w: {"type": "fixedFluxPressure", "value": "uniform 0"}
                          for w in walls},
    }, "0")
    return {"cells": dom.n_cells, "dt_s": dt, "end_time_s": end, "write_interval_s": wint,
            "start_m": start, "alpha_max": float(alpha_max), "drag": drag,
            "n_steps": n_steps, "sphere_volume_over_cell": (math.pi * d ** 3 / 6)
            / math.prod(dom.cell_size_m)}
