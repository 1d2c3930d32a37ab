/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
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
#include "historyBlocks.H"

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
        //  now and its past exchanges of dt s (oldest first, in blocks)
        virtual vector force
        (
            const UList<historyBlock>& past,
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
