/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "fluidSampler.H"
#include "couplingEntries.H"
#include "parallelSums.H"
#include "fvcGrad.H"
#include "fvcCurl.H"
#include "interpolationCellPoint.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::fluidSampler::fluidSampler
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& alpha,
    const volVectorField& DUDt
)
:
    U_(U),
    p_(p),
    alpha_(alpha),
    DUDt_(DUDt),
    method_(method::cellPoint)
{
    const method methods[] = {method::cell, method::cellPoint, method::kernel};
    method_ = methods
    [
        selectByName(dict, "velocity", {"cell", "cellPoint", "kernel"})
    ];
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::yade::fluidSampler::sampleKernel
(
    const kernelMap& map,
    const volVectorField& gradp,
    const volVectorField& vort
)
{
    const List<DynamicList<label>>& cells = map.cells();
    const List<DynamicList<scalar>>& weights = map.weights();
    forAll(cells, i)
    {
        forAll(cells[i], k)
        {
            const label c = cells[i][k];
            const scalar w = weights[i][k];
            uAt_[i] += w*U_[c];
            epsAt_[i] += w*alpha_[c];
            gradpAt_[i] += w*gradp[c];
            DUDtAt_[i] += w*DUDt_[c];
            curlUAt_[i] += w*vort[c];
        }
    }
    sumOverRanks(uAt_);
    sumOverRanks(epsAt_);
    sumOverRanks(gradpAt_);
    sumOverRanks(DUDtAt_);
    sumOverRanks(curlUAt_);
}


void Foam::yade::fluidSampler::sampleCell
(
    const labelList& cellOf,
    const volVectorField& gradp,
    const volVectorField& vort
)
{
    forAll(cellOf, i)
    {
        const label c = cellOf[i];
        if (c < 0) continue;
        uAt_[i] = U_[c];
        epsAt_[i] = alpha_[c];
        gradpAt_[i] = gradp[c];
        DUDtAt_[i] = DUDt_[c];
        curlUAt_[i] = vort[c];
    }
}


void Foam::yade::fluidSampler::sampleCellPoint
(
    const yadeExchange& grains,
    const labelList& cellOf,
    const volVectorField& gradp,
    const volVectorField& vort
)
{
    interpolationCellPoint<vector> Ui(U_);
    interpolationCellPoint<scalar> ei(alpha_);
    interpolationCellPoint<vector> gpi(gradp);
    interpolationCellPoint<vector> ai(DUDt_);
    interpolationCellPoint<vector> wi(vort);
    forAll(cellOf, i)
    {
        const label c = cellOf[i];
        if (c < 0) continue;
        const point x = grains.position(i);
        uAt_[i] = Ui.interpolate(x, c);
        epsAt_[i] = ei.interpolate(x, c);
        gradpAt_[i] = gpi.interpolate(x, c);
        DUDtAt_[i] = ai.interpolate(x, c);
        curlUAt_[i] = wi.interpolate(x, c);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::fluidSampler::sample
(
    const yadeExchange& grains,
    const labelList& cellOf,
    const kernelMap& map
)
{
    const label n = grains.size();
    const volVectorField gradp(fvc::grad(p_));
    const volVectorField vort(fvc::curl(U_));

    uAt_.setSize(n);      uAt_ = Zero;
    epsAt_.setSize(n);    epsAt_ = 0;
    gradpAt_.setSize(n);  gradpAt_ = Zero;
    DUDtAt_.setSize(n); DUDtAt_ = Zero;
    curlUAt_.setSize(n);  curlUAt_ = Zero;

    switch (method_)
    {
        case method::kernel:
            sampleKernel(map, gradp, vort);
            break;
        case method::cell:
            sampleCell(cellOf, gradp, vort);
            break;
        case method::cellPoint:
            sampleCellPoint(grains, cellOf, gradp, vort);
            break;
    }
}

// ************************************************************************* //
