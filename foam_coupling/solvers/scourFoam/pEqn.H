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
// Pressure of the volume-averaged fluid: eps U = eps HbyA - eps rAU eps grad p,
// and div(eps_f phi) = -d(eps)/dt gives
//   laplacian(eps_f (rAU eps)_f, p) = div(eps_f phiHbyA) + d(eps)/dt
volScalarField rAU(1.0/UEqn.A());
volScalarField rAUalpha("rAUalpha", rAU*alpha);
surfaceScalarField rAUalphaf("rAUalphaf", fvc::interpolate(rAUalpha));

volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + rAUalphaf*fvc::ddtCorr(U, phi)
);

// d(eps)/dt from the grains' motion; in a closed box its mean is removed so
// that the all-Neumann pressure equation stays solvable when the kernel
// clips grains at walls or the floor eps_min is hit.
volScalarField dAlphadt(fvc::ddt(alpha));
if (!coupling.displacementFlow())
{
    dAlphadt *= scalar(0);
}
if (piso.corrPISO() == 1)
{
    Info<< "d(eps)/dt: max |.| = " << gMax(mag(dAlphadt)().primitiveField())
        << " 1/s" << endl;
}
if (p.needReference())
{
    dAlphadt -= fvc::domainIntegrate(dAlphadt)/sum(mesh.V());
}

while (piso.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaf*rAUalphaf, p)
     ==
        fvc::div(alphaf*phiHbyA) + dAlphadt
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(piso.finalInnerIter())));

    if (piso.finalNonOrthogonalIter())
    {
        alphaPhi = alphaf*phiHbyA - pEqn.flux();
        phi = alphaPhi/alphaf;
    }
}

#include "continuityErrs.H"

U = HbyA - rAUalpha*fvc::grad(p);
U.correctBoundaryConditions();
