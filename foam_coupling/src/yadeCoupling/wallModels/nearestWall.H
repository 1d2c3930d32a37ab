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
