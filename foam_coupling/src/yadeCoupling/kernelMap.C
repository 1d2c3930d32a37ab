/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "kernelMap.H"
#include "couplingEntries.H"
#include "parallelSums.H"
#include "treeBoundBox.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::kernelMap::kernelMap(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    gaussian_(selectByName(dict, "voidFraction", {"centroid", "kernel"}) == 1),
    sigmaOverCell_(boundedEntry(dict, "sigmaOverCell", 0.1, 10, false, false)),
    sigmaOverDiameter_
    (
        boundedEntry(dict, "sigmaOverDiameter", 0, 10, false, false)
    ),
    reuseOverSigma_
    (
        dict.found("reuseOverSigma")
      ? boundedEntry(dict, "reuseOverSigma", 0, 0.5, false, false)
      : 0
    ),
    epsMin_(boundedEntry(dict, "epsMin", 0, 1, true, true)),
    nRebuilt_(0),
    nKept_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::yade::kernelMap::mapToOwnCell(const labelList& cellOf)
{
    forAll(cells_, i)
    {
        cells_[i].clear();
        weights_[i].clear();
    }
    forAll(cellOf, i)
    {
        if (cellOf[i] >= 0)
        {
            cells_[i].append(cellOf[i]);
            weights_[i].append(1);
        }
    }
}


void Foam::yade::kernelMap::buildTree()
{
    treeBoundBox bb(mesh_.points());
    const scalar grow = 1e-4*mag(bb.span()) + ROOTVSMALL;
    bb.min() -= vector::one*grow;
    bb.max() += vector::one*grow;
    tree_.reset
    (
        new indexedOctree<treeDataCell>
        (
            treeDataCell(true, mesh_, polyMesh::CELL_TETS),
            bb, 8, 10, 5.0
        )
    );
}


void Foam::yade::kernelMap::mapGaussian
(
    const yadeExchange& grains,
    const labelList& cellOf
)
{
    const label n = grains.size();
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();

    // Kernel std: the owner knows its cell size; every rank needs sigma.
    sigma_.setSize(n);
    sigma_ = 0;
    forAll(cellOf, i)
    {
        if (cellOf[i] >= 0)
        {
            const scalar dx = cbrt(V[cellOf[i]]);
            const scalar d = 2*grains.radius(i);
            sigma_[i] = max(sigmaOverCell_*dx, sigmaOverDiameter_*d);
        }
    }
    sumOverRanks(sigma_);

    scalarList W(n, scalar(0));
    const boundBox& meshBb = mesh_.bounds();
    if (!tree_.valid())
    {
        buildTree();
    }
    const indexedOctree<treeDataCell>& tree = tree_();

    // The candidate lists are indexed like the records; a changed count means
    // a new id list, so start afresh (positions alone keep them correct).
    if (candCells_.size() != n)
    {
        candCells_.setSize(n);
        // setSize leaves the new entries as the heap had them: the rebuild test
        // below reads candCentre_ before any list is made, and a stale huge value
        // overflowed there (K = 2, 18 grains of a user's script: an FPE)
        candCentre_.setSize(n);
        candCentre_ = Zero;
        candReach_.setSize(n);
        candReach_ = -1;
        mapCentre_.setSize(n);
        mapCentre_ = Zero;
        mapSigma_.setSize(n);
        mapRadius_.setSize(n);
        mapOwner_.setSize(n);
        mapOwner_ = -1;
    }
    nRebuilt_ = 0;
    nKept_ = 0;
    // Whether a grain's weights are kept is decided from what every rank
    // knows alike (position, radius, sigma, elected owner), so the ranks agree
    // on which grains are renormalised below.
    boolList fresh(n, true);

    for (label i = 0; i < n; ++i)
    {
        const point x = grains.position(i);
        const scalar s = sigma_[i];
        const label owner = grains.owner(i);
        if
        (
            owner >= 0
         && owner == mapOwner_[i]
         && s == mapSigma_[i]
         && grains.radius(i) == mapRadius_[i]
         && mag(x - mapCentre_[i]) <= reuseOverSigma_*s
        )
        {
            // Kernel centre within the tolerance of where these normalised
            // weights were made (exactly there for a frozen or sleeping grain)
            fresh[i] = false;
            ++nKept_;
            continue;
        }
        cells_[i].clear();
        weights_[i].clear();
        mapOwner_[i] = owner;
        if (owner < 0)
        {
            continue;
        }
        mapCentre_[i] = x;
        mapSigma_[i] = s;
        mapRadius_[i] = grains.radius(i);
        const scalar reach = 3*s;
        const treeBoundBox box(x - vector::one*reach, x + vector::one*reach);
        bool ownCellTaken = false;
        if (box.overlaps(meshBb))
        {
            if (mag(x - candCentre_[i]) + reach > candReach_[i])
            {
                // Skin of half the reach: a bed grain moves far less than
                // that per exchange, so its list lasts many exchanges
                const scalar R = 1.5*reach;
                candCentre_[i] = x;
                candReach_[i] = R;
                const labelList inBox
                (
                    tree.findBox(treeBoundBox(x - vector::one*R, x + vector::one*R))
                );
                // Only the centres within R of x: every cell a grain within
                // R - reach of x can reach is among them, and the ball holds
                // about half the box's cells, so the loop below halves
                DynamicList<label>& cand = candCells_[i];
                cand.clear();
                for (const label c : inBox)
                {
                    if (magSqr(C[c] - x) <= sqr(R))
                    {
                        cand.append(c);
                    }
                }
                ++nRebuilt_;
            }
            for (const label c : candCells_[i])
            {
                const scalar r2 = magSqr(C[c] - x);
                if (r2 <= sqr(reach))
                {
                    cells_[i].append(c);
                    weights_[i].append(exp(-0.5*r2/sqr(s))*V[c]);
                    ownCellTaken = ownCellTaken || (c == cellOf[i]);
                }
            }
        }
        // The owner cell always carries weight, so no grain maps to nothing.
        if (cellOf[i] >= 0 && !ownCellTaken)
        {
            const label c = cellOf[i];
            cells_[i].append(c);
            weights_[i].append(max(exp(-0.5*magSqr(C[c] - x)/sqr(s)), SMALL)*V[c]);
        }
        W[i] = sum(weights_[i]);
    }
    sumOverRanks(W);

    forAll(weights_, i)
    {
        if (!fresh[i])
        {
            continue;
        }
        for (scalar& w : weights_[i])
        {
            w /= W[i];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::kernelMap::map
(
    const yadeExchange& grains,
    const labelList& cellOf
)
{
    const label n = grains.size();
    cells_.setSize(n);
    weights_.setSize(n);

    if (gaussian_)
    {
        mapGaussian(grains, cellOf);
    }
    else
    {
        mapToOwnCell(cellOf);
    }
}


void Foam::yade::kernelMap::fluidFraction
(
    const yadeExchange& grains,
    volScalarField& alpha
) const
{
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), 0);
    forAll(cells_, i)
    {
        const scalar Vp =
            4.0/3.0*constant::mathematical::pi*pow3(grains.radius(i));
        forAll(cells_[i], k)
        {
            solid[cells_[i][k]] += weights_[i][k]*Vp;
        }
    }
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = max(1 - solid[c]/V[c], epsMin_);
    }
    alpha.correctBoundaryConditions();
}

// ************************************************************************* //
