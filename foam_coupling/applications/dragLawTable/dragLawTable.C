/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Application
    dragLawTable

Description
    Prints the drag coefficient K (kg/s, F = K (u_f - v_p)) that each drag
    law of libyadeCoupling computes, for a grain of diameter d in a fluid of
    nu and rho, at (Re, eps) pairs: Re = |u_f - v_p| d/nu, the slip's grain
    Reynolds number (the laws that weight it with eps do so themselves).
    The golden table that tests/integration/test_drag_law_mirror.py checks
    scour/drag_laws.py against. Needs no case.

    Output, one line per law and pair, full double precision:
        model Re eps slip_m_s K_kg_s

Usage
    dragLawTable -pairs '((0.1 1) (10 0.6))' [-d 1e-3] [-nu 1e-6]
        [-rho 1000] [-models '(Stokes DiFelice)']

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Tuple2.H"
#include "dragModel.H"

#include <iomanip>
#include <iostream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "The drag coefficient K of each drag law at (Re, eps) pairs."
    );
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("pairs", "((Re eps) ...)", "where to evaluate the laws");
    argList::addOption("d", "m", "grain diameter (default 1e-3)");
    argList::addOption("nu", "m2/s", "kinematic viscosity (default 1e-6)");
    argList::addOption("rho", "kg/m3", "fluid density (default 1000)");
    argList::addOption("models", "(name ...)", "the laws (default: all)");

    argList args(argc, argv);

    const List<Tuple2<scalar, scalar>> pairs
    (
        args.getList<Tuple2<scalar, scalar>>("pairs")
    );
    const scalar d = args.getOrDefault<scalar>("d", 1e-3);
    const scalar nu = args.getOrDefault<scalar>("nu", 1e-6);
    const scalar rho = args.getOrDefault<scalar>("rho", 1000);
    wordList models;
    if (!args.readListIfPresent("models", models))
    {
        models = yade::dragModel::dictionaryConstructorTablePtr_->sortedToc();
    }

    const dictionary noSettings;
    std::cout << "# model Re eps slip_m_s K_kg_s (d " << d << " m, nu " << nu
        << " m2/s, rho " << rho << " kg/m3)\n" << std::setprecision(17);
    for (const word& name : models)
    {
        const autoPtr<yade::dragModel> law
        (
            yade::dragModel::New(name, noSettings)
        );
        for (const Tuple2<scalar, scalar>& pair : pairs)
        {
            const scalar Re = pair.first();
            const scalar eps = pair.second();
            const scalar slip = Re*nu/d;
            std::cout << name << ' ' << Re << ' ' << eps << ' ' << slip << ' '
                << law->coeff(d, slip, eps, nu, rho) << '\n';
        }
    }

    return 0;
}


// ************************************************************************* //
