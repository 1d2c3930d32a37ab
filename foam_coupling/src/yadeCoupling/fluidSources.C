/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "fluidSources.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::fluidSources::fluidSources
(
    const fvMesh& mesh,
    const scalar rhoF,
    volVectorField& fPart,
    volScalarField& Kimp,
    volVectorField& KUp
)
:
    mesh_(mesh),
    rhoF_(rhoF),
    fPart_(fPart),
    Kimp_(Kimp),
    KUp_(KUp)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::fluidSources::spread
(
    const yadeExchange& grains,
    const kernelMap& map,
    const grainForces& forces
)
{
    const scalarField& V = mesh_.V();
    vectorField& f = fPart_.primitiveFieldRef();
    scalarField& Ki = Kimp_.primitiveFieldRef();
    vectorField& KU = KUp_.primitiveFieldRef();
    f = Zero;
    Ki = 0;
    KU = Zero;

    const bool implicit = forces.implicitDrag();
    const vectorList& coupled = forces.coupled();
    const vectorList& Fdrag = forces.drag();
    const scalarList& K = forces.K();
    const scalarList& Kf = forces.Kfluid();
    const vectorList& uPrime = forces.fluctuation();
    const List<DynamicList<label>>& cells = map.cells();
    const List<DynamicList<scalar>>& weights = map.weights();
    forAll(cells, i)
    {
        // the grain's velocity less the eddies' walk it samples (0 if none):
        // the drag K (a u_s + u' - v) returns -(a K U_c) + K (v - u')
        const vector v = grains.velocity(i) - uPrime[i];
        const vector Fexp = implicit ? coupled[i] - Fdrag[i] : coupled[i];
        forAll(cells[i], k)
        {
            const label c = cells[i][k];
            const scalar w = weights[i][k]/(rhoF_*V[c]);
            f[c] -= w*Fexp;
            if (implicit)
            {
                // -(a K U_c - K v): implicit in U_c, explicit in v; a the
                // near-bed gain on the grain's sampled velocity (1 if none)
                Ki[c] += w*Kf[i];
                KU[c] += w*K[i]*v;
            }
        }
    }
    fPart_.correctBoundaryConditions();
    Kimp_.correctBoundaryConditions();
    KUp_.correctBoundaryConditions();
}


Foam::vector Foam::yade::fluidSources::integral(const volVectorField& U) const
{
    const scalarField& V = mesh_.V();
    vector sumS(Zero);
    forAll(V, c)
    {
        sumS += rhoF_*V[c]*(fPart_[c] - Kimp_[c]*U[c] + KUp_[c]);
    }
    reduce(sumS, sumOp<vector>());
    return sumS;
}

// ************************************************************************* //
