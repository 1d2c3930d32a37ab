/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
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
