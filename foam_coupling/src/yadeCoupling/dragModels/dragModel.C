// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
#include "dragModel.H"
#include "error.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace yade
{

defineTypeNameAndDebug(dragModel, 0);
defineRunTimeSelectionTable(dragModel, dictionary);


autoPtr<dragModel> dragModel::New(const word& name, const dictionary& dict)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown drag law " << name << nl
            << "Valid drag laws: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<dragModel>(cstrIter()(dict));
}


scalar schillerNaumannK(scalar d, scalar slip, scalar nu, scalar rho, scalar Re)
{
    const scalar pi = constant::mathematical::pi;
    if (Re <= 1000)
    {
        // Cd = 24/Re (1 + 0.15 Re^0.687); Cd pi d^2/8 rho |w| = 3 pi mu d (...)
        return 3*pi*rho*nu*d*(1 + 0.15*pow(Re, 0.687));
    }
    return 0.44*pi*d*d*rho*slip/8;
}

} // End namespace yade
} // End namespace Foam
