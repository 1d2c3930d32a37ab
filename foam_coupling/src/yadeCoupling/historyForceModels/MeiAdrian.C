/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::MeiAdrian

Description
    model MeiAdrian: the finite-Re history kernel of Mei & Adrian (1992),

        K(t) = [(4 pi nu t/d^2)^1/4 + (pi |u-v|^3 t^2/(d nu f_H^3))^1/2]^-2,
        f_H = 0.75 + 0.105 Re,

    which falls off faster than Basset's 1/sqrt(t) once the wake has formed.
    The integral is a sum over past steps of the slip change times the
    kernel integrated over the step: Basset's part exactly (sqrt(t)
    integrals), times the Mei-Adrian / Basset kernel ratio at the step's
    middle.

\*---------------------------------------------------------------------------*/

#include "historyForceModel.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace yade
{

class MeiAdrian
:
    public historyForceModel
{
public:

    TypeName("MeiAdrian");

    explicit MeiAdrian(const dictionary& dict)
    :
        historyForceModel(dict)
    {}

    bool active() const override
    {
        return true;
    }

    vector force
    (
        const UList<vector>& pastSlip,
        const vector& slip,
        const scalar d,
        const scalar nu,
        const scalar rho,
        const scalar dt
    ) const override
    {
        const scalar pi = constant::mathematical::pi;
        const label M = pastSlip.size();
        const scalar w = mag(slip);
        const scalar fH = 0.75 + 0.105*w*d/nu;
        const scalar basset = d/(2*sqrt(pi*nu));    // K(t) = basset/sqrt(t), Re -> 0

        vector F(Zero);
        vector newer = slip;
        for (label m = 0; m < M; ++m)
        {
            // change of slip over the step that ended m steps ago
            const vector older = pastSlip[M - 1 - m];
            const vector dw = newer - older;
            newer = older;
            const scalar ta = m*dt, tb = (m + 1)*dt, tm = (m + 0.5)*dt;
            const scalar KB = basset/sqrt(tm);
            const scalar KMA = 1/sqr
            (
                pow(4*pi*nu*tm/sqr(d), 0.25)
              + sqrt(pi*pow3(w)*sqr(tm)/(d*nu*pow3(fH)))
            );
            F += dw*(KMA/KB)*basset*2*(sqrt(tb) - sqrt(ta))/dt;
        }
        return 3*pi*rho*nu*d*F;
    }
};

defineTypeNameAndDebug(MeiAdrian, 0);
addToRunTimeSelectionTable(historyForceModel, MeiAdrian, dictionary);

} // End namespace yade
} // End namespace Foam

// ************************************************************************* //
