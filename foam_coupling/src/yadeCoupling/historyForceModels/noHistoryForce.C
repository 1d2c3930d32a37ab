/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 The scour project
-------------------------------------------------------------------------------
License
    This file is part of scour's OpenFOAM coupling, built on OpenFOAM.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any later
    version.

    It is distributed in the hope that it will be useful, but WITHOUT ANY
    WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
    FOR A PARTICULAR PURPOSE.  See the GNU General Public License for more
    details.

    You should have received a copy of the GNU General Public License along
    with it.  If not, see <http://www.gnu.org/licenses/>.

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
        const UList<vector>&,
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
