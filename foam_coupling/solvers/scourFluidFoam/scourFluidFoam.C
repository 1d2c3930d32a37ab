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
    scourFluidFoam

Description
    Transient incompressible solver of the fluid alone (PISO, pisoFoam-like,
    with turbulence) for the cases without grains (scene.kind = "none", e.g.
    the pile on a rigid bed): no YADE, no MPI peer, no fluid fraction.

        div(U) = 0
        dU/dt + div(U U) + div(R_eff) = -grad p

    Fields (SI):
        U      fluid velocity                 m/s
        p      kinematic pressure             m2/s2
        nut, k, omega  turbulence model fields (RAS/LES only)

    Turbulence: constant/turbulenceProperties selects laminar, RAS or LES by
    name. Same guards, marker and timing line as scourFoam.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pisoControl.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "uniformDimensionedFields.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Incompressible PISO solver with turbulence, for scour's cases"
        " without grains."
    );

    // -postProcess creates the fields this solver has
    #define CREATE_FIELDS createFluidFields.H
    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    pisoControl piso(mesh);

    #include "createFluidFields.H"
    #include "initContinuityErrs.H"

    Info<< "\nStarting time loop\n" << endl;

    clockTime stepClock;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "CourantNo.H"

        // Momentum predictor and PISO corrector
        #include "UEqn.H"
        const scalar tMomentum = stepClock.timeIncrement();
        while (piso.correct())
        {
            #include "pEqn.H"
        }
        const scalar tPressure = stepClock.timeIncrement();

        laminarTransport.correct();
        turbulence->correct();

        #include "checkFields.H"
        const scalar tSolve = tMomentum + tPressure + stepClock.timeIncrement();

        #include "writeFields.H"
        #include "printTiming.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
