/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "historyForceModel.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace yade
{
    defineTypeNameAndDebug(historyForceModel, 0);
    defineRunTimeSelectionTable(historyForceModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::yade::historyForceModel>
Foam::yade::historyForceModel::New(const dictionary& dict)
{
    const word name(dict.get<word>("model"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown history force model " << name << nl
            << "Valid history force models: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<historyForceModel>(cstrIter()(dict));
}

// ************************************************************************* //
