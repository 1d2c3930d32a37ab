/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "couplingDiagnostics.H"
#include "parallelSums.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::yade::couplingDiagnostics::couplingDiagnostics
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    checkBalance_(dict.get<bool>("checkMomentumBalance")),
    maxBalanceError_(0),
    dtWarned_(false),
    lastLost_(0)
{
    if (checkBalance_ && Pstream::master())
    {
        const fileName dir(mesh_.time().globalPath()/"postProcessing");
        mkDir(dir);
        balanceFile_.reset(new OFstream(dir/"momentumBalance.dat"));
        balanceFile_()
            << "# time_s n sumF_x sumF_y sumF_z sumSource_x sumSource_y"
            << " sumSource_z relErr   (N; sumSource = integral of rho f dV)" << nl;
        balanceFile_().precision(12);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::yade::couplingDiagnostics::checkMomentumBalance
(
    const yadeExchange& grains,
    const grainForces& forces,
    const fluidSources& sources,
    const volVectorField& U
)
{
    if (!checkBalance_)
    {
        return;
    }
    const vector sumS(sources.integral(U));
    const vectorList& coupled = forces.coupled();
    vector sumF(Zero);
    scalar sumMag = 0;
    forAll(coupled, i)
    {
        sumF += coupled[i];
        sumMag += mag(coupled[i]);
    }

    const scalar relErr = mag(sumF + sumS)/max(sumMag, VSMALL);
    if (sumMag > 0)
    {
        maxBalanceError_ = max(maxBalanceError_, relErr);
    }
    if (balanceFile_.valid())
    {
        balanceFile_()
            << mesh_.time().value() << ' ' << grains.size() << ' '
            << sumF.x() << ' ' << sumF.y() << ' ' << sumF.z() << ' '
            << sumS.x() << ' ' << sumS.y() << ' ' << sumS.z() << ' '
            << (sumMag > 0 ? relErr : 0) << nl;
    }
    // With the implicit drag the source depends on the new U: no round-off
    // identity to check
    if (!forces.implicitDrag() && sumMag > 0 && relErr > 1e-8)
    {
        WarningInFunction
            << "momentum imbalance " << relErr << " between the particle forces"
            << " and the fluid source at time " << mesh_.time().timeName() << endl;
    }
}


void Foam::yade::couplingDiagnostics::checkClocks
(
    const scalar dtF,
    const scalar dtY
)
{
    if (dtWarned_ || dtY <= 0)
    {
        return;
    }
    // YADE advances N = floor(dtF/dtY) steps per exchange (protocol 3.7)
    const scalar N = (dtY < dtF) ? floor(dtF/dtY) : 1;
    if (mag(N*dtY - dtF) > 1e-6*dtF)
    {
        WarningInFunction
            << "YADE dt " << dtY << " s times its " << N << " steps per"
            << " exchange is not the fluid dt " << dtF << " s: the clocks"
            << " drift apart" << endl;
        dtWarned_ = true;
    }
}


void Foam::yade::couplingDiagnostics::printStages
(
    const label nGrains,
    const stageTimes& t,
    const label nRebuilt,
    const label nKept
) const
{
    Info<< "Coupling: " << nGrains << " grains, stage wall s: receive "
        << t.receive << ", slept " << t.slept << ", locate " << t.locate << ", map+eps " << t.map
        << ", forces " << t.forces << ", forces sample " << t.sample
        << ", forces wall " << t.wall << ", forces history " << t.history
        << ", send " << t.send << ", sources "
        << t.sources << ", kernel lists rebuilt " << nRebuilt
        << ", kernel weights kept " << nKept << endl;
}


void Foam::yade::couplingDiagnostics::reportLost
(
    const yadeExchange& grains,
    const label nLost
)
{
    if (!Pstream::master() || nLost == 0)
    {
        return;
    }
    if (nLost != lastLost_)
    {
        Info<< "WARNING coupling: " << nLost << " coupled particle(s) outside the"
            << " fluid mesh at time " << mesh_.time().timeName()
            << " (no fluid force, no source):";
        label shown = 0;
        for (label i = 0; i < grains.size() && shown < 10; ++i)
        {
            if (grains.owner(i) < 0)
            {
                Info<< " index " << i << " at " << grains.position(i) << ';';
                ++shown;
            }
        }
        Info<< endl;
    }
    lastLost_ = nLost;
}


void Foam::yade::couplingDiagnostics::writeParticles
(
    const yadeExchange& grains,
    const grainForces& forces
) const
{
    // Every rank contributes its owned grains; the master writes one file.
    vectorList Fd(forces.drag()), Fp(forces.pressure()), Fb(forces.buoyancy());
    vectorList Fa(forces.addedMass()), Ft(forces.force()), Tq(forces.torque());
    scalarList e(forces.eps());
    if (!forces.implicitDrag())
    {
        // (semiImplicit: the drag is summed to every rank already)
        sumOverRanks(Fd);
    }
    sumOverRanks(Fp);
    sumOverRanks(Fb);
    sumOverRanks(Fa);
    sumOverRanks(Ft);
    sumOverRanks(Tq);
    sumOverRanks(e);
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(mesh_.time().globalPath()/"postProcessing"/"particles");
    mkDir(dir);
    OFstream os(dir/(mesh_.time().timeName() + ".csv"));
    os.precision(12);
    os  << "index,owner,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,d_m,eps,"
        << "Fdrag_x_N,Fdrag_y_N,Fdrag_z_N,Fpress_x_N,Fpress_y_N,Fpress_z_N,"
        << "Fbuoy_x_N,Fbuoy_y_N,Fbuoy_z_N,Fam_x_N,Fam_y_N,Fam_z_N,"
        << "F_x_N,F_y_N,F_z_N,T_x_Nm,T_y_Nm,T_z_Nm" << nl;
    const auto put = [&os](const vector& v)
    {
        os << ',' << v.x() << ',' << v.y() << ',' << v.z();
    };
    for (label i = 0; i < grains.size(); ++i)
    {
        os << i << ',' << grains.owner(i);
        put(grains.position(i));
        put(grains.velocity(i));
        os << ',' << 2*grains.radius(i) << ',' << e[i];
        put(Fd[i]); put(Fp[i]); put(Fb[i]); put(Fa[i]); put(Ft[i]); put(Tq[i]);
        os << nl;
    }
}

// ************************************************************************* //
