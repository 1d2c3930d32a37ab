/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::kernelMap

Description
    Per grain the cells it maps to and their weights w_ic (sum_c w_ic = 1
    over all ranks), and the fluid fraction they make:

        eps_c = max(1 - sum_i w_ic V_i / V_c, eps_min)

    voidFraction "centroid": the grain's own cell, weight 1. "kernel": a
    Gaussian of std sigma = max(a dx, b d) over the cells within 3 sigma,
    spanning processor boundaries. The same weights spread the grains'
    reaction into the fluid (fluidSources) and average the fluid at the
    grains (fluidSampler, velocity kernel).

    Costs kept down, results unchanged: a cell octree of our own that caches
    the cells' bounding boxes (the mesh's cellTree() recomputes them on every
    overlap test: seconds per exchange for 2e4 grains); per grain the
    octree's candidate cells for a box 1.5x its reach, reused until it has
    moved half a reach (same cells, same weights); and, with reuseOverSigma
    f > 0, a grain's normalised weights themselves while it stays within f
    sigma of where they were made (0: only while it has not moved at all,
    which is exact). That decision uses only what every rank knows
    (position, radius, sigma, elected owner), so the ranks agree on which
    grains are renormalised.

    Settings: the sub-dictionary kernel of couplingProperties
        voidFraction       centroid | kernel
        sigmaOverCell      a, kernel std over the local cell size
        sigmaOverDiameter  b, kernel std over the grain diameter
        reuseOverSigma     f (optional, default 0)
        epsMin             floor of the fluid fraction

SourceFiles
    kernelMap.C

\*---------------------------------------------------------------------------*/

#ifndef yadeKernelMap_H
#define yadeKernelMap_H

#include "fvMesh.H"
#include "volFields.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "yadeExchange.H"

namespace Foam
{
namespace yade
{

class kernelMap
{
    // Private data

        const fvMesh& mesh_;

        //- Gaussian kernel ("kernel") or the containing cell ("centroid")
        bool gaussian_;
        scalar sigmaOverCell_;
        scalar sigmaOverDiameter_;
        scalar reuseOverSigma_;
        scalar epsMin_;

        //- Cell octree with cached cell bounding boxes (static mesh)
        autoPtr<indexedOctree<treeDataCell>> tree_;

        //- Per grain: the octree's candidate cells for a box of half-width
        //  candReach_ around candCentre_ (a Verlet-style list), valid for any
        //  position x and reach r with |x - centre| + r <= candReach_
        List<DynamicList<label>> candCells_;
        pointField candCentre_;
        scalarField candReach_;
        label nRebuilt_;

        //- The state each grain's kept weights were made with
        pointField mapCentre_;
        scalarField mapSigma_;
        scalarField mapRadius_;
        labelList mapOwner_;
        label nKept_;

        //- Kernel std per grain (m), the same on every rank
        scalarList sigma_;

        //- Local cells and normalised weights per grain
        List<DynamicList<label>> cells_;
        List<DynamicList<scalar>> weights_;


    // Private Member Functions

        void mapToOwnCell(const labelList& cellOf);
        void mapGaussian(const yadeExchange& grains, const labelList& cellOf);
        void buildTree();


public:

    // Constructors

        kernelMap(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Weights of every grain (collective when the kernel spans ranks)
        void map(const yadeExchange& grains, const labelList& cellOf);

        //- Make every grain's weights afresh at the next map (after a write:
        //  kept weights are history that the restart files do not hold)
        void forgetKept() { mapOwner_ = -1; }

        //- eps_c from the current weights
        void fluidFraction(const yadeExchange& grains, volScalarField& alpha) const;

        bool gaussian() const { return gaussian_; }
        scalar epsMin() const { return epsMin_; }
        const scalarList& sigma() const { return sigma_; }
        const List<DynamicList<label>>& cells() const { return cells_; }
        const List<DynamicList<scalar>>& weights() const { return weights_; }

        //- Candidate lists rebuilt / weights kept in the last map
        label nRebuilt() const { return nRebuilt_; }
        label nKept() const { return nKept_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
