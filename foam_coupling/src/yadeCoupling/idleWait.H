/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::idleWait

Description
    Sleep through most of the fluid's wait for YADE's next grains, then enter
    the blocking receive.

    Why: in a DEM-bound run the fluid waits for YADE's DEM steps most of the
    time (89 % of the demo's wall time), and it waits inside the S1
    MPI_Bcast, where Open MPI busy-polls: the waiting rank keeps its core
    busy (mpi_yield_when_idle = 1, the launcher's default, only adds a
    sched_yield between polls: the rank stays runnable), a core that could
    run a second YADE OpenMP thread. YADE's side of the protocol is fixed (a
    plain FoamCoupling script must still work), and a blocking collective
    must not be matched by a nonblocking one on our side, so the spin is
    shortened from our side, before the Bcast: sleep for fraction x the
    expected wait, then enter the Bcast and spin only for the rest.

    The expected wait is the smallest of the last 3 measured waits, a wait
    being the wall time from begin() (entering the receive) to end() (the
    Bcast returned), the sleep included. The first exchanges (fewer than 3
    waits measured) do not sleep. When YADE was ready before the sleep ended,
    the wait measured is about the sleep, fraction x the estimate, so the
    next estimate shrinks by that factor by itself; it grows back once three
    longer waits have been seen. The sleep changes only when the fluid enters
    the Bcast, never what it receives: the solution is the same bit for bit.

    fraction 0 (the default) never sleeps: the old behaviour.

SourceFiles
    idleWait.C

\*---------------------------------------------------------------------------*/

#ifndef yadeIdleWait_H
#define yadeIdleWait_H

#include <chrono>

namespace Foam
{
namespace yade
{

class idleWait
{
public:

    //- Waits remembered for the estimate
    static constexpr int nHistory = 3;

    //- A Bcast returning within this of the sleep's end found YADE waiting, s
    static constexpr double lateMargin = 1e-3;


private:

    // Private data

        //- Part of the expected wait slept, in [0, 1)
        double fraction_;

        //- The last nHistory waits, s (a ring)
        double waits_[nHistory];

        //- Waits measured so far
        long nWaits_;

        //- Sleep before the current (or last) receive, s
        double slept_;

        //- Sleep over the whole run, s
        double totalSlept_;

        //- When the current receive was entered
        std::chrono::steady_clock::time_point start_;


public:

    // Constructors

        //- Sleep this part of the expected wait (0: never sleep)
        explicit idleWait(double fraction);


    // Member Functions

        //- What begin() would sleep now, s: fraction x the smallest of the
        //  last nHistory waits, 0 with fewer waits measured
        double sleepTime() const;

        //- Entering the receive: start the clock, then sleep sleepTime()
        void begin();

        //- The blocking receive has returned: remember the wait
        void end();

        double fraction() const { return fraction_; }

        //- Slept before the last receive, s
        double slept() const { return slept_; }

        //- Slept over the whole run, s
        double totalSlept() const { return totalSlept_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
