/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "grainForces.H"
#include "clockTime.H"
#include "couplingEntries.H"
#include "parallelSums.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::grainForces::grainForces
(
    const fvMesh& mesh,
    const dictionary& couplingDict,
    const couplingConstants& constants
)
:
    c_(constants),
    implicitDrag_(false),
    pressureForce_(true),
    rotationalDrag_(true)
{
    const dictionary& dragDict = couplingDict.subDict("drag");
    drag_ = dragModel::New(dragDict.get<word>("model"), dragDict);
    implicitDrag_ =
        selectByName(dragDict, "treatment", {"explicit", "semiImplicit"}) == 1;

    const dictionary& forcesDict = couplingDict.subDict("forces");
    pressureForce_ = forcesDict.get<bool>("pressure");
    rotationalDrag_ = forcesDict.get<bool>("rotationalDrag");

    wall_ = wallModel::New(mesh, couplingDict.subDict("wall"), c_);
    history_ = historyForceModel::New(couplingDict.subDict("history"));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::grainForces::compute
(
    const yadeExchange& grains,
    const fluidSampler& fluid,
    const kernelMap& map,
    const undisturbedHistory& history,
    const nearBedProfile& nearBed,
    const scalar dt,
    const word& timeName
)
{
    const label n = grains.size();
    const scalar rho = c_.rhoF;
    const scalar nu = c_.nu;
    const scalar Cm = c_.Cm;
    const vectorList& uS = fluid.u();
    const scalarList& eS = fluid.eps();
    const vectorList& gpS = fluid.gradp();
    const vectorList& aS = fluid.DUDt();
    const vectorList& wS = fluid.curlU();
    // the flow at a bed grain's height below the resolved cells: a gain on
    // its sampled velocity (1 without a near-bed profile)
    const scalarList& gain = nearBed.gain();
    const vectorList& uPrime = nearBed.fluctuation();
    uPrime_ = uPrime;

    force_.setSize(n);      force_ = Zero;
    torque_.setSize(n);     torque_ = Zero;
    coupled_.setSize(n);    coupled_ = Zero;
    Fdrag_.setSize(n);     Fdrag_ = Zero;
    pressure_.setSize(n);   pressure_ = Zero;
    buoyancy_.setSize(n);   buoyancy_ = Zero;
    addedMass_.setSize(n);  addedMass_ = Zero;
    K_.setSize(n);          K_ = 0;
    Kfluid_.setSize(n);     Kfluid_ = 0;
    slip_.setSize(n);       slip_ = Zero;
    eps_.setSize(n);        eps_ = 0;

    clockTime clock;
    vectorList Fwall;
    wall_->forces(grains, dt, Fwall);
    wallTime_ = clock.timeIncrement();

    // The history part first, in a loop of its own so that its cost shows
    // (scour bench profile): the slip without the grain's own wake, and the
    // history force on it
    wU_.setSize(n);     wU_ = Zero;
    Fhist_.setSize(n);  Fhist_ = Zero;
    for (label i = 0; i < n; ++i)
    {
        if (!grains.ownedHere(i))
        {
            continue;
        }
        const vector w = gain[i]*uS[i] + uPrime[i] - grains.velocity(i);
        wU_[i] = history.undisturbedSlip(i, w, grains.position(i), map.sigma(), dt);
        if (history_->active())
        {
            slip_[i] = wU_[i];
            Fhist_[i] = history_->force
            (
                history.past(i), wU_[i], 2*grains.radius(i), nu, rho, dt
            );
        }
    }
    historyTime_ = clock.timeIncrement();

    label nBad = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!grains.ownedHere(i))
        {
            continue;
        }
        const scalar d = 2*grains.radius(i);
        const scalar Vp = pi*pow3(d)/6;
        const scalar eps = max(eS[i], map.epsMin());
        const scalar K = history.dragCoeff
        (
            i,
            drag_->coeff(d, mag(wU_[i]), eps, nu, rho),
            map.sigma()
        );
        K_[i] = K;
        Kfluid_[i] = gain[i]*K;
        eps_[i] = eps;
        Fdrag_[i] = K*wU_[i];
        if (pressureForce_)
        {
            // Kinematic OpenFOAM p: times rho for newtons. The hydrostatic
            // part is not in p, so the buoyancy is returned explicitly.
            pressure_[i] = -rho*Vp*gpS[i];
            buoyancy_[i] = -rho*Vp*c_.g;
        }
        if (Cm > 0)
        {
            addedMass_[i] = Cm*rho*Vp*(aS[i] - c_.g);
        }
        if (rotationalDrag_)
        {
            torque_[i] = pi*rho*nu*pow3(d)*(0.5*wS[i] - grains.omega(i));
        }
        // (history and wall forces are in the total, not in the drag column;
        //  the wall force's reaction is the wall's, not the fluid's)
        force_[i] =
            Fdrag_[i] + Fhist_[i] + Fwall[i] + pressure_[i] + buoyancy_[i]
          + addedMass_[i];
        coupled_[i] = Fdrag_[i] + Fhist_[i] + Cm*rho*Vp*aS[i];

        if (!std::isfinite(magSqr(force_[i])) || !std::isfinite(magSqr(torque_[i])))
        {
            ++nBad;
            if (nBad <= 5)
            {
                Pout<< "ERROR: non-finite fluid force on coupled particle index "
                    << i << " at " << grains.position(i) << ": u_f = " << uS[i]
                    << " eps = " << eps << " grad p = " << gpS[i] << endl;
            }
        }
    }
    if (returnReduce(nBad, sumOp<label>()) > 0)
    {
        FatalErrorInFunction
            << "non-finite fluid forces at time " << timeName
            << ": the fluid solution has diverged (check the CFL number and"
            << " the coupling time step against tau_p)" << exit(FatalError);
    }

    // Non-owners need the grains' coupled force to spread it.
    sumOverRanks(coupled_);
    if (history_->active())
    {
        sumOverRanks(slip_);
    }
    if (implicitDrag_)
    {
        sumOverRanks(K_);
        sumOverRanks(Kfluid_);
        sumOverRanks(Fdrag_);
    }
}

// ************************************************************************* //
