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
    Foam::yade::historyForceModel

Description
    The history (Basset) force on one grain, selected by name in the
    sub-dictionary history of constant/couplingProperties (model NAME):

        F_B = 3 pi mu d int K(t - tau) d(u - v)/dtau dtau

    over the grain's undisturbed slip u - v, which the history correction
    keeps (undisturbedHistory). Its reaction is spread into the fluid with
    the drag's.

SourceFiles
    historyForceModel.C, noHistoryForce.C, MeiAdrian.C

\*---------------------------------------------------------------------------*/

#ifndef yadeHistoryForceModel_H
#define yadeHistoryForceModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "vector.H"
#include "UList.H"

namespace Foam
{
namespace yade
{

class historyForceModel
{
public:

    //- Runtime type information
    TypeName("historyForceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        historyForceModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit historyForceModel(const dictionary&) {}

        //- The model named by the entry model of dict
        static autoPtr<historyForceModel> New(const dictionary& dict);


    //- Destructor
    virtual ~historyForceModel() = default;


    // Member Functions

        //- Whether there is a force (the slips must then be recorded)
        virtual bool active() const = 0;

        //- F_B (N) on a grain of diameter d (m) with the undisturbed slip
        //  now and its past slips (oldest first, one per exchange of dt s)
        virtual vector force
        (
            const UList<vector>& pastSlip,
            const vector& slip,
            const scalar d,
            const scalar nu,
            const scalar rho,
            const scalar dt
        ) const = 0;
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
