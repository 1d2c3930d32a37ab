/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright (C) 2026 The scour project
    This file is part of scour; see LICENSE.
-------------------------------------------------------------------------------
Description
    The constants of YADE 2023.02a's FoamCoupling wire protocol (serial-YADE
    mode), named once. See docs/coupling-protocol.md for the exchange order.

\*---------------------------------------------------------------------------*/

#ifndef yadeMpiTags_H
#define yadeMpiTags_H

namespace Foam
{
namespace yade
{
    //- Tag of the 6-double force/torque record, owner -> YADE (S4, point mode)
    constexpr int forceTag = 1005;

    //- Tag of the fluid time step, fluid master -> YADE (S5)
    constexpr int dtTag = 1050;

    //- World rank of YADE (root of every broadcast)
    constexpr int yadeRank = 0;

    //- World rank YADE hard-codes as the fluid master
    constexpr int fluidMasterRank = 1;

    //- Count that killMPI() broadcasts in the S1 slot
    constexpr int killMpiCount = 10;

    //- Doubles per particle record: x y z, vx vy vz, wx wy wz, radius
    constexpr int recordSize = 10;

    //- Doubles per force record: Fx Fy Fz, Tx Ty Tz
    constexpr int forceSize = 6;

    //- MPI colour of the fluid ranks' own communicator (YADE uses 2)
    constexpr int fluidColour = 1;
}
}

#endif
