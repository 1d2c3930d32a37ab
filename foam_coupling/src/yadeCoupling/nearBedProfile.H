/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::yade::nearBedProfile

Description
    The flow at a bed grain's own height, below what the cells resolve.

    Cells of about one grain diameter cannot hold the rise of the velocity
    through the top grain layer: every grain of the bed's top cell samples
    about the same slow pore flow, so a grain that sticks out and one sunk
    in its pocket get the same drag (docs/validation-sediment.md). Here a
    grain between the local zero plane and the first clear-fluid cell above
    it samples the rough-bed log law instead:

        u(z) = (u* / kappa) ln((z - z_d)/z0),  u* = Cmu^(1/4) sqrt(k_r)

    - z_b, the local bed surface: where the fluid fraction of the grain's
      column of cells (walked through the faces facing up and down) crosses
      surfaceFluidFraction, linear between cell centres;
    - z_d = z_b - zeroPlaneOverDiameter d, z0 = z0OverDiameter d;
    - k_r, U_r: the first cell above z_b whose fluid fraction is at least
      clearFluidFraction (the log layer's u* from its k, as a wall function
      takes it); the log law acts along U_r's direction.

    It enters as a gain a >= 1 on the sampled velocity u_s, such that a u_s
    has the log law's component along U_r, capped at maxGain: the drag is
    K (a u_s - v), and the fluid's implicit coefficient is a K, so the
    reaction balances the grain's force exactly.
    Grains below z_d + z0, above the reference cell, or in a column that
    leaves the rank or the mesh keep a = 1 (the resolved flow).

    Settings: the sub-dictionary nearBed of couplingProperties
        profile                none | logLaw
        kappa                  0.41
        zeroPlaneOverDiameter  0.25
        z0OverDiameter         0.0833
        surfaceFluidFraction   0.7
        clearFluidFraction     0.95
        maxGain                20
        fluctuations           false   // an Ornstein-Uhlenbeck walk u' on the
        lagrangianTimeScale    0.3     // log-law grains: sigma^2 = 2k/3 of the
        seed                   1       // reference cell, T_L = 0.3 k/eps

    With fluctuations the drag is K (a u_s + u' - v) and the fluid's explicit
    part K (v - u'): the balance stays exact. The walk is not checkpointed: a
    resumed run starts it again from zero.

SourceFiles
    nearBedProfile.C

\*---------------------------------------------------------------------------*/

#ifndef yadeNearBedProfile_H
#define yadeNearBedProfile_H

#include "fvMesh.H"
#include "volFields.H"
#include "yadeExchange.H"
#include "Random.H"

namespace Foam
{
namespace yade
{

class nearBedProfile
{
    // Private data

        const fvMesh& mesh_;
        bool active_;
        //- von Karman's constant (the case's, sediment.KAPPA)
        scalar kappa_;
        scalar zeroPlane_, z0_, surfaceAlpha_, clearAlpha_, maxGain_;

        //- The eddies' random walk on the log-law grains' velocity
        bool fluctuations_;
        scalar timeScale_;
        Random rng_;

        //- Per grain: the walk's velocity, kept between exchanges
        vectorList state_;

        //- Per grain on every rank: this exchange's walk velocity (0 if none)
        vectorList fluctuation_;

        //- Against gravity
        vector up_;

        //- Per cell: the neighbour across the face facing up / down (-1: none)
        labelList upCell_, downCell_;

        //- Per grain: the gain on its sampled velocity (1 where not applied)
        scalarList gain_;

        //- Grains with a gain above 1 in the last exchange, over all ranks
        label nApplied_;


    // Private Member Functions

        void buildColumns();

        //- The gain of one grain in cell c (1 if the profile does not apply)
        scalar gainOf
        (
            const label c,
            const point& x,
            const scalar d,
            const vector& uS,
            const volScalarField& alpha,
            const volScalarField& k,
            const volVectorField& U,
            label& ref
        ) const;


public:

    // Constructors

        nearBedProfile(const fvMesh& mesh, const dictionary& dict, const vector& g);


    // Member Functions

        bool active() const { return active_; }

        //- Each owned grain's gain from this exchange's fields (collective)
        void compute
        (
            const yadeExchange& grains,
            const labelList& cellOf,
            const vectorList& uS,
            const scalar dt
        );

        //- Gain per grain on every rank (1 where not applied)
        const scalarList& gain() const { return gain_; }

        //- Walk velocity per grain on every rank (0 where not applied)
        const vectorList& fluctuation() const { return fluctuation_; }

        label nApplied() const { return nApplied_; }
};

} // End namespace yade
} // End namespace Foam

#endif

// ************************************************************************* //
