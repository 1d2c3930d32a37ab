/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "wallModel.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace yade
{
    defineTypeNameAndDebug(wallModel, 0);
    defineRunTimeSelectionTable(wallModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::yade::wallModel> Foam::yade::wallModel::New
(
    const fvMesh& mesh,
    const dictionary& dict,
    const couplingConstants& constants
)
{
    const word name(dict.get<word>("model"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown wall model " << name << nl
            << "Valid wall models: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<wallModel>(cstrIter()(mesh, dict, constants));
}

// ************************************************************************* //
