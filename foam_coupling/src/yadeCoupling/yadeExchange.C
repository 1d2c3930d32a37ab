/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
    YADE 2023.02a FoamCoupling wire protocol, fluid side (serial-YADE mode).
\*---------------------------------------------------------------------------*/

#include <mpi.h>

#include "yadeExchange.H"
#include "mpiTags.H"
#include "error.H"
#include "Pstream.H"

namespace Foam
{
namespace yade
{

yadeExchange::yadeExchange
(
    bool tenTerminates,
    bool gaussianSum,
    label nFluidRanks,
    scalar idleSleepFraction
)
:
    ownsMpi_(false),
    worldRank_(-1),
    worldSize_(0),
    tenTerminates_(tenTerminates),
    gaussianSum_(gaussianSum),
    nParticles_(0),
    idle_(idleSleepFraction)
{
    int initialised = 0;
    MPI_Initialized(&initialised);

    if (!initialised)
    {
        if (Pstream::parRun())
        {
            FatalErrorInFunction
                << "running -parallel but MPI is not initialised" << exit(FatalError);
        }
        // K = 1 without -parallel: OpenFOAM never touches MPI, so start it here
        // and take part in the one collective split YADE's initMPI() waits for.
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
        ownsMpi_ = true;
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm fluidComm;
        MPI_Comm_split(MPI_COMM_WORLD, fluidColour, rank, &fluidComm);
    }
    // With -parallel the patched libPstream has already split WORLD (colour 1);
    // splitting again would put later collectives on WORLD out of step.

    MPI_Comm_rank(MPI_COMM_WORLD, &worldRank_);
    MPI_Comm_size(MPI_COMM_WORLD, &worldSize_);

    if (worldSize_ - nFluidRanks != 1)
    {
        FatalErrorInFunction
            << "MPI world has " << worldSize_ << " ranks and " << nFluidRanks
            << " are fluid ranks: YADE must run as exactly one rank, first in"
            << " the mpiexec line (mpiexec -n 1 yade ... : -n K scourFoam)."
            << " With -parallel the fluid ranks need the patched libPstream"
            << " first on LD_LIBRARY_PATH." << exit(FatalError);
    }
    if (Pstream::master() && worldRank_ != fluidMasterRank)
    {
        FatalErrorInFunction
            << "the fluid master is world rank " << worldRank_
            << "; YADE expects it at world rank 1" << exit(FatalError);
    }
}


yadeExchange::~yadeExchange()
{
    if (ownsMpi_)
    {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised)
        {
            MPI_Finalize();
        }
    }
}


bool yadeExchange::receiveCount()
{
    int n = 0;
    // Most of the wait for YADE's DEM steps asleep, the rest in the blocking
    // Bcast (YADE's side is fixed: no nonblocking collective to match it)
    idle_.begin();
    MPI_Bcast(&n, 1, MPI_INT, yadeRank, MPI_COMM_WORLD);
    idle_.end();
    if (n < 0 || (tenTerminates_ && n == killMpiCount))
    {
        nParticles_ = 0;
        return false;
    }
    nParticles_ = n;
    return true;
}


void yadeExchange::receiveParticles()
{
    records_.setSize(recordSize*nParticles_);
    if (nParticles_ > 0)
    {
        MPI_Bcast
        (
            records_.data(), recordSize*nParticles_, MPI_DOUBLE,
            yadeRank, MPI_COMM_WORLD
        );
    }
}


vector yadeExchange::position(label i) const
{
    const double* r = &records_[recordSize*i];
    return vector(r[0], r[1], r[2]);
}


vector yadeExchange::velocity(label i) const
{
    const double* r = &records_[recordSize*i];
    return vector(r[3], r[4], r[5]);
}


vector yadeExchange::omega(label i) const
{
    const double* r = &records_[recordSize*i];
    return vector(r[6], r[7], r[8]);
}


scalar yadeExchange::radius(label i) const
{
    return records_[recordSize*i + 9];
}


void yadeExchange::findOwners(const boolList& locallyFound)
{
    owners_.setSize(nParticles_);
    // One collective per particle, same order on every rank (protocol 3.4).
    // Not found: MPI_PROC_NULL, never 0 or -1, which hang YADE.
    for (label i = 0; i < nParticles_; ++i)
    {
        int mine = locallyFound[i] ? worldRank_ : MPI_PROC_NULL;
        int owner = MPI_PROC_NULL;
        MPI_Allreduce(&mine, &owner, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        owners_[i] = owner;
    }
}


void yadeExchange::sendForces(const vectorList& force, const vectorList& torque)
{
    double buf[forceSize];
    for (label i = 0; i < nParticles_; ++i)
    {
        const bool mine = ownedHere(i);
        for (int k = 0; k < 3; ++k)
        {
            buf[k] = mine ? force[i][k] : 0.0;
            buf[3 + k] = mine ? torque[i][k] : 0.0;
        }
        if (gaussianSum_)
        {
            // YADE sums one component per collective; only the owner adds
            // a non-zero part, so nothing is counted twice.
            for (int k = 0; k < forceSize; ++k)
            {
                double total = 0.0;
                MPI_Allreduce(&buf[k], &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
            }
        }
        else if (mine)
        {
            // Increasing i: YADE posts its receives in particle order.
            MPI_Send(buf, forceSize, MPI_DOUBLE, yadeRank, forceTag, MPI_COMM_WORLD);
        }
    }
}


double yadeExchange::exchangeDeltaT(double dtFluid)
{
    if (isFluidMaster())
    {
        MPI_Send(&dtFluid, 1, MPI_DOUBLE, yadeRank, dtTag, MPI_COMM_WORLD);
    }
    double dtYade = 0.0;
    MPI_Bcast(&dtYade, 1, MPI_DOUBLE, yadeRank, MPI_COMM_WORLD);
    return dtYade;
}

} // End namespace yade
} // End namespace Foam
