/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::yadeExchange

Description
    The wire side of YADE 2023.02a's FoamCoupling engine (serial-YADE mode,
    one YADE rank at world rank 0, K fluid ranks at world ranks 1..K). Every
    call is on MPI_COMM_WORLD; OpenFOAM's own traffic runs on the colour-1
    split made by the patched libPstream (K >= 2) or by start() (K = 1).

    Per exchange, in this order (protocol spec section 3.2):
      S1 receiveCount()      Bcast int n (10 or < 0: terminate), after
                             sleeping through most of the expected wait
                             for YADE (idleWait; idleSleepFraction 0: not)
      S2 receiveParticles()  Bcast 10 n doubles
      S3 findOwners()        n x Allreduce(MAX) of world rank / MPI_PROC_NULL
      S4 sendForces()        owner Sends 6 doubles per particle, tag 1005,
                             in increasing index (or 6 n Allreduce SUM)
      S5,S6 exchangeDeltaT() master Sends dtF (tag 1050); Bcast YADE's dt

SourceFiles
    yadeExchange.C

\*---------------------------------------------------------------------------*/

#ifndef yadeExchange_H
#define yadeExchange_H

#include "scalarList.H"
#include "labelList.H"
#include "boolList.H"
#include "vectorList.H"
#include "idleWait.H"

namespace Foam
{
namespace yade
{

class yadeExchange
{
    // Private data

        //- MPI was initialised here (K = 1, no -parallel): finalise it here
        bool ownsMpi_;

        int worldRank_;
        int worldSize_;

        //- Treat killMPI()'s 10 as terminate (else only a negative count)
        bool tenTerminates_;

        //- Sum forces with Allreduce (YADE isGaussianInterp = True)
        bool gaussianSum_;

        //- Count of the current exchange
        label nParticles_;

        //- Particle records of the current exchange, 10 per particle
        List<double> records_;

        //- Owner world rank per particle (< 0: found nowhere)
        List<int> owners_;

        //- The sleep before S1, and the waits it is estimated from
        idleWait idle_;


public:

    // Constructors

        //- Initialise MPI when OpenFOAM did not (K = 1) and check the
        //  layout; sleep idleSleepFraction of the expected wait before S1
        yadeExchange
        (
            bool tenTerminates,
            bool gaussianSum,
            label nFluidRanks,
            scalar idleSleepFraction
        );

    //- Destructor: finalises MPI if it was initialised here
    ~yadeExchange();


    // Member Functions

        int worldRank() const { return worldRank_; }
        bool isFluidMaster() const { return worldRank_ == 1; }

        //- S1: returns false when YADE says the run is over
        bool receiveCount();

        //- The sleep before S1 (slept(): before the last one, s)
        const idleWait& idle() const { return idle_; }

        //- S2
        void receiveParticles();

        label size() const { return nParticles_; }

        //- Record entries of particle i
        vector position(label i) const;
        vector velocity(label i) const;
        vector omega(label i) const;
        scalar radius(label i) const;

        //- S3: locallyFound[i] says whether this rank holds particle i
        void findOwners(const boolList& locallyFound);

        //- Owner world rank of particle i (< 0: found nowhere)
        int owner(label i) const { return owners_[i]; }
        bool ownedHere(label i) const { return owners_[i] == worldRank_; }

        //- S4: force and torque on each particle (only owners' entries used)
        void sendForces(const vectorList& force, const vectorList& torque);

        //- S5 + S6: returns YADE's dt
        double exchangeDeltaT(double dtFluid);
};

} // End namespace yade
} // End namespace Foam

#endif
