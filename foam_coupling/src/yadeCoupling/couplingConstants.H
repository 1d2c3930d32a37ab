/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    This file is part of scour's OpenFOAM coupling, built on OpenFOAM.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any later
    version.

    It is distributed in the hope that it will be useful, but WITHOUT ANY
    WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
    FOR A PARTICULAR PURPOSE.  See the GNU General Public License for more
    details.

    You should have received a copy of the GNU General Public License along
    with it.  If not, see <http://www.gnu.org/licenses/>.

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
