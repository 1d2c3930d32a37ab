# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The OpenFOAM layer: every PyFoam user and OpenFOAM file writer or reader.

    render_foam.py    the fluid case of a run: system/, constant/ (couplingProperties)
    render_fields.py  0/ fields and the turbulence dictionary
    block_mesh.py     system/blockMeshDict of a pile channel
    inflow_profile.py the log-law inflow and the inlet faces it is written on
    render_dpmfoam.py the same case for OpenFOAM's DPMFoam (the bench's peer)
"""
