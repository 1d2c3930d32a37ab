/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::historyBlock

Description
    A grain's past exchanges in blocks whose length grows with their age, so
    that a sum over the whole past (the grain's own wake, the history force)
    costs O(log N) terms per exchange instead of O(N).

    The newest exchanges stay one per block. Once more than exactBlocks
    blocks have the same length, the two oldest of them merge into one of
    twice the length. Blocks then stay sorted, oldest (longest) first, and a
    block of n exchanges is at least about exactBlocks*n exchanges old: the
    kernels it is summed with vary by about 1/exactBlocks across it, and the
    midpoint rule used for a block errs by about 1/(24 exactBlocks^2).

    A block keeps the sums of its coupled forces and of the positions where
    they acted, and the undisturbed slip of its oldest exchange (the slip
    change over a block is the next newer block's first slip minus its own).

SourceFiles
    undisturbedHistory.C

\*---------------------------------------------------------------------------*/

#ifndef yadeHistoryBlocks_H
#define yadeHistoryBlocks_H

#include "DynamicList.H"
#include "point.H"

namespace Foam
{
namespace yade
{

struct historyBlock
{
    label n = 0;                 //!< exchanges in the block
    vector forceSum = Zero;      //!< sum of their coupled forces (N)
    vector atSum = Zero;         //!< sum of where each acted (m)
    vector slipFirst = Zero;     //!< undisturbed slip of the oldest (m/s)

    vector meanForce() const { return forceSum/scalar(n); }
    vector meanAt() const { return atSum/scalar(n); }
};


//- Append one exchange as a block of one, then merge as described above
inline void appendExchange
(
    DynamicList<historyBlock>& blocks,
    const vector& force,
    const point& at,
    const vector& slip,
    const label exactBlocks
)
{
    historyBlock b;
    b.n = 1;
    b.forceSum = force;
    b.atSum = at;
    b.slipFirst = slip;
    blocks.append(b);

    for (label len = 1; ; len *= 2)
    {
        // the run of blocks of length len sits just before the shorter ones
        label end = blocks.size();
        while (end > 0 && blocks[end - 1].n < len) --end;
        label start = end;
        while (start > 0 && blocks[start - 1].n == len) --start;
        if (end - start <= exactBlocks) break;

        historyBlock& older = blocks[start];
        const historyBlock& newer = blocks[start + 1];
        older.n += newer.n;
        older.forceSum += newer.forceSum;
        older.atSum += newer.atSum;          // slipFirst stays the older's
        for (label k = start + 1; k + 1 < blocks.size(); ++k)
        {
            blocks[k] = blocks[k + 1];
        }
        blocks.setSize(blocks.size() - 1);
    }
}


//- Exchanges held in the blocks
inline label nExchanges(const UList<historyBlock>& blocks)
{
    label n = 0;
    for (const historyBlock& b : blocks) n += b.n;
    return n;
}

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
