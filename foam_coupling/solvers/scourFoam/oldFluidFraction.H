// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// The old-time fluid fraction of d(eps)/dt, and eps on the faces, after ++runTime.
// The exchange overwrote alpha before the time step advanced, so OpenFOAM stored
// the new eps as the old one (d(eps)/dt = 0): the previous exchange's eps goes
// back in as alpha.oldTime().
if (runTime.timeIndex() == runTime.startTimeIndex() + 1 && !alphaFromRestart)
{
    // The grains were there before the fluid's first step: no d(eps)/dt
    // from the switch from eps = 1 to the bed.
    alphaPrev == alpha;
}
alpha.oldTime() == alphaPrev;
alphaPrev == alpha;

// The interface flux re-weighted with the new fluid fraction
alphaf = fvc::interpolate(alpha);
alphaPhi = alphaf*phi;
