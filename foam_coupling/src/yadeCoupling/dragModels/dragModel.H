/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::dragModel

Description
    Drag law on one grain, selected by name in constant/couplingProperties.
    Each law returns the coefficient K (kg/s) of F_drag = K (u_f - v_p), with
    u_f the interstitial fluid velocity at the grain and v_p its velocity.
    Inputs: d (m), slip |u_f - v_p| (m/s), fluid fraction eps (1), kinematic
    viscosity nu (m2/s) and fluid density rho (kg/m3).

SourceFiles
    dragModel.C, Stokes.C, SchillerNaumann.C, DiFelice.C, ErgunWenYu.C

\*---------------------------------------------------------------------------*/

#ifndef yadeDragModel_H
#define yadeDragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace yade
{

class dragModel
{
public:

    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit dragModel(const dictionary&) {}

    static autoPtr<dragModel> New(const word& name, const dictionary& dict);

    virtual ~dragModel() = default;

    //- K in F = K (u_f - v_p), kg/s
    virtual scalar coeff
    (
        const scalar d,
        const scalar slip,
        const scalar eps,
        const scalar nu,
        const scalar rho
    ) const = 0;
};


//- Schiller-Naumann correction (1 + 0.15 Re^0.687) below Re = 1000, with the
//  Newton-regime Cd = 0.44 above; shared by the laws built on it.
scalar schillerNaumannK(scalar d, scalar slip, scalar nu, scalar rho, scalar Re);

} // End namespace yade
} // End namespace Foam

#define addYadeDragModel(Type)                                                \
    defineTypeNameAndDebug(Type, 0);                                          \
    addToRunTimeSelectionTable(dragModel, Type, dictionary)

#endif
