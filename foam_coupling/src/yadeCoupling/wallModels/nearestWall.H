/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::nearestWall

Description
    Gap from each grain to the nearest wall face within reach, and the unit
    normal from that wall to the grain, over all fluid ranks (an octree of
    the wall patches' faces, static mesh).

SourceFiles
    nearestWall.C

\*---------------------------------------------------------------------------*/

#ifndef yadeNearestWall_H
#define yadeNearestWall_H

#include "fvMesh.H"
#include "indexedOctree.H"
#include "treeDataFace.H"
#include "yadeExchange.H"

namespace Foam
{
namespace yade
{

class nearestWall
{
    // Private data

        autoPtr<indexedOctree<treeDataFace>> tree_;


public:

    // Constructors

        explicit nearestWall(const fvMesh& mesh);


    // Member Functions

        //- Gap (m, GREAT: no wall within a + rangeOverD d of the centre)
        //  and wall normal per grain, the same on every rank (collective)
        void find
        (
            const yadeExchange& grains,
            const scalar rangeOverD,
            scalarList& gap,
            vectorList& normal
        ) const;
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
