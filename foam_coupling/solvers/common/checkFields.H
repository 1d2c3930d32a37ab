// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// Stop on a non-finite or exploding U or p, naming field, cell, position and
// time, before the bad state is written or handed to YADE. std::isfinite
// raises no floating-point trap, so this runs before anything compares a NaN.
// The limit is controlDict's scourMaxVelocity (m/s; written by `scour run`
// from the case's physical velocity scale, absent = no magnitude limit).
// Both solvers say "scourFoam blow-up:", the words scour/run.py looks for.
{
    const scalar Ulimit =
        runTime.controlDict().lookupOrDefault<scalar>("scourMaxVelocity", GREAT);
    label badCell = -1;
    string what;
    scalar badValue = 0;
    const vectorField& Uc = U.primitiveField();
    const scalarField& pc = p.primitiveField();
    forAll(Uc, celli)
    {
        const vector& u = Uc[celli];
        if (!std::isfinite(u.x()) || !std::isfinite(u.y()) || !std::isfinite(u.z()))
        {
            badCell = celli; what = "non-finite U"; break;
        }
        if (!std::isfinite(pc[celli]))
        {
            badCell = celli; what = "non-finite p"; badValue = 0; break;
        }
        const scalar m = mag(u);
        if (m > Ulimit)
        {
            badCell = celli; what = "exploding U"; badValue = m; break;
        }
    }
    // Every rank must know, or the healthy ones wait for ever in the next solve
    label anyBad = (badCell >= 0) ? 1 : 0;
    reduce(anyBad, maxOp<label>());
    if (anyBad)
    {
        if (badCell >= 0)
        {
            const point& x = mesh.C()[badCell];
            FatalErrorInFunction
                << "scourFoam blow-up: " << what << " in cell " << badCell
                << " at (" << x.x() << ' ' << x.y() << ' ' << x.z() << ") m, time "
                << runTime.timeName() << " s, time step " << runTime.timeIndex();
            if (what == "exploding U")
            {
                FatalError
                    << ": |U| = " << badValue << " m/s > scourMaxVelocity = "
                    << Ulimit << " m/s";
            }
            FatalError << exit(FatalError);
        }
        // The rank that found it reports; the others stop quietly with it
        Pstream::exit(1);
    }
}
