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
    Foam::yade::noWall

Description
    model none: no wall force; the resolved flow alone carries the walls
    (the default).

\*---------------------------------------------------------------------------*/

#include "wallModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace yade
{

class noWall
:
    public wallModel
{
public:

    TypeName("none");

    noWall
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const couplingConstants& constants
    )
    :
        wallModel(mesh, dict, constants)
    {}

    void forces
    (
        const yadeExchange& grains,
        const scalar,
        vectorList& Fwall
    ) const override
    {
        Fwall.setSize(grains.size());
        Fwall = Zero;
    }
};

defineTypeNameAndDebug(noWall, 0);
addToRunTimeSelectionTable(wallModel, noWall, dictionary);

} // End namespace yade
} // End namespace Foam

// ************************************************************************* //
