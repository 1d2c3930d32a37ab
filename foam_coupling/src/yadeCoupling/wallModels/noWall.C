/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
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
