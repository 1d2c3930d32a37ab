/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::noHistoryForce

Description
    model none: no history force (the default; the slips are not recorded).

\*---------------------------------------------------------------------------*/

#include "historyForceModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace yade
{

class noHistoryForce
:
    public historyForceModel
{
public:

    TypeName("none");

    explicit noHistoryForce(const dictionary& dict)
    :
        historyForceModel(dict)
    {}

    bool active() const override
    {
        return false;
    }

    vector force
    (
        const UList<historyBlock>&,
        const vector&,
        const scalar,
        const scalar,
        const scalar,
        const scalar
    ) const override
    {
        return Zero;
    }
};

defineTypeNameAndDebug(noHistoryForce, 0);
addToRunTimeSelectionTable(historyForceModel, noHistoryForce, dictionary);

} // End namespace yade
} // End namespace Foam

// ************************************************************************* //
