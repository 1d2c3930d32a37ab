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
    middle. An older block of n steps (historyBlocks.H) takes its slip change
    as spread evenly over them: its Basset integral over the whole block,
    times the ratio at the block's middle.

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
        const UList<historyBlock>& past,
        const vector& slip,
        const scalar d,
        const scalar nu,
        const scalar rho,
        const scalar dt
    ) const override
    {
        const scalar pi = constant::mathematical::pi;
        const scalar w = mag(slip);
        const scalar fH = 0.75 + 0.105*w*d/nu;
        const scalar basset = d/(2*sqrt(pi*nu));    // K(t) = basset/sqrt(t), Re -> 0

        vector F(Zero);
        vector newer = slip;          // the slip just after the block
        label age = 0;                // steps newer than the block
        for (label k = past.size() - 1; k >= 0; --k)
        {
            const historyBlock& b = past[k];
            // change of slip over the block's steps, which ended age steps ago
            const vector dw = newer - b.slipFirst;
            newer = b.slipFirst;
            const scalar ta = age*dt, tb = (age + b.n)*dt, tm = 0.5*(ta + tb);
            age += b.n;
            const scalar KB = basset/sqrt(tm);
            const scalar KMA = 1/sqr
            (
                pow(4*pi*nu*tm/sqr(d), 0.25)
              + sqrt(pi*pow3(w)*sqr(tm)/(d*nu*pow3(fH)))
            );
            // (dw/n per step; the steps' Basset integrals add up to the block's)
            F += (dw/scalar(b.n))*(KMA/KB)*basset*2*(sqrt(tb) - sqrt(ta))/dt;
        }
        return 3*pi*rho*nu*d*F;
    }
};

defineTypeNameAndDebug(MeiAdrian, 0);
addToRunTimeSelectionTable(historyForceModel, MeiAdrian, dictionary);

} // End namespace yade
} // End namespace Foam

// ************************************************************************* //
