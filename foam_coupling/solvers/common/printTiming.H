// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// Per-step wall clock of the fluid's own work, read by `scour bench profile`.
// tSolve: the equations, of which tMomentum the momentum equation (assembly and
// predictor) and tPressure the PISO correctors; the write is what stepClock has
// counted since. The exchange stages are timed in particleCoupling.
Info<< "Timing: solve " << tSolve << " s, momentum " << tMomentum
    << " s, pressure " << tPressure << " s, write "
    << stepClock.timeIncrement() << " s" << endl;
