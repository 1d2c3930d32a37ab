/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "grainDragDamping.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(grainDragDamping, 0);
    addToRunTimeSelectionTable(option, grainDragDamping, dictionary);
}
}


Foam::fv::grainDragDamping::grainDragDamping
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    coefficient_(1)
{
    read(dict);
}


bool Foam::fv::grainDragDamping::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }
    coefficient_ = coeffs_.getOrDefault<scalar>("coefficient", 1);
    if (coefficient_ < 0 || coefficient_ > 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "coefficient " << coefficient_ << " outside [0, 1]"
            << exit(FatalIOError);
    }
    fieldNames_ = wordList(1, coeffs_.getOrDefault<word>("field", "k"));
    applied_.setSize(fieldNames_.size(), false);
    return true;
}


void Foam::fv::grainDragDamping::addSup
(
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    // the solver's fields: the drag coefficient of this exchange, and the
    // fluid fraction (floored at eps_min, so the rate is bounded)
    const volScalarField& Kimp = mesh_.lookupObject<volScalarField>("Kimp");
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>("alpha");

    eqn -= fvm::Sp((2*coefficient_)*Kimp()/alpha(), eqn.psi());
}


// ************************************************************************* //
