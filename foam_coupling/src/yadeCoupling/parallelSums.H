/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Description
    Sums of per-grain lists over the fluid ranks. Every rank holds every
    grain's record and adds its own cells' share; these make the lists whole
    on every rank (no-op when serial).

\*---------------------------------------------------------------------------*/

#ifndef yadeParallelSums_H
#define yadeParallelSums_H

#include "Pstream.H"
#include "List.H"
#include "ops.H"

namespace Foam
{
namespace yade
{

//- Sum a flat list element-wise over the fluid ranks
template<class Type>
inline void sumOverRanks(List<Type>& l)
{
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(l, plusEqOp<Type>());
        Pstream::listCombineScatter(l);
    }
}

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
