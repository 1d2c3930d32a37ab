/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::fv::grainDragDamping

Description
    Damps the turbulence kinetic energy where grains drag on the fluid.

    The RAS closures know nothing of the grains: their k diffuses into a
    packed bed, and the eddy viscosity there makes the bed hydraulically
    far too rough (docs/validation-sediment.md). A velocity fluctuation u'
    relative to grains at rest obeys, per unit fluid volume,

        du'/dt = -(Kimp/eps) u'

    with Kimp (1/s) the semi-implicit drag coefficient per unit cell volume
    and eps the fluid fraction, so k = u'.u'/2 decays at 2 Kimp/eps. The
    option adds that sink to the k equation, implicitly:

        dk/dt = ... - C 2 (Kimp/eps) k

    C = 1 - t_mf, with t_mf the part of the eddies' motion the grains follow
    (two-phase closures, e.g. Chauchat et al. 2017, GMD 10); C = 1 for a bed
    at rest. The omega equation is left alone, so nu_t = k/omega falls with k.

    Needs drag treatment semiImplicit (Kimp is zero otherwise).

    system/fvOptions:
        grainDamping
        {
            type        grainDragDamping;
            field       k;          // the k field (default k)
            coefficient 1;          // C = 1 - t_mf
        }

SourceFiles
    grainDragDamping.C

\*---------------------------------------------------------------------------*/

#ifndef grainDragDamping_H
#define grainDragDamping_H

#include "fvOption.H"

namespace Foam
{
namespace fv
{

class grainDragDamping
:
    public option
{
    // Private data

        //- C = 1 - t_mf
        scalar coefficient_;


public:

    TypeName("grainDragDamping");


    // Constructors

        grainDragDamping
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~grainDragDamping() = default;


    // Member Functions

        //- The implicit sink -C 2 Kimp/eps k on the k equation
        virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

        virtual bool read(const dictionary& dict);
};


} // End namespace fv
} // End namespace Foam

#endif
