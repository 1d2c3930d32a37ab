/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::grainForces

Description
    The fluid's force and torque on each grain, returned to YADE in N and N m:

        F = F_drag + F_history + F_wall + F_pressure + F_buoyancy + F_addedMass
        F_drag      = K(d, |w|, eps) w,        w = u_f - v_p (undisturbed)
        F_pressure  = -rho_f V_p grad p        (kinematic p times rho_f)
        F_buoyancy  = -rho_f V_p g             (p has no hydrostatic part;
                                                YADE applies the weight)
        F_addedMass = C_m rho_f V_p (Du_f/Dt - g)
        T           = pi mu d^3 (curl(u_f)/2 - omega_p)

    and the coupled part whose reaction the fluid takes (the drag, the
    history force and the added mass on the fluid's acceleration). Model A
    of the volume-averaged equations: the fluid carries eps grad(p), so the
    pressure part of the interaction is not a source term.

    Added mass: YADE integrates a grain with density rho_p + C_m rho_f (the
    implicit -C_m rho_f V dv/dt half); -g removes the extra weight.

    Settings (couplingProperties):
        drag    { model NAME; treatment explicit | semiImplicit; }
        forces  { pressure BOOL; rotationalDrag BOOL; }
        wall    { model NAME; ... }     (wallModels/)
        history { model NAME; }         (historyForceModels/)

SourceFiles
    grainForces.C

\*---------------------------------------------------------------------------*/

#ifndef yadeGrainForces_H
#define yadeGrainForces_H

#include "fvMesh.H"
#include "yadeExchange.H"
#include "couplingConstants.H"
#include "dragModel.H"
#include "wallModel.H"
#include "historyForceModel.H"
#include "fluidSampler.H"
#include "kernelMap.H"
#include "undisturbedHistory.H"
#include "nearBedProfile.H"

namespace Foam
{
namespace yade
{

class grainForces
{
    // Private data

        couplingConstants c_;
        autoPtr<dragModel> drag_;

        //- Drag reaction as an implicit coefficient (semiImplicit)
        bool implicitDrag_;
        bool pressureForce_;
        bool rotationalDrag_;
        autoPtr<wallModel> wall_;
        autoPtr<historyForceModel> history_;

        //- Per grain: total force and torque, the coupled part, the columns
        //  of the particle output, K (kg/s), eps and the undisturbed slip
        vectorList force_, torque_, coupled_;
        vectorList Fdrag_, pressure_, buoyancy_, addedMass_;
        scalarList K_, eps_;
        vectorList slip_;

        //- Per grain: the fluid's implicit drag coefficient, a K with a the
        //  near-bed gain on the sampled velocity (nearBedProfile; K if none)
        scalarList Kfluid_;

        //- Per grain on every rank: the eddies' walk velocity it samples
        //  (nearBedProfile fluctuations; 0 if none)
        vectorList uPrime_;

        //- Scratch per grain, kept between exchanges (no reallocation): the
        //  undisturbed slip and the history force
        vectorList wU_, Fhist_;

        //- Wall time of the last compute's wall terms and of its history
        //  part (undisturbed slip and history force), s
        scalar wallTime_ = 0;
        scalar historyTime_ = 0;


public:

    // Constructors

        grainForces
        (
            const fvMesh& mesh,
            const dictionary& couplingDict,
            const couplingConstants& constants
        );


    // Member Functions

        //- Forces on the grains owned here from the sampled fluid; the coupled
        //  force (and K, drag for semiImplicit) summed to every rank after
        void compute
        (
            const yadeExchange& grains,
            const fluidSampler& fluid,
            const kernelMap& map,
            const undisturbedHistory& history,
            const nearBedProfile& nearBed,
            const scalar dt,
            const word& timeName
        );

        bool implicitDrag() const { return implicitDrag_; }

        const vectorList& force() const { return force_; }
        const vectorList& torque() const { return torque_; }
        const vectorList& coupled() const { return coupled_; }
        const vectorList& drag() const { return Fdrag_; }
        const vectorList& pressure() const { return pressure_; }
        const vectorList& buoyancy() const { return buoyancy_; }
        const vectorList& addedMass() const { return addedMass_; }
        const scalarList& K() const { return K_; }
        const scalarList& Kfluid() const { return Kfluid_; }
        const vectorList& fluctuation() const { return uPrime_; }
        const scalarList& eps() const { return eps_; }
        const vectorList& slip() const { return slip_; }
        scalar wallTime() const { return wallTime_; }
        scalar historyTime() const { return historyTime_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
