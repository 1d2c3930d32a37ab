/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::particleCoupling

Description
    Everything the fluid does with YADE's grains in one exchange, in stages,
    each its own class:

      S1-S2     receive the grains               yadeExchange
      locate    each grain's cell, and its owner
                elected over all ranks (S3)      particleLocator
      map       per grain its cells and weights,
                and the fluid fraction eps       kernelMap
      forces    the fluid sampled at the grains  fluidSampler
                on the undisturbed slip          undisturbedHistory
                drag, pressure, buoyancy, added
                mass, history, wall; torque      grainForces
      S4-S6     forces to YADE, dt both ways     yadeExchange
      sources   the coupled part's reaction      fluidSources
      reports   balance, stage times, CSV        couplingDiagnostics

    Settings: constant/couplingProperties, one sub-dictionary per model
    (drag, kernel, sampling, undisturbed, history, wall, forces, exchange,
    diagnostics) and the constants rhoFluid, rhoParticle, g,
    addedMassCoefficient and displacementFlow; the viscosity is the solver's
    (transportProperties). Cross-checks between settings are the case
    loader's (scour/case.py); here each name is checked against its models.

SourceFiles
    particleCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef yadeParticleCoupling_H
#define yadeParticleCoupling_H

#include "fvCFD.H"
#include "yadeExchange.H"
#include "couplingConstants.H"
#include "particleLocator.H"
#include "kernelMap.H"
#include "fluidSampler.H"
#include "nearBedProfile.H"
#include "undisturbedHistory.H"
#include "grainForces.H"
#include "fluidSources.H"
#include "couplingDiagnostics.H"

namespace Foam
{
namespace yade
{

class particleCoupling
{
    // Private data

        const fvMesh& mesh_;
        volScalarField& alpha_;
        const volVectorField& U_;

        //- constant/couplingProperties
        IOdictionary dict_;
        couplingConstants constants_;

        //- d(eps)/dt in the continuity equation (the grains' displacement flow)
        bool displacementFlow_;

        particleLocator locator_;
        kernelMap map_;
        fluidSampler sampler_;
        nearBedProfile nearBed_;
        undisturbedHistory history_;
        grainForces forces_;
        fluidSources sources_;

        //- The wire protocol; MPI starts here for K = 1
        autoPtr<yadeExchange> exchange_;
        autoPtr<couplingDiagnostics> diagnostics_;

        label nExchanges_;
        bool lastExchangeWrote_;


    // Private Member Functions

        //- The constants, nu from the transport model
        static couplingConstants readConstants
        (
            const dictionary& dict,
            const dimensionedScalar& nu
        );


public:

    // Constructors

        //- The coupling of these fields, with the transport model's viscosity
        particleCoupling
        (
            const fvMesh& mesh,
            const volVectorField& U,
            const volScalarField& p,
            volScalarField& alpha,
            volVectorField& fPart,
            volScalarField& Kimp,
            volVectorField& KUp,
            const volVectorField& DUDt,
            const dimensionedScalar& nu
        );


    // Member Functions

        //- Whether the added mass needs DU/Dt
        bool needDUDt() const { return constants_.Cm > 0; }
        bool displacementFlow() const { return displacementFlow_; }
        bool implicitDrag() const { return forces_.implicitDrag(); }

        //- One exchange with YADE (S1-S6) and the source terms for this step.
        //  Returns false when YADE has ended the run.
        bool exchange();

        //- Whether the last exchange fell on a write time (its grains written)
        bool lastExchangeWasWriteTime() const { return lastExchangeWrote_; }

        //- Largest |sum F + integral source| / sum |F| seen so far
        scalar maxBalanceError() const
        {
            return diagnostics_->maxBalanceError();
        }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
