/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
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
