/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::couplingDiagnostics

Description
    What the coupling reports, none of which changes the solution:

      - the momentum balance of each exchange, |sum F_c + int rho_f f dV| /
        sum |F_c|, in postProcessing/momentumBalance.dat (a warning above
        1e-8 for explicit drag, where it must hold to round-off);
      - the wall time of each exchange stage, one log line per exchange
        ("Coupling: N grains, stage wall s: ...", read by
        scour/bench/timings.py; "receive" holds this rank's wait for YADE's
        DEM steps, "slept" the part of it spent asleep, idleWait.H);
      - a warning when YADE's steps per exchange do not add up to the fluid
        step (the clocks drift apart), and when grains leave the mesh;
      - each grain's forces at the write times,
        postProcessing/particles/<time>.csv.

    Settings: the sub-dictionary diagnostics of couplingProperties
        checkMomentumBalance   BOOL

SourceFiles
    couplingDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef yadeCouplingDiagnostics_H
#define yadeCouplingDiagnostics_H

#include "fvMesh.H"
#include "OFstream.H"
#include "yadeExchange.H"
#include "grainForces.H"
#include "fluidSources.H"

namespace Foam
{
namespace yade
{

//- Wall time of the stages of one exchange, s
struct stageTimes
{
    scalar receive = 0;
    //- Part of receive asleep before the count broadcast
    scalar slept = 0;
    scalar locate = 0;
    scalar map = 0;
    //- Sampling the fluid at the grains, then computing their forces (of
    //  which the wall terms and the history part): all in forces
    scalar forces = 0;
    scalar sample = 0;
    scalar wall = 0;
    scalar history = 0;
    scalar send = 0;
    scalar sources = 0;
};


class couplingDiagnostics
{
    // Private data

        const fvMesh& mesh_;
        bool checkBalance_;
        autoPtr<OFstream> balanceFile_;
        scalar maxBalanceError_;
        bool dtWarned_;

        //- Lost grains last reported (a warning only when it changes)
        label lastLost_;


public:

    // Constructors

        couplingDiagnostics(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Compare the grains' coupled forces with the sources' integral
        void checkMomentumBalance
        (
            const yadeExchange& grains,
            const grainForces& forces,
            const fluidSources& sources,
            const volVectorField& U
        );

        //- Warn once when YADE's dt times its steps is not the fluid's dt
        void checkClocks(const scalar dtFluid, const scalar dtYade);

        //- The per-exchange stage line
        void printStages
        (
            const label nGrains,
            const stageTimes& t,
            const label nRebuilt,
            const label nKept
        ) const;

        //- Warn about grains outside the fluid mesh (no force, no source)
        void reportLost(const yadeExchange& grains, const label nLost);

        //- Every grain's forces, one CSV per write time (the master writes)
        void writeParticles
        (
            const yadeExchange& grains,
            const grainForces& forces
        ) const;

        //- Largest |sum F + integral source| / sum |F| seen so far
        scalar maxBalanceError() const { return maxBalanceError_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
