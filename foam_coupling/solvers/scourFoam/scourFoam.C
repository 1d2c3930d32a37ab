/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Modified (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    Derived from OpenFOAM v1912's icoFoam/icoFoam.C and pisoFoam/pisoFoam.C;
    part of scour, see LICENSE.

    This file is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.

    It is distributed in the hope that it will be useful, but WITHOUT ANY
    WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
    FOR A PARTICULAR PURPOSE.  See the GNU General Public License for more
    details.

    You should have received a copy of the GNU General Public License along
    with it.  If not, see <http://www.gnu.org/licenses/>.

Application
    scourFoam

Description
    Transient incompressible solver of the locally volume-averaged
    Navier-Stokes equations (PISO, icoFoam-derived), two-way coupled with
    YADE 2023.02a's FoamCoupling engine over MPI.

    With eps the fluid fraction, U the interstitial velocity, p the kinematic
    pressure (gravity's hydrostatic part removed) and f the particle source:

        d(eps)/dt + div(eps U) = 0
        d(eps U)/dt + div(eps U U) - div(eps nu_eff (grad U + dev2 grad U^T))
            = -eps grad p + f

    f = -sum_i w_ic F_c,i/(rho_f V_c) is the reaction of the coupled forces
    (drag, added mass) of the grains mapped to cell c with weights w_ic.
    The grains receive F_i = F_drag + F_pressure (-V grad p rho_f) +
    buoyancy (-rho_f V g) + added mass; YADE applies their weight.

    Fields (SI):
        U      interstitial fluid velocity    m/s
        p      kinematic pressure             m2/s2
        alpha  fluid fraction eps             1
        fPart  explicit particle source       m/s2
        Kimp   implicit drag coefficient      1/s   (semiImplicit drag)
        KUp    its particle-velocity part     m/s2  (semiImplicit drag)
        DUDt   fluid acceleration             m/s2  (added mass)
        nut, k, omega  turbulence model fields (RAS/LES only)

    Turbulence: constant/turbulenceProperties selects laminar, RAS or LES by
    name; nu_eff = nu + nut multiplies eps in the viscous term.

    Settings: constant/couplingProperties (written by `scour run`); the
    coupling lives in libyadeCoupling (foam_coupling/src/yadeCoupling).
    A case without grains runs scourFluidFoam instead.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pisoControl.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "uniformDimensionedFields.H"
#include "particleCoupling.H"
#include "clockTime.H"
#include <fstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Volume-averaged PISO solver coupled to YADE's FoamCoupling engine."
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    pisoControl piso(mesh);

    #include "createFields.H"
    #include "createCoupling.H"
    #include "initContinuityErrs.H"

    Info<< "\nStarting time loop\n" << endl;

    clockTime stepClock;

    // Each step starts with the exchange, grains and fields both at t_k:
    // receive the grains, map them to cells, return their forces, build the
    // sources (S1-S6). YADE's terminate signal ends the loop, not endTime.
    while (coupling.exchange())
    {
        stepClock.timeIncrement();   // the solve starts after the exchange
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "oldFluidFraction.H"
        #include "CourantNo.H"

        // Volume-averaged momentum predictor and PISO corrector
        #include "UEqn.H"
        const scalar tMomentum = stepClock.timeIncrement();
        while (piso.correct())
        {
            #include "pEqn.H"
        }
        const scalar tPressure = stepClock.timeIncrement();
        #include "updateDUDt.H"

        laminarTransport.correct();
        turbulence->correct();

        #include "checkFields.H"
        const scalar tSolve = tMomentum + tPressure + stepClock.timeIncrement();

        #include "writeFields.H"
        #include "printTiming.H"

        runTime.printExecutionTime(Info);
    }

    #include "finishRun.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
