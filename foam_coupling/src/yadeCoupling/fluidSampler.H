/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::fluidSampler

Description
    The fluid at each grain: velocity u, fluid fraction eps, grad p, DU/Dt
    and curl u, from the owner cell ("cell"), cell-point interpolation
    ("cellPoint") or the kernel average with the grain's own weights
    ("kernel", summed over the ranks). The lists hold the owner's values
    (zero where the grain is owned elsewhere), or, for "kernel", the whole
    average on every rank.

    Settings: the sub-dictionary sampling of couplingProperties
        velocity    cell | cellPoint | kernel

SourceFiles
    fluidSampler.C

\*---------------------------------------------------------------------------*/

#ifndef yadeFluidSampler_H
#define yadeFluidSampler_H

#include "volFields.H"
#include "yadeExchange.H"
#include "kernelMap.H"

namespace Foam
{
namespace yade
{

class fluidSampler
{
public:

    enum class method { cell, cellPoint, kernel };


private:

    // Private data

        const volVectorField& U_;
        const volScalarField& p_;
        const volScalarField& alpha_;
        const volVectorField& DUDt_;
        method method_;

        //- Sampled per grain: u, eps, grad p, DU/Dt, curl u
        vectorList uAt_;
        scalarList epsAt_;
        vectorList gradpAt_;
        vectorList DUDtAt_;
        vectorList curlUAt_;


    // Private Member Functions

        void sampleKernel(const kernelMap& map, const volVectorField& gradp,
            const volVectorField& vort);
        void sampleCell(const labelList& cellOf, const volVectorField& gradp,
            const volVectorField& vort);
        void sampleCellPoint(const yadeExchange& grains, const labelList& cellOf,
            const volVectorField& gradp, const volVectorField& vort);


public:

    // Constructors

        fluidSampler
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& alpha,
            const volVectorField& DUDt
        );


    // Member Functions

        //- Sample the current fields at every grain
        void sample
        (
            const yadeExchange& grains,
            const labelList& cellOf,
            const kernelMap& map
        );

        const vectorList& u() const { return uAt_; }
        const scalarList& eps() const { return epsAt_; }
        const vectorList& gradp() const { return gradpAt_; }
        const vectorList& DUDt() const { return DUDtAt_; }
        const vectorList& curlU() const { return curlUAt_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
