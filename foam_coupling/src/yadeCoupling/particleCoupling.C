/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "particleCoupling.H"
#include "couplingEntries.H"
#include "clockTime.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::yade::couplingConstants Foam::yade::particleCoupling::readConstants
(
    const dictionary& dict,
    const dimensionedScalar& nu
)
{
    couplingConstants c;
    c.rhoF = boundedEntry(dict, "rhoFluid", 0, GREAT, true, false);
    // Caps the explicit wall damping (wallModels/Brenner.C); 0: not given
    c.rhoP = dict.found("rhoParticle")
      ? boundedEntry(dict, "rhoParticle", 0, 1e5, true, false) : 0;
    c.nu = nu.value();
    if (c.nu <= 0)
    {
        FatalErrorInFunction
            << "nu = " << c.nu << " m2/s from transportProperties: must be > 0"
            << exit(FatalError);
    }
    c.g = dict.get<vector>("g");
    c.Cm = boundedEntry(dict, "addedMassCoefficient", 0, 2, false, false);
    return c;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& alpha,
    volVectorField& fPart,
    volScalarField& Kimp,
    volVectorField& KUp,
    const volVectorField& DUDt,
    const dimensionedScalar& nu
)
:
    mesh_(mesh),
    alpha_(alpha),
    U_(U),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    constants_(readConstants(dict_, nu)),
    displacementFlow_(dict_.getOrDefault<bool>("displacementFlow", true)),
    locator_(mesh),
    map_(mesh, dict_.subDict("kernel")),
    sampler_(dict_.subDict("sampling"), U, p, alpha, DUDt),
    nearBed_(mesh, dict_.optionalSubDict("nearBed"), constants_.g),
    history_(dict_.subDict("undisturbed"), constants_.rhoF, constants_.nu),
    forces_(mesh, dict_, constants_),
    sources_(mesh, constants_.rhoF, fPart, Kimp, KUp),
    nExchanges_(0),
    lastExchangeWrote_(false)
{
    const dictionary& exchangeDict = dict_.subDict("exchange");
    const label nFluid = Pstream::parRun() ? Pstream::nProcs() : 1;
    exchange_.reset
    (
        new yadeExchange
        (
            selectByName(exchangeDict, "terminateSignal", {"negative", "ten"}) == 1,
            selectByName(exchangeDict, "forceExchange", {"point", "gaussianSum"}) == 1,
            nFluid,
            // Sleep before the count broadcast (idleWait.H); optional, 0: never
            exchangeDict.found("idleSleepFraction")
          ? boundedEntry(exchangeDict, "idleSleepFraction", 0, 0.99, false, false)
          : 0
        )
    );
    diagnostics_.reset
    (
        new couplingDiagnostics(mesh, dict_.subDict("diagnostics"))
    );

    Info<< "Coupling: YADE FoamCoupling, world rank " << exchange_->worldRank()
        << ", " << nFluid << " fluid rank(s)";
    if (exchange_->idle().fraction() > 0)
    {
        Info<< ", sleeping " << exchange_->idle().fraction()
            << " of the expected wait for YADE";
    }
    Info<< nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::yade::particleCoupling::exchange()
{
    yadeExchange& grains = exchange_();
    const Time& time = mesh_.time();
    const scalar dt = time.deltaTValue();

    // Wall time of each stage, in the log: where an exchange's cost goes.
    // "receive" starts before the count, so it holds this rank's wait for
    // YADE's DEM steps (scour/bench/timings.py reads it as the fluid's idle
    // time); "slept" is the part of it spent asleep (idleWait), not spinning.
    clockTime clock;
    if (!grains.receiveCount())
    {
        Info<< "Coupling: YADE ended the run after " << nExchanges_
            << " exchanges";
        if (grains.idle().fraction() > 0)
        {
            Info<< ", slept " << grains.idle().totalSlept()
                << " s waiting for YADE";
        }
        Info<< nl << endl;
        return false;
    }
    stageTimes t;
    t.slept = grains.idle().slept();
    grains.receiveParticles();
    t.receive = clock.timeIncrement();

    locator_.locate(grains);
    if (history_.keepsHistory())
    {
        history_.match(grains, dt);
    }
    t.locate = clock.timeIncrement();

    if (lastExchangeWrote_)
    {
        // A run resumed from the fields just written makes every grain's
        // weights afresh; so does the uninterrupted run, or the two part
        map_.forgetKept();
    }
    map_.map(grains, locator_.cellOf());
    map_.fluidFraction(grains, alpha_);
    t.map = clock.timeIncrement();

    sampler_.sample(grains, locator_.cellOf(), map_);
    nearBed_.compute(grains, locator_.cellOf(), sampler_.u(), dt);
    t.sample = clock.timeIncrement();
    forces_.compute(grains, sampler_, map_, history_, nearBed_, dt, time.timeName());
    t.forces = t.sample + clock.timeIncrement();
    t.wall = forces_.wallTime();
    t.history = forces_.historyTime();

    grains.sendForces(forces_.force(), forces_.torque());
    const scalar dtYade = grains.exchangeDeltaT(dt);
    // Up to here YADE waits for this rank; the sources are built while it
    // runs its DEM steps
    t.send = clock.timeIncrement();
    diagnostics_->checkClocks(dt, dtYade);

    if (history_.keepsHistory())
    {
        history_.record(grains, forces_.coupled(), forces_.slip());
    }
    sources_.spread(grains, map_, forces_);
    diagnostics_->checkMomentumBalance(grains, forces_, sources_, U_);
    t.sources = clock.timeIncrement();

    diagnostics_->printStages(grains.size(), t, map_.nRebuilt(), map_.nKept());
    lastExchangeWrote_ = time.writeTime();
    if (lastExchangeWrote_)
    {
        diagnostics_->writeParticles(grains, forces_);
        if (nearBed_.active())
        {
            Info<< "Near-bed profile: " << nearBed_.nApplied() << " of "
                << grains.size() << " grains sample the log law" << endl;
        }
    }
    diagnostics_->reportLost(grains, locator_.nLost());
    ++nExchanges_;
    return true;
}

// ************************************************************************* //
