// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// After YADE's terminate signal: the last state written, the balance reported.
// YADE's last exchange carries its final state; the fluid then solved one
// more step. Fields and grains of that exchange were written together if it
// fell on a write time; otherwise keep the last solved state.
if (!coupling.lastExchangeWasWriteTime() && runTime.timeIndex() > 0)
{
    runTime.writeNow();
}
Info<< "Coupling: largest momentum imbalance |sum F + int f| / sum|F| = "
    << coupling.maxBalanceError() << nl << endl;

// Peak resident memory (the kernel's high-water mark, VmHWM in /proc/self/status):
// `scour bench paper` reports it for each side; summed over the fluid ranks.
{
    label peakKiB = 0;
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
    {
        if (line.compare(0, 6, "VmHWM:") == 0)
        {
            peakKiB = std::stol(line.substr(6));
        }
    }
    Info<< "Peak resident memory: " << returnReduce(peakKiB, sumOp<label>())
        << " kB over " << Pstream::nProcs() << " fluid rank(s), largest "
        << returnReduce(peakKiB, maxOp<label>()) << " kB" << nl << endl;
}
