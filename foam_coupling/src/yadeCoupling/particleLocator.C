/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "particleLocator.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::particleLocator::particleLocator(const fvMesh& mesh)
:
    mesh_(mesh),
    nLost_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::particleLocator::locate(yadeExchange& grains)
{
    const label n = grains.size();
    if (hint_.size() != n)
    {
        hint_.setSize(n, -1);
    }
    cellOf_.setSize(n);
    boolList found(n, false);

    const boundBox& bb = mesh_.bounds();
    for (label i = 0; i < n; ++i)
    {
        const point x = grains.position(i);
        label c = -1;
        if (bb.contains(x))
        {
            // The last cell, then its face neighbours, by the face-plane test
            // (a dot product per face: exact for convex cells, and a shared
            // face splits space the same way for both its cells); the octree
            // only for a grain that jumped further. Tet decomposition on each
            // test made this stage 0.8 us per grain (16.8 ms per demo exchange).
            const label h = hint_[i];
            if (h >= 0 && h < mesh_.nCells())
            {
                if (mesh_.pointInCell(x, h, polyMesh::FACE_PLANES))
                {
                    c = h;
                }
                else
                {
                    for (const label nb : mesh_.cellCells()[h])
                    {
                        if (mesh_.pointInCell(x, nb, polyMesh::FACE_PLANES))
                        {
                            c = nb;
                            break;
                        }
                    }
                }
            }
            if (c < 0)
            {
                c = mesh_.findCell(x);
            }
        }
        cellOf_[i] = c;
        hint_[i] = c;
        found[i] = (c >= 0);
    }

    grains.findOwners(found);

    // Only the elected owner keeps the grain (a centre on a processor face
    // is found twice; the higher rank wins, as YADE decides).
    nLost_ = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!grains.ownedHere(i))
        {
            cellOf_[i] = -1;
        }
        if (grains.owner(i) < 0)
        {
            ++nLost_;
        }
    }
}

// ************************************************************************* //
