// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// Write the fields at write times, then the write.complete marker.
runTime.write();
if (runTime.writeTime())
{
    // Written last: a run killed while writing this time leaves no
    // marker, so `scour run --resume` does not restart from it.
    OFstream(runTime.timePath()/"write.complete")()
        << runTime.timeName() << endl;
}
