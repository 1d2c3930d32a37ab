// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
/*  Schiller & Naumann (1935), the reference paper's eq. 5-6 (its exponent
    0.678 is a misprint of 0.687): isolated sphere, Re = |u_f - v_p| d / nu. */
#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam { namespace yade {

class SchillerNaumann : public dragModel
{
public:
    TypeName("SchillerNaumann");
    explicit SchillerNaumann(const dictionary& dict) : dragModel(dict) {}
    scalar coeff(scalar d, scalar slip, scalar, scalar nu, scalar rho) const override
    {
        return schillerNaumannK(d, slip, nu, rho, slip*d/nu);
    }
};

addYadeDragModel(SchillerNaumann);

}}
