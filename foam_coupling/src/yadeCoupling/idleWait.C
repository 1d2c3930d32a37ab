/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "idleWait.H"

#include <algorithm>
#include <thread>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::idleWait::idleWait(double fraction)
:
    fraction_(fraction),
    waits_(),
    nWaits_(0),
    slept_(0),
    totalSlept_(0),
    start_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::yade::idleWait::sleepTime() const
{
    if (fraction_ <= 0 || nWaits_ < nHistory)
    {
        return 0;
    }
    // The smallest recent wait: one early YADE (a fluid write, a cheaper DEM
    // step) lowers the next sleep at once
    return fraction_*(*std::min_element(waits_, waits_ + nHistory));
}


void Foam::yade::idleWait::begin()
{
    start_ = std::chrono::steady_clock::now();
    slept_ = 0;
    const double s = sleepTime();
    if (s > 0)
    {
        // nanosleep underneath: the core is free until YADE is nearly due
        std::this_thread::sleep_for(std::chrono::duration<double>(s));
        slept_ = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count();
        totalSlept_ += slept_;
    }
}


void Foam::yade::idleWait::end()
{
    double wait = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start_
    ).count();
    // YADE was there before the sleep ended (the Bcast returned at once): the
    // wait measured is the sleep, not YADE's time, which is shorter by an unknown
    // amount. Recording the sleep kept the estimate up for exchanges on end (on
    // the paper case after a slow check: 6.5, 5.9, 5.3 ... s slept while YADE
    // needed 3 s), so half of it is recorded instead
    if (slept_ > 0 && wait - slept_ < lateMargin)
    {
        wait = 0.5*slept_;
    }
    waits_[nWaits_ % nHistory] = wait;
    ++nWaits_;
}

// ************************************************************************* //
