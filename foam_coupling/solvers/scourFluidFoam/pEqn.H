/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Modified (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
    Derived from OpenFOAM v1912's pisoFoam/pEqn.H; part of scour.
    Free software under the GNU General Public License, version 3 or
    (at your option) any later version, WITHOUT ANY WARRANTY; see LICENSE.
\*---------------------------------------------------------------------------*/
// PISO pressure corrector of the plain fluid: laplacian(rAU, p) = div(phiHbyA).
volScalarField rAU(1.0/UEqn.A());
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + fvc::interpolate(rAU)*fvc::ddtCorr(U, phi)
);

adjustPhi(phiHbyA, U, p);

// Keep the inflow fixed against the pressure boundary conditions
constrainPressure(p, U, phiHbyA, rAU);

while (piso.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAU, p) == fvc::div(phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(piso.finalInnerIter())));

    if (piso.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

#include "continuityErrs.H"

U = HbyA - rAU*fvc::grad(p);
U.correctBoundaryConditions();
