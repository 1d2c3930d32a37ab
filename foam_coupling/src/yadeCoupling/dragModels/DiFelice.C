// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
/*  Di Felice (1994): F = Cd pi d^2/8 rho eps^2 |w| w eps^-chi, with
    Re = eps |w| d / nu, Cd = (0.63 + 4.8/sqrt(Re))^2 and
    chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2). The square is expanded so
    that Re -> 0 stays finite. */
#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam { namespace yade {

class DiFelice : public dragModel
{
public:
    TypeName("DiFelice");
    explicit DiFelice(const dictionary& dict) : dragModel(dict) {}
    scalar coeff(scalar d, scalar slip, scalar eps, scalar nu, scalar rho) const override
    {
        const scalar pi = constant::mathematical::pi;
        const scalar Re = max(eps*slip*d/nu, 1e-30);
        const scalar chi = 3.7 - 0.65*exp(-0.5*sqr(1.5 - log10(Re)));
        // Cd |w| = 0.63^2 |w| + 2*0.63*4.8 sqrt(|w| nu/(eps d)) + 4.8^2 nu/(eps d)
        const scalar CdW =
            0.3969*slip + 6.048*sqrt(slip*nu/(eps*d)) + 23.04*nu/(eps*d);
        return pi*d*d/8*rho*eps*eps*CdW*pow(eps, -chi);
    }
};

addYadeDragModel(DiFelice);

}}
