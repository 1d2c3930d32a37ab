/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::Brenner

Description
    model Brenner: a grain of radius a at a gap h < r d from the nearest wall
    gets

        F = -6 pi mu a v_n (L(h) - L(r d)) n,
        L = (6h^2 + 9ah + 2a^2)/(6h^2 + 2ah),

    Brenner's (1961) normal-approach drag factor in the fit of Bevan & Prieve
    (2000), within about 1 % of the exact series, -> a/h as h -> 0; taken
    relative to its value at the range so that it starts from zero there
    (beyond it the mesh carries the wall). Stokes flow is reversible, so it
    acts approaching and leaving. With tangential Faxen, the same for the
    motion along the wall, -6 pi mu a (F(h) - F(r d)) v_t, F Faxen's
    parallel-wall series, or Goldman, Cox & Brenner's log near contact.

    The force is held over the exchange interval: a damping coefficient
    above m/dt would overshoot (a resting grain flip-flops at every exchange,
    unstable above 2 m/dt), so both coefficients are capped at m/dt,
    m = (rho_p + C_m rho_f) V. The cap binds only at gaps of microns, below
    any roughness, where the contact takes over.

    Settings (sub-dictionary wall):
        model       Brenner
        range       r, in grain diameters, (0, 10]
        tangential  none | Faxen (optional, default none)

\*---------------------------------------------------------------------------*/

#include "wallModel.H"
#include "nearestWall.H"
#include "couplingEntries.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace yade
{

//- Brenner's (1961) drag factor of a sphere of radius a moving normal to a
//  plane wall at gap h, Stokes flow: the fit of Bevan & Prieve (2000), within
//  about 1 % of the exact series; -> a/h (lubrication) as h -> 0, -> 1 far away
static scalar brennerFactor(const scalar h, const scalar a)
{
    return (6*h*h + 9*a*h + 2*a*a)/(6*h*h + 2*a*h);
}


//- Drag factor of a sphere of radius a moving parallel to a plane wall at
//  gap h, Stokes flow: Faxen's series in a/l (l = h + a, the centre's
//  distance), and near contact Goldman, Cox & Brenner's (1967) asymptote
//  -(8/15) ln(h/a) + 0.9588, whichever is larger; -> 1 far away
static scalar faxenParallelFactor(const scalar h, const scalar a)
{
    const scalar s = a/(h + a);
    const scalar faxen =
        1/(1 - 9.0/16*s + pow3(s)/8 - 45.0/256*pow4(s) - pow5(s)/16);
    const scalar gcb = -8.0/15*log(max(h, 1e-6*a)/a) + 0.9588;
    return max(faxen, gcb);
}


class Brenner
:
    public wallModel
{
    // Private data

        couplingConstants c_;

        //- Range over the grain diameter
        scalar range_;

        //- Faxen's factor along the wall too
        bool tangential_;

        nearestWall walls_;


public:

    TypeName("Brenner");

    Brenner
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const couplingConstants& constants
    )
    :
        wallModel(mesh, dict, constants),
        c_(constants),
        range_(boundedEntry(dict, "range", 0, 10, true, false)),
        tangential_
        (
            dict.found("tangential")
         && selectByName(dict, "tangential", {"none", "Faxen"}) == 1
        ),
        walls_(mesh)
    {}

    void forces
    (
        const yadeExchange& grains,
        const scalar dt,
        vectorList& Fwall
    ) const override
    {
        const scalar pi = constant::mathematical::pi;
        const label n = grains.size();
        Fwall.setSize(n);
        Fwall = Zero;
        scalarList gap;
        vectorList normal;
        walls_.find(grains, range_, gap, normal);

        const scalar rho = c_.rhoF;
        const scalar nu = c_.nu;
        for (label i = 0; i < n; ++i)
        {
            const scalar d = 2*grains.radius(i);
            if (!grains.ownedHere(i) || !(gap[i] < range_*d))
            {
                continue;
            }
            const scalar Vp = pi*pow3(d)/6;
            const vector v = grains.velocity(i);
            // Gap floored at 1e-3 a (roughness)
            const scalar a = 0.5*d;
            const scalar h = max(gap[i], 1e-3*a);
            const vector& e = normal[i];
            const scalar vn = v & e;
            const scalar cMax = c_.rhoP > 0
              ? (c_.rhoP + c_.Cm*rho)*Vp/dt : GREAT;
            // damping coefficient of an excess over Stokes' drag factor
            auto damping = [&](const scalar excess)
            {
                return min(6*pi*rho*nu*a*excess, cMax);
            };
            // Excess drag factor over Stokes', relative to its value at the
            // range: beyond the range the resolved flow carries the wall
            const scalar excess =
                brennerFactor(h, a) - brennerFactor(range_*d, a);
            Fwall[i] = -damping(excess)*vn*e;
            if (tangential_)
            {
                const vector vt = v - vn*e;
                Fwall[i] -= damping
                (
                    faxenParallelFactor(h, a) - faxenParallelFactor(range_*d, a)
                )*vt;
            }
        }
    }
};

defineTypeNameAndDebug(Brenner, 0);
addToRunTimeSelectionTable(wallModel, Brenner, dictionary);

} // End namespace yade
} // End namespace Foam

// ************************************************************************* //
