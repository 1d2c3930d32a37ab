// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
/*  Gidaspow (1994): Ergun (1952) for eps < 0.8, Wen & Yu (1966) above.
    Per grain F = V_p beta (u_f - v_p)/(1 - eps):
      Ergun:  K = V_p [150 (1 - eps) mu/(eps d^2) + 1.75 rho |w|/d]
      Wen-Yu: K = Cd(Re) pi d^2/8 rho |w| eps^-1.65, Re = eps |w| d/nu   */
#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam { namespace yade {

class ErgunWenYu : public dragModel
{
public:
    TypeName("ErgunWenYu");
    explicit ErgunWenYu(const dictionary& dict) : dragModel(dict) {}
    scalar coeff(scalar d, scalar slip, scalar eps, scalar nu, scalar rho) const override
    {
        const scalar pi = constant::mathematical::pi;
        if (eps < 0.8)
        {
            const scalar Vp = pi*d*d*d/6;
            return Vp*(150*(1 - eps)*rho*nu/(eps*d*d) + 1.75*rho*slip/d);
        }
        const scalar Re = eps*slip*d/nu;
        // schillerNaumannK is Cd pi d^2/8 rho |w| written without 1/Re; the
        // Wen-Yu Re carries eps, so divide it back out of the viscous part.
        return schillerNaumannK(d, slip, nu, rho, Re)*pow(eps, -1.65)
            *(Re <= 1000 ? 1/eps : 1);
    }
};

addYadeDragModel(ErgunWenYu);

}}
