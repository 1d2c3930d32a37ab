/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::particleLocator

Description
    The cell of each grain: its last cell, then that cell's face neighbours,
    by the face-plane test (exact for convex cells); the mesh's octree only
    for a grain that jumped further. Then the protocol's owner election over
    all ranks (yadeExchange::findOwners, S3): only the elected owner keeps
    the grain's cell.

SourceFiles
    particleLocator.C

\*---------------------------------------------------------------------------*/

#ifndef yadeParticleLocator_H
#define yadeParticleLocator_H

#include "fvMesh.H"
#include "yadeExchange.H"

namespace Foam
{
namespace yade
{

class particleLocator
{
    // Private data

        const fvMesh& mesh_;

        //- Last cell found per record index (the next search starts there)
        labelList hint_;

        //- Local cell per grain, -1 where another rank owns it or none does
        labelList cellOf_;

        //- Grains found on no rank in the last exchange
        label nLost_;


public:

    // Constructors

        explicit particleLocator(const fvMesh& mesh);


    // Member Functions

        //- Find every grain's cell and elect its owner (S3, collective)
        void locate(yadeExchange& grains);

        //- Local cell per grain, -1 where not owned here
        const labelList& cellOf() const { return cellOf_; }

        //- Grains outside the fluid mesh in the last exchange
        label nLost() const { return nLost_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
