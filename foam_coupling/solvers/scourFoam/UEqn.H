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
// Momentum of the volume-averaged fluid, per unit fluid mass:
// d(eps U)/dt + div(eps phi U) - div(eps nuEff grad U) - div(eps nuEff dev2(T(grad U)))
//   = -eps grad p + eps bodyForce + fPart - Kimp U + KUp
// nuEff = nu + nut of the selected turbulence model (nut = 0 when laminar).
tmp<volScalarField> alphaNu(alpha*turbulence->nuEff());

fvVectorMatrix UEqn
(
    fvm::ddt(alpha, U)
  + fvm::div(alphaPhi, U)
  - fvm::laplacian(alphaNu(), U)
  - fvc::div(alphaNu()*dev2(T(fvc::grad(U))))
 ==
    fPart
  - fvm::Sp(Kimp, U)
  + KUp
  + alpha*bodyForce      // in the matrix's source, so HbyA carries it to the pressure
);

UEqn.relax();

if (piso.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p));
}
