# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The DEM cycle as an engine list, in order, each engine labelled."""
from yadeimport import (ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, Bo1_Wall_Aabb,
                        Bo1_Facet_Aabb, InteractionLoop, Ig2_Sphere_Sphere_ScGeom,
                        Ig2_Wall_Sphere_ScGeom, Ig2_Facet_Sphere_ScGeom,
                        Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic,
                        NewtonIntegrator, O)


def dem_engines(case):
    """Contacts and integration, without the coupling (used while grains settle).

    A scene of one body (a lone sphere, no floor) can have no contact: it gets
    no collider and no contact loop (`contacts_needed`)."""
    contacts = [
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()],
                              label="collider"),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
            [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
            [Law2_ScGeom_ViscElPhys_Basic()],
            label="contacts"),
    ] if contacts_needed() else []
    return [ForceResetter(label="reset")] + contacts + [
        # No numerical damping: dissipation is the dashpot's and the fluid's.
        NewtonIntegrator(gravity=tuple(case["run"]["gravity_m_s2"]), damping=0.0,
                         label="newton"),
    ]


def contacts_needed():
    """More than one body in the scene (call after the scene is built)."""
    return len(O.bodies) > 1


def coupled_engines(case, foam_coupling, guard, monitor, progress):
    """Insert the coupling after the contacts, before the integrator.

    guard, monitor and progress are the caller's PyRunners: guard runs on exchange
    iterations just ahead of FoamCoupling, the only moment the coupled id list may
    change (protocol spec 3.8); monitor after the integrator; progress last.
    """
    eng = dem_engines(case)
    k = len(eng) - 1          # the coupling goes just before the integrator
    return eng[:k] + [guard, foam_coupling] + eng[k:] + [monitor, progress]
