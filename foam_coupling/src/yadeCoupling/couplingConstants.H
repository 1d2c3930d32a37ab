/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Description
    The physical constants every part of the coupling uses, read once:
    rhoFluid, rhoParticle and g from couplingProperties, the added-mass
    coefficient from its sub-dictionary forces, and nu from the solver's
    transport model (constant/transportProperties; not repeated in
    couplingProperties). OpenFOAM's kinematic p and nu times rhoF give SI
    forces.

\*---------------------------------------------------------------------------*/

#ifndef yadeCouplingConstants_H
#define yadeCouplingConstants_H

#include "scalar.H"
#include "vector.H"

namespace Foam
{
namespace yade
{

struct couplingConstants
{
    //- Fluid density, kg/m3
    scalar rhoF;

    //- Grain density, kg/m3 (0: not given)
    scalar rhoP;

    //- Kinematic viscosity, m2/s
    scalar nu;

    //- Gravity, m/s2
    vector g;

    //- Added-mass coefficient C_m (0: no added mass)
    scalar Cm;
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
