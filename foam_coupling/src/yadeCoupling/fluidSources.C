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
    const List<DynamicList<label>>& cells = map.cells();
    const List<DynamicList<scalar>>& weights = map.weights();
    forAll(cells, i)
    {
        const vector v = grains.velocity(i);
        const vector Fexp = implicit ? coupled[i] - Fdrag[i] : coupled[i];
        forAll(cells[i], k)
        {
            const label c = cells[i][k];
            const scalar w = weights[i][k]/(rhoF_*V[c]);
            f[c] -= w*Fexp;
            if (implicit)
            {
                // -K (U_c - v): implicit in U_c, explicit in v
                Ki[c] += w*K[i];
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
