/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "undisturbedHistory.H"
#include "couplingEntries.H"
#include "mathematicalConstants.H"
#include "SubList.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::undisturbedHistory::undisturbedHistory
(
    const dictionary& dict,
    scalar rhoF,
    scalar nu
)
:
    correction_(correction::none),
    length_(label(boundedEntry(dict, "length", 1, 1e7, false, false))),
    rhoF_(rhoF),
    nu_(nu)
{
    const correction corrections[] =
        {correction::none, correction::steady, correction::history};
    correction_ = corrections
    [
        selectByName(dict, "correction", {"none", "steady", "history"})
    ];
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::yade::undisturbedHistory::impulseResponse
(
    const vector& rv,
    const scalar s2,
    const vector& P
)
{
    // u = (g - psi'/r) P + (psi'/r - psi'') (P.e) e, psi the potential of the
    // Gaussian g of variance s2 (lap psi = g): the solenoidal part of the
    // impulse, 2/3 g P at r = 0, the irrotational dipole far away.
    const scalar r = mag(rv);
    const scalar s = sqrt(s2);
    const scalar g = pow(2*pi*s2, -1.5)*exp(-0.5*r*r/s2);
    if (r < 1e-3*s)
    {
        return (2.0/3.0)*g*P;
    }
    const scalar q = r/(s*sqrt(2.0));
    const scalar E = erf(q);
    const scalar D = 2/sqrt(pi)*exp(-q*q)/(s*sqrt(2.0));   // dE/dr
    const scalar fourPi = 4*pi;
    const scalar A = g - (E/pow3(r) - D/sqr(r))/fourPi;
    const scalar B = -(3*D/sqr(r) - 3*E/pow3(r) + D/s2)/fourPi;
    const vector e = rv/r;
    return A*P + B*(P & e)*e;
}


Foam::vector Foam::yade::undisturbedHistory::selfVelocity
(
    const label i,
    const point& x,
    const scalar sigma,
    const scalar dt
) const
{
    // The fluid took -F_m over each past step m (m = 0: the latest) at x_m;
    // its Gaussian-averaged response at the grain now, summed (midpoint lags).
    const DynamicList<vector>& h = force_[i];
    const DynamicList<vector>& hx = at_[i];
    const scalar nu = nu_;
    const scalar sig2 = sqr(sigma);
    const label M = h.size();
    vector u(Zero);
    for (label m = 0; m < M; ++m)
    {
        const label k = M - 1 - m;
        const scalar s2 = 2*(sig2 + nu*(m + 0.5)*dt);
        u += impulseResponse(x - hx[k], s2, -h[k]);
    }
    u *= dt/rhoF_;
    if (M > 0 && truncated_[i])
    {
        // Forces older than the kept ones, taken as the oldest: the r = 0
        // tail integral, attenuated by the oldest force's offset.
        const scalar s2 = 2*(sig2 + nu*M*dt);
        const vector r0 = impulseResponse(Zero, s2, -h[0]);
        const vector rx = impulseResponse(x - hx[0], s2, -h[0]);
        const scalar atten = mag(r0) > VSMALL ? min(mag(rx)/mag(r0), 1.0) : 0;
        u += atten*(2.0/3.0)/rhoF_*pow(4*pi, -1.5)*2/nu/sqrt(sig2 + nu*M*dt)*(-h[0]);
    }
    return u;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::undisturbedHistory::match
(
    const yadeExchange& grains,
    const scalar dt
)
{
    // YADE sends no ids: grain i of this exchange continues grain j of the
    // last one if it sits where j's velocity took it. insertBodyId appends and
    // eraseId shifts later entries down one, so j in {i, i+1, i-1} is tried.
    const label n = grains.size();
    List<DynamicList<vector>> force(n), at(n), slip(n);
    boolList trunc(n, false);
    for (label i = 0; i < n; ++i)
    {
        const point x = grains.position(i);
        const scalar tol = 0.25*grains.radius(i);
        for (const label j : {i, i + 1, i - 1})
        {
            if (j >= 0 && j < prevPos_.size()
             && mag(x - prevPos_[j] - dt*prevVel_[j]) < tol)
            {
                force[i].transfer(force_[j]);
                at[i].transfer(at_[j]);
                slip[i].transfer(slip_[j]);
                trunc[i] = truncated_[j];
                break;
            }
        }
    }
    force_.transfer(force);
    at_.transfer(at);
    slip_.transfer(slip);
    truncated_.transfer(trunc);
}


Foam::vector Foam::yade::undisturbedHistory::undisturbedSlip
(
    const label i,
    const vector& w,
    const point& x,
    const scalarList& sigma,
    const scalar dt
) const
{
    if (correction_ != correction::history)
    {
        return w;
    }
    return w - selfVelocity(i, x, sigma[i], dt);
}


Foam::scalar Foam::yade::undisturbedHistory::dragCoeff
(
    const label i,
    const scalar K,
    const scalarList& sigma
) const
{
    if (correction_ != correction::steady)
    {
        return K;
    }
    // The sampled velocity holds the grain's own regularised Stokeslet,
    // -F/(6 pi mu sigma sqrt(pi)) for a Gaussian of std sigma (Maxey & Patel
    // 2001); solving F = K (u_undisturbed - v) for F divides K by
    // (1 - K/(6 pi mu sigma sqrt(pi))).
    const scalar c = K/(6*pi*rhoF_*nu_*sigma[i]*sqrt(pi));
    return K/(1 - min(c, 0.5));
}


void Foam::yade::undisturbedHistory::record
(
    const yadeExchange& grains,
    const vectorList& coupledForce,
    const vectorList& slip
)
{
    const label n = grains.size();
    prevPos_.setSize(n);
    prevVel_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        prevPos_[i] = grains.position(i);
        prevVel_[i] = grains.velocity(i);
        DynamicList<vector>& h = force_[i];
        DynamicList<vector>& hx = at_[i];
        DynamicList<vector>& hw = slip_[i];
        h.append(coupledForce[i]);
        hx.append(prevPos_[i]);
        hw.append(slip[i]);
        if (h.size() >= 2*length_)
        {
            // Drop the oldest half at once: amortised O(1) per exchange
            // (copied out first: the sub-list points into h itself)
            const label start = h.size() - length_;
            const List<vector> newest(SubList<vector>(h, length_, start));
            const List<vector> newestX(SubList<vector>(hx, length_, start));
            const List<vector> newestW(SubList<vector>(hw, length_, start));
            h = newest;
            hx = newestX;
            hw = newestW;
            truncated_[i] = true;
        }
    }
}

// ************************************************************************* //
