# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Initial and boundary fields (0/) and the turbulence model (constant/turbulenceProperties).

Boundary conditions follow each patch's role, not its name, so the closed box of
the settling cases and the pile channel share one table:

    role      U                   p               k, omega            nut
    wall      noSlip              zeroGradient    wall functions      Spalding wall fn
    inlet     fixedValue (face)   zeroGradient    fixedValue (face)   calculated
    outlet    inletOutlet         fixedValue 0    inletOutlet         calculated
    symmetry  symmetry            symmetry        symmetry            symmetry
    cyclic    cyclic              cyclic          cyclic              cyclic

A moving wall (a box face with domain.wall_velocity_*) is a wall whose U is its fixed
velocity instead of noSlip.

Inlet values come face by face from scour.foam.inflow_profile (the exact face mean of
the log law, so the inflow flux is V W H); decomposePar splits them for K ranks.
"""
from __future__ import annotations

from pathlib import Path

from PyFoam.Basics.DataStructures import Field, Vector

TURBULENCE_MODELS = ("laminar", "kOmegaSST", "WALE")
RAS_MODELS = ("kOmegaSST",)
LES_MODELS = ("WALE",)
ROLES = ("wall", "inlet", "outlet", "symmetry", "cyclic")


def fields_of(model: str) -> tuple:
    """The turbulence fields a model reads from 0/."""
    if model in RAS_MODELS:
        return ("k", "omega", "nut")
    if model in LES_MODELS:
        return ("nut",)
    return ()


def turbulence_properties(model: str) -> dict:
    if model not in TURBULENCE_MODELS:
        raise ValueError(f"turbulence model {model!r}: must be one of {TURBULENCE_MODELS}")
    if model == "laminar":
        return {"simulationType": "laminar"}
    if model in RAS_MODELS:
        return {"simulationType": "RAS",
                "RAS": {"RASModel": model, "turbulence": "on", "printCoeffs": "on"}}
    # Cube-root volume filter width: the O-grid cells are stretched, and the van
    # Driest damping of the default wall treatment needs a resolved wall layer
    # that a 10-minute mesh does not have.
    return {"simulationType": "LES",
            "LES": {"LESModel": model, "turbulence": "on", "printCoeffs": "on",
                    "delta": "cubeRootVol", "cubeRootVolCoeffs": {"deltaCoeff": 1}}}


def _values(a) -> str:
    from .inflow_profile import nonuniform_list
    return nonuniform_list(a)


def boundary_fields(patches: dict, model: str, inflow=None, wall_velocity=None) -> dict:
    """{field: {patch: bc dict}} for U, p and the model's turbulence fields.

    patches: {name: role}; inflow: None, or per-face inlet values in the patch's
    face order (scour.foam.inflow_profile.inlet_values): U (N, 3), k, omega, nut (N,);
    wall_velocity: {wall patch: [ux, uy, uz]} for the walls that move.
    """
    wall_velocity = wall_velocity or {}
    for name, role in patches.items():
        if role not in ROLES:
            raise ValueError(f"patch {name!r}: role {role!r} must be one of {ROLES}")
    if "inlet" in patches.values() and inflow is None:
        raise ValueError("an inlet patch needs an inflow profile")
    out = {f: {} for f in ("U", "p") + fields_of(model)}
    for name, role in patches.items():
        if role == "cyclic":
            for f in out:
                out[f][name] = {"type": "cyclic"}
            continue
        if role == "wall":
            out["U"][name] = ({"type": "fixedValue", "value": Field(Vector(*wall_velocity[name]))}
                              if name in wall_velocity else {"type": "noSlip"})
            out["p"][name] = {"type": "zeroGradient"}
        elif role == "inlet":
            out["U"][name] = {"type": "fixedValue", "value": _values(inflow["U"])}
            out["p"][name] = {"type": "zeroGradient"}
        elif role == "outlet":
            out["U"][name] = {"type": "inletOutlet", "inletValue": Field(Vector(0, 0, 0)),
                              "value": Field(Vector(0, 0, 0))}
            out["p"][name] = {"type": "fixedValue", "value": Field(0)}
        else:
            out["U"][name] = {"type": "symmetry"}
            out["p"][name] = {"type": "symmetry"}
        for f in fields_of(model):
            out[f][name] = _turbulence_bc(f, role, model, inflow, name)
    return out


def _turbulence_bc(f: str, role: str, model: str, inflow, name: str) -> dict:
    if role == "symmetry":
        return {"type": "symmetry"}
    mean = float(inflow[f].mean()) if inflow is not None else (0.0 if f == "nut" else 1e-10)
    if f == "nut":
        if role == "wall":
            # Spalding's law covers y+ from the viscous layer to the log layer,
            # so coarse and fine meshes use one treatment (LES and RAS alike).
            return {"type": "nutUSpaldingWallFunction", "value": Field(0)}
        if role == "inlet":
            return {"type": "calculated", "value": _values(inflow["nut"])}
        return {"type": "calculated", "value": Field(mean)}
    if role == "wall":
        wf = {"k": "kqRWallFunction", "omega": "omegaWallFunction"}[f]
        return {"type": wf, "value": Field(mean)}
    if role == "inlet":
        return {"type": "fixedValue", "value": _values(inflow[f])}
    return {"type": "inletOutlet", "inletValue": Field(mean), "value": Field(mean)}


DIMENSIONS = {"U": "[0 1 -1 0 0 0 0]", "p": "[0 2 -2 0 0 0 0]", "k": "[0 2 -2 0 0 0 0]",
              "omega": "[0 0 -1 0 0 0 0]", "nut": "[0 2 -1 0 0 0 0]"}


def internal_values(model: str, inflow=None, at_rest: bool = False) -> dict:
    """Uniform initial values: the fluid at rest, or the inflow's face mean.

    at_rest: U = 0 even with an inflow (a sand bed: a uniform start would blow
    through the bed at the mean velocity; from rest the pressure solve sets up the
    flow over it at the first step)."""
    vals = {"U": Vector(0, 0, 0), "p": 0, "nut": 0, "k": 1e-10, "omega": 1.0}
    if inflow is not None:
        if not at_rest:
            vals["U"] = Vector(float(inflow["U"][:, 0].mean()), 0, 0)
        for f in ("k", "omega", "nut"):
            vals[f] = float(inflow[f].mean())
    return vals


def write_fields(write, fluid_dir: Path, patches: dict, model: str, inflow=None,
                 at_rest: bool = False, crossflow: float = 0.0, wall_velocity=None,
                 start=None) -> None:
    """write(path, entries, cls, location): render_foam's dictionary writer.
    start: {field: per-cell values} that replace the uniform initial values."""
    bcs = boundary_fields(patches, model, inflow, wall_velocity)
    init = internal_values(model, inflow, at_rest)
    if crossflow:
        init["U"] = Vector(init["U"][0], float(crossflow), init["U"][2])
    if at_rest and inflow is not None:
        for f in ("k", "omega", "nut"):
            init[f] = float(inflow[f].mean())
    for f, bc in bcs.items():
        cls = "volVectorField" if f == "U" else "volScalarField"
        value = _values(start[f]) if start and f in start else Field(init[f])
        write(Path(fluid_dir) / "0" / f, {"dimensions": DIMENSIONS[f],
                                          "internalField": value,
                                          "boundaryField": bc}, cls, "0")
