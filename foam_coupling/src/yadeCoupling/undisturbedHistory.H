/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::undisturbedHistory

Description
    The undisturbed fluid velocity at a grain: a grain whose force is spread
    over a kernel comparable to its size sees its own wake in the sampled
    velocity. For a Gaussian force of std sigma and the same Gaussian
    average, the unsteady Stokes response to an impulse P after a lag tau is
    (2/3) P/rho (4 pi (sigma^2 + nu tau))^-3/2 (momentum diffuses as heat;
    the solenoidal part at the centre is 2/3).

      correction none     the sampled velocity as it is
      correction steady   removes the steady limit F/(6 pi mu sigma sqrt(pi))
                          (Maxey & Patel 2001) by dividing the drag
                          coefficient by (1 - K/(6 pi mu sigma sqrt(pi)))
      correction history  sums the response over the grain's own past
                          forces, each at the offset between where it acted
                          and where the grain is now (a falling grain leaves
                          its wake behind); the past forces stay where they
                          were given

    The history (kept on every rank) also holds the undisturbed slip per
    exchange, which the history force integrates. YADE sends no ids: a
    grain's history follows it to its new record index by position.

    The past is kept in blocks that lengthen with age (historyBlocks.H), so
    both sums cost O(log N) terms per exchange, not O(N).

    Settings: the sub-dictionary undisturbed of couplingProperties
        correction     none | steady | history
        length         exchanges kept per grain (the older ones are
                       represented by the oldest block, as a tail)
        exactBlocks    blocks of each length before two merge (optional,
                       default 32; a value above length keeps every
                       exchange apart, the exact sums)

SourceFiles
    undisturbedHistory.C

\*---------------------------------------------------------------------------*/

#ifndef yadeUndisturbedHistory_H
#define yadeUndisturbedHistory_H

#include "DynamicList.H"
#include "vectorList.H"
#include "scalarList.H"
#include "point.H"
#include "yadeExchange.H"
#include "historyBlocks.H"

namespace Foam
{
class dictionary;

namespace yade
{

class undisturbedHistory
{
public:

    enum class correction { none, steady, history };


private:

    // Private data

        correction correction_;
        label length_;
        label exactBlocks_;
        scalar rhoF_;
        scalar nu_;

        //- Each grain's past coupled forces, where each acted, and the
        //  undisturbed slip u - v of each exchange (m/s), oldest first
        List<DynamicList<historyBlock>> past_;
        boolList truncated_;

        //- Last exchange's positions and velocities (to follow the grains)
        vectorList prevPos_;
        vectorList prevVel_;


    // Private Member Functions

        //- Gaussian-averaged velocity at offset r from a Gaussian impulse P
        //  once both widths and the diffusion add up to variance s2
        //  (solenoidal part)
        static vector impulseResponse(const vector& r, scalar s2, const vector& P);

        //- The grain's own disturbance at x: its past forces' response
        vector selfVelocity(label i, const point& x, scalar sigma, scalar dt) const;


public:

    // Constructors

        undisturbedHistory(const dictionary& dict, scalar rhoF, scalar nu);


    // Member Functions

        bool keepsHistory() const { return correction_ == correction::history; }

        //- Carry each grain's history to its index in this exchange
        void match(const yadeExchange& grains, scalar dt);

        //- The slip w = u - v without grain i's own disturbance (history)
        //  at x, sigma the kernel std per grain (m)
        vector undisturbedSlip
        (
            label i,
            const vector& w,
            const point& x,
            const scalarList& sigma,
            scalar dt
        ) const;

        //- Grain i's drag coefficient K on the undisturbed slip (steady)
        scalar dragCoeff(label i, scalar K, const scalarList& sigma) const;

        //- Append this exchange's coupled forces and undisturbed slips
        void record
        (
            const yadeExchange& grains,
            const vectorList& coupledForce,
            const vectorList& slip
        );

        //- Grain i's past exchanges, oldest first
        const DynamicList<historyBlock>& past(label i) const { return past_[i]; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
