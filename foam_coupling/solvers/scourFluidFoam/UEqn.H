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
    Derived from OpenFOAM v1912's pisoFoam/UEqn.H; part of scour.
    Free software under the GNU General Public License, version 3 or
    (at your option) any later version, WITHOUT ANY WARRANTY; see LICENSE.
\*---------------------------------------------------------------------------*/
// Momentum of the plain incompressible fluid (no grains: no fluid-fraction terms)
//   dU/dt + div(phi U) + div(R_eff) = -grad p + bodyForce
fvVectorMatrix UEqn
(
    fvm::ddt(U)
  + fvm::div(phi, U)
  + turbulence->divDevReff(U)
 ==
    bodyForce            // in the matrix's source, so HbyA carries it to the pressure
);

UEqn.relax();

if (piso.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));
}
