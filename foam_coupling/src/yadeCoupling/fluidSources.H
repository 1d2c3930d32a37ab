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

Class
    Foam::yade::fluidSources

Description
    The grains' reaction in the fluid, spread with their kernel weights:

        f_c = -sum_i w_ic F_c,i / (rho_f V_c)    (m/s2, per unit fluid mass)

    F_c the coupled force (grainForces). Explicit, or with the drag part as
    an implicit coefficient Kimp = sum_i w_ic K_i/(rho_f V_c) (1/s) on U and
    its particle-velocity part KUp (m/s2): -K (U_c - v), implicit in U_c,
    explicit in v.

SourceFiles
    fluidSources.C

\*---------------------------------------------------------------------------*/

#ifndef yadeFluidSources_H
#define yadeFluidSources_H

#include "volFields.H"
#include "yadeExchange.H"
#include "kernelMap.H"
#include "grainForces.H"

namespace Foam
{
namespace yade
{

class fluidSources
{
    // Private data

        const fvMesh& mesh_;
        scalar rhoF_;
        volVectorField& fPart_;
        volScalarField& Kimp_;
        volVectorField& KUp_;


public:

    // Constructors

        fluidSources
        (
            const fvMesh& mesh,
            const scalar rhoF,
            volVectorField& fPart,
            volScalarField& Kimp,
            volVectorField& KUp
        );


    // Member Functions

        //- Build fPart, Kimp, KUp from this exchange's forces
        void spread
        (
            const yadeExchange& grains,
            const kernelMap& map,
            const grainForces& forces
        );

        //- Integral of rho_f f dV over all ranks (N) at the velocity U
        vector integral(const volVectorField& U) const;
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
