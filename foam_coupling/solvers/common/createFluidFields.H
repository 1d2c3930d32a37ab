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
// The fluid's own state: p, U, the flux, viscosity and turbulence model.

Info<< "Reading field p (kinematic pressure, m2/s2)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial velocity, m/s)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// A uniform body force per unit fluid mass (m/s2, constant/bodyForce, written from
// flow.body_force_m_s2): the slope's share of gravity that drives a channel periodic
// in the flow direction. p excludes the hydrostatic part, so this is the only gravity
// the fluid feels. No file: zero, as in every case that does not set it.
uniformDimensionedVectorField bodyForce
(
    IOobject("bodyForce", runTime.constant(), mesh, IOobject::READ_IF_PRESENT,
             IOobject::NO_WRITE),
    dimensionedVector("bodyForce", dimAcceleration, Zero)
);
Info<< "Body force on the fluid: " << bodyForce.value() << " m/s2" << nl << endl;

#include "createPhi.H"

// Viscosity (constant/transportProperties) and the turbulence model selected by
// name in constant/turbulenceProperties: laminar, RAS (kOmegaSST) or LES (WALE).
// The model sees the interstitial flux phi.
singlePhaseTransportModel laminarTransport(U, phi);
autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, piso.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());
