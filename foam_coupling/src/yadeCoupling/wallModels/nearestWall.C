/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "nearestWall.H"
#include "parallelSums.H"
#include "treeBoundBox.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::nearestWall::nearestWall(const fvMesh& mesh)
{
    DynamicList<label> faces;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(pp))
        {
            for (label f = 0; f < pp.size(); ++f)
            {
                faces.append(pp.start() + f);
            }
        }
    }
    treeBoundBox bb(mesh.bounds());
    bb.inflate(1e-4);
    tree_.reset
    (
        new indexedOctree<treeDataFace>
        (
            // face bounding boxes cached: each query tests many of them
            treeDataFace(true, mesh, labelList(faces)),
            bb, 8, 10, 3.0
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::nearestWall::find
(
    const yadeExchange& grains,
    const scalar rangeOverD,
    scalarList& gap,
    vectorList& normal
) const
{
    const label n = grains.size();
    gap.setSize(n);
    gap = GREAT;
    normal.setSize(n);
    normal = Zero;
    scalarList local(n, GREAT);
    vectorList localN(n, Zero);
    for (label i = 0; i < n; ++i)
    {
        if (grains.owner(i) < 0 || tree_->nodes().empty())
        {
            continue;
        }
        const point x = grains.position(i);
        const scalar a = grains.radius(i);
        const scalar reach = a + rangeOverD*2*a;
        const pointIndexHit hit = tree_->findNearest(x, sqr(reach));
        if (hit.hit())
        {
            const vector r = x - hit.hitPoint();
            const scalar dist = mag(r);
            if (dist > VSMALL)
            {
                local[i] = dist - a;
                localN[i] = r/dist;
            }
        }
    }
    gap = local;
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(gap, minEqOp<scalar>());
        Pstream::listCombineScatter(gap);
    }
    // The rank holding the nearest face gives the normal
    forAll(local, i)
    {
        if (local[i] < GREAT && local[i] == gap[i])
        {
            normal[i] = localN[i];
        }
    }
    sumOverRanks(normal);
    forAll(normal, i)
    {
        const scalar m = mag(normal[i]);
        if (m > VSMALL) normal[i] /= m;
    }
}

// ************************************************************************* //
