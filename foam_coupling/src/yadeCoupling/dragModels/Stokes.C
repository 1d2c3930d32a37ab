// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
/*  Stokes drag, F = 3 pi mu d (u_f - v_p): the Re -> 0 limit, no crowding. */
#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam { namespace yade {

class Stokes : public dragModel
{
public:
    TypeName("Stokes");
    explicit Stokes(const dictionary& dict) : dragModel(dict) {}
    scalar coeff(scalar d, scalar, scalar, scalar nu, scalar rho) const override
    {
        return 3*constant::mathematical::pi*rho*nu*d;
    }
};

addYadeDragModel(Stokes);

}}
