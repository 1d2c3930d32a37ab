/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    This file is part of scour's OpenFOAM coupling, built on OpenFOAM.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any later
    version.

    It is distributed in the hope that it will be useful, but WITHOUT ANY
    WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
    FOR A PARTICULAR PURPOSE.  See the GNU General Public License for more
    details.

    You should have received a copy of the GNU General Public License along
    with it.  If not, see <http://www.gnu.org/licenses/>.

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
