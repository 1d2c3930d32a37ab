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
    Foam::yade::wallModel

Description
    The wall-hindrance force on grains near a wall, selected by name in the
    sub-dictionary wall of constant/couplingProperties (model NAME): the part
    of a wall's drag increase that cells larger than the gap cannot resolve.
    Its reaction is the wall's, not the fluid's.

SourceFiles
    wallModel.C, noWall.C, Brenner.C

\*---------------------------------------------------------------------------*/

#ifndef yadeWallModel_H
#define yadeWallModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "yadeExchange.H"
#include "couplingConstants.H"

namespace Foam
{
namespace yade
{

class wallModel
{
public:

    //- Runtime type information
    TypeName("wallModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wallModel,
        dictionary,
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const couplingConstants& constants
        ),
        (mesh, dict, constants)
    );


    // Constructors

        wallModel(const fvMesh&, const dictionary&, const couplingConstants&)
        {}

        //- The model named by the entry model of dict
        static autoPtr<wallModel> New
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const couplingConstants& constants
        );


    //- Destructor
    virtual ~wallModel() = default;


    // Member Functions

        //- Wall force (N) per grain, non-zero on the owners only; dt is the
        //  exchange interval over which the force is held (collective)
        virtual void forces
        (
            const yadeExchange& grains,
            const scalar dt,
            vectorList& Fwall
        ) const = 0;
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
