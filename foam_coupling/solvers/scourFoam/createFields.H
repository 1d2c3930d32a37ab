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
    Derived from OpenFOAM v1912's pisoFoam/createFields.H; part of scour.
    Free software under the GNU General Public License, version 3 or
    (at your option) any later version, WITHOUT ANY WARRANTY; see LICENSE.
\*---------------------------------------------------------------------------*/
// State of the coupled solver: the fluid's fields, then the grains' (eps, sources).

#include "createFluidFields.H"

// Fluid fraction eps: 1 until the first exchange maps the grains
volScalarField alpha
(
    IOobject("alpha", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);
alpha.oldTime();

// eps of the previous exchange (oldFluidFraction.H). A restart reads alpha (the
// eps the written step was solved with) and keeps it as the previous value; a
// fresh start takes the first exchange's eps.
const bool alphaFromRestart =
    IOobject("alpha", runTime.timeName(), mesh, IOobject::MUST_READ)
   .typeHeaderOk<volScalarField>(true);
volScalarField alphaPrev("alphaPrev", alpha);

// Particle source terms (per unit fluid mass, i.e. divided by rho_f)
volVectorField fPart
(
    IOobject("fPart", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector("zero", dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);
volScalarField Kimp
(
    IOobject("Kimp", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar("zero", inv(dimTime), 0),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField KUp
(
    IOobject("KUp", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector("zero", dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);
volVectorField DUDt
(
    IOobject("DUDt", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector("zero", dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// eps on the faces and the superficial flux eps_f phi (the momentum equation's
// convecting flux); the turbulence model's nuEff enters weighted with eps (UEqn.H)
surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
surfaceScalarField alphaPhi("alphaPhi", alphaf*phi);
