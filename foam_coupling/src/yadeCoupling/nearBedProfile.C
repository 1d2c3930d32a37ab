/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "nearBedProfile.H"
#include "couplingEntries.H"
#include "parallelSums.H"

namespace
{
    // beta* = C_mu of the k-omega SST: eps = beta* k omega, and
    // u*^2 = sqrt(C_mu) k in a log layer
    const Foam::scalar betaStar = 0.09;

    // Cells walked up or down a column at most: a few cell heights of bed
    // surface search, so that a saltating grain far above it gets none
    const Foam::label maxWalk = 8;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::nearBedProfile::nearBedProfile
(
    const fvMesh& mesh,
    const dictionary& dict,
    const vector& g
)
:
    mesh_(mesh),
    active_
    (
        dict.found("profile")
     && selectByName(dict, "profile", {"none", "logLaw"}) == 1
    ),
    kappa_(0),
    zeroPlane_(0),
    z0_(0),
    surfaceAlpha_(0),
    clearAlpha_(0),
    maxGain_(1),
    fluctuations_(false),
    timeScale_(0.3),
    rng_(1),
    up_(-g/max(mag(g), VSMALL)),
    nApplied_(0)
{
    if (!active_)
    {
        return;
    }
    kappa_ = boundedEntry(dict, "kappa", 0, 1, true, true);
    zeroPlane_ = boundedEntry(dict, "zeroPlaneOverDiameter", 0, 2, false, false);
    z0_ = boundedEntry(dict, "z0OverDiameter", 0, 1, true, false);
    surfaceAlpha_ = boundedEntry(dict, "surfaceFluidFraction", 0, 1, true, true);
    clearAlpha_ = boundedEntry(dict, "clearFluidFraction", surfaceAlpha_, 1, true, false);
    maxGain_ = boundedEntry(dict, "maxGain", 1, 1000, false, false);
    fluctuations_ = dict.getOrDefault<bool>("fluctuations", false);
    if (fluctuations_)
    {
        timeScale_ = boundedEntry(dict, "lagrangianTimeScale", 0, 10, true, false);
        // one stream per rank, the same on every run of the same case
        rng_ = Random(dict.getOrDefault<label>("seed", 1) + 7919*Pstream::myProcNo());
    }
    if (mag(g) < VSMALL)
    {
        FatalErrorInFunction
            << "nearBed profile logLaw needs gravity to tell up from down"
            << exit(FatalError);
    }
    buildColumns();
    Info<< "Near-bed profile: log law below the first clear cell (z_d = z_b - "
        << zeroPlane_ << " d, z0 = " << z0_ << " d, surface at eps "
        << surfaceAlpha_ << ", gain <= " << maxGain_ << ")";
    if (fluctuations_)
    {
        Info<< ", with the eddies' random walk (T_L = " << timeScale_ << " k/eps)";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void Foam::yade::nearBedProfile::buildColumns()
{
    // A face counts as a cell's top (bottom) when its outward normal is
    // within 60 degrees of up (down); the most aligned one wins
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const vectorField& Sf = mesh_.faceAreas();
    upCell_.setSize(mesh_.nCells(), -1);
    downCell_.setSize(mesh_.nCells(), -1);
    scalarField bestUp(mesh_.nCells(), 0.5);
    scalarField bestDown(mesh_.nCells(), 0.5);
    forAll(nei, f)
    {
        const scalar c = (Sf[f] & up_)/max(mag(Sf[f]), VSMALL);
        const label o = own[f], n = nei[f];
        // the face's normal points out of the owner, into the neighbour
        if (c > bestUp[o]) { bestUp[o] = c; upCell_[o] = n; }
        if (-c > bestDown[o]) { bestDown[o] = -c; downCell_[o] = n; }
        if (-c > bestUp[n]) { bestUp[n] = -c; upCell_[n] = o; }
        if (c > bestDown[n]) { bestDown[n] = c; downCell_[n] = o; }
    }
}


Foam::scalar Foam::yade::nearBedProfile::gainOf
(
    const label c,
    const point& x,
    const scalar d,
    const vector& uS,
    const volScalarField& alpha,
    const volScalarField& k,
    const volVectorField& U,
    label& ref
) const
{
    ref = -1;
    const vectorField& C = mesh_.C();

    // The bed surface: the cells lo (fluid fraction <= surface value) and
    // hi (above it) next to each other in the grain's column
    label lo = -1, hi = -1;
    if (alpha[c] > surfaceAlpha_)
    {
        hi = c;
        for (label s = 0; s < maxWalk; ++s)
        {
            const label below = downCell_[hi];
            if (below < 0) return 1;
            if (alpha[below] <= surfaceAlpha_) { lo = below; break; }
            hi = below;
        }
    }
    else
    {
        lo = c;
        for (label s = 0; s < maxWalk; ++s)
        {
            const label above = upCell_[lo];
            if (above < 0) return 1;
            if (alpha[above] > surfaceAlpha_) { hi = above; break; }
            lo = above;
        }
    }
    if (lo < 0 || hi < 0) return 1;
    const scalar zLo = C[lo] & up_, zHi = C[hi] & up_;
    const scalar zB =
        zLo + (surfaceAlpha_ - alpha[lo])/(alpha[hi] - alpha[lo])*(zHi - zLo);

    // The reference: the first clear cell from hi up
    label r = hi;
    for (label s = 0; s < maxWalk && alpha[r] < clearAlpha_; ++s)
    {
        r = upCell_[r];
        if (r < 0) return 1;
    }
    if (alpha[r] < clearAlpha_) return 1;

    const scalar z = x & up_;
    const scalar above = z - (zB - zeroPlane_*d);
    const scalar z0 = z0_*d;
    const scalar magUr = mag(U[r]);
    if (above <= z0 || z >= (C[r] & up_) || magUr < VSMALL) return 1;
    ref = r;

    const vector e = U[r]/magUr;
    const scalar uStar = pow(betaStar, 0.25)*sqrt(max(k[r], scalar(0)));
    const scalar uLog = uStar/kappa_*log(above/z0);
    const scalar uAlong = uS & e;
    if (uLog <= uAlong) return 1;
    // a slow or reversed pore flow takes the cap
    return uAlong*maxGain_ <= uLog ? maxGain_ : uLog/uAlong;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::nearBedProfile::compute
(
    const yadeExchange& grains,
    const labelList& cellOf,
    const vectorList& uS,
    const scalar dt
)
{
    const label n = grains.size();
    gain_.setSize(n);
    fluctuation_.setSize(n);
    fluctuation_ = Zero;
    if (!active_)
    {
        gain_ = 1;
        return;
    }
    if (state_.size() != n)
    {
        // a changed grain list: the walks start afresh
        state_.setSize(n);
        state_ = Zero;
    }
    gain_ = 0;
    label applied = 0;
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>("alpha");
    const volScalarField& k = mesh_.lookupObject<volScalarField>("k");
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const volScalarField* omega =
        fluctuations_ ? &mesh_.lookupObject<volScalarField>("omega") : nullptr;
    for (label i = 0; i < n; ++i)
    {
        if (cellOf[i] < 0) continue;
        label r = -1;
        gain_[i] = gainOf
        (
            cellOf[i], grains.position(i), 2*grains.radius(i), uS[i],
            alpha, k, U, r
        );
        if (gain_[i] > 1) ++applied;
        if (!omega || r < 0)
        {
            state_[i] = Zero;
            continue;
        }
        // Ornstein-Uhlenbeck walk of the eddies the grain sees: variance
        // 2k/3 per component of the reference cell's k, Lagrangian time
        // T_L = timeScale k/eps with eps = beta* k omega
        const scalar sigma = sqrt(2*max(k[r], scalar(0))/3);
        const scalar TL = timeScale_/(betaStar*max((*omega)[r], VSMALL));
        const scalar f = exp(-dt/TL);
        const scalar g = sigma*sqrt(max(1 - f*f, scalar(0)));
        vector& w = state_[i];
        for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
        {
            w[cmpt] = f*w[cmpt] + g*rng_.GaussNormal<scalar>();
        }
        fluctuation_[i] = w;
    }
    // the owner's value on every rank (the others hold 0)
    sumOverRanks(gain_);
    if (fluctuations_)
    {
        sumOverRanks(fluctuation_);
    }
    nApplied_ = returnReduce(applied, sumOp<label>());
}

// ************************************************************************* //
