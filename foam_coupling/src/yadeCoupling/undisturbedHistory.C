/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "undisturbedHistory.H"
#include "couplingEntries.H"
#include "mathematicalConstants.H"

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
    exactBlocks_
    (
        dict.found("exactBlocks")
      ? label(boundedEntry(dict, "exactBlocks", 1, 1e7, false, false))
      : 32
    ),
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
    // its Gaussian-averaged response at the grain now, summed (midpoint lags),
    // a block of n steps at its mean position and mean lag
    const DynamicList<historyBlock>& h = past_[i];
    const scalar nu = nu_;
    const scalar sig2 = sqr(sigma);
    label age = 0;                // steps newer than the block
    vector u(Zero);
    for (label k = h.size() - 1; k >= 0; --k)
    {
        const historyBlock& b = h[k];
        const scalar s2 = 2*(sig2 + nu*(age + 0.5*b.n)*dt);
        u += impulseResponse(x - b.meanAt(), s2, -b.forceSum);
        age += b.n;
    }
    u *= dt/rhoF_;
    if (age > 0 && truncated_[i])
    {
        // Forces older than the kept ones, taken as the oldest: the r = 0
        // tail integral, attenuated by the oldest force's offset.
        const label M = age;
        const vector F0 = h[0].meanForce();
        const scalar s2 = 2*(sig2 + nu*M*dt);
        const vector r0 = impulseResponse(Zero, s2, -F0);
        const vector rx = impulseResponse(x - h[0].meanAt(), s2, -F0);
        const scalar atten = mag(r0) > VSMALL ? min(mag(rx)/mag(r0), 1.0) : 0;
        u += atten*(2.0/3.0)/rhoF_*pow(4*pi, -1.5)*2/nu/sqrt(sig2 + nu*M*dt)*(-F0);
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
    List<DynamicList<historyBlock>> past(n);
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
                past[i].transfer(past_[j]);
                trunc[i] = truncated_[j];
                break;
            }
        }
    }
    past_.transfer(past);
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
        DynamicList<historyBlock>& h = past_[i];
        appendExchange(h, coupledForce[i], prevPos_[i], slip[i], exactBlocks_);
        // Keep at least length_ exchanges; older whole blocks go (the tail
        // term stands for them)
        label kept = nExchanges(h);
        label drop = 0;
        while (drop < h.size() - 1 && kept - h[drop].n >= length_)
        {
            kept -= h[drop].n;
            ++drop;
        }
        if (drop > 0)
        {
            for (label k = 0; k + drop < h.size(); ++k)
            {
                h[k] = h[k + drop];
            }
            h.setSize(h.size() - drop);
            truncated_[i] = true;
        }
    }
}

// ************************************************************************* //
