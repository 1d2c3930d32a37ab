// YADE's last exchange carries its final state; the fluid then solved one
// more step. Fields and grains of that exchange were written together if it
// fell on a write time; otherwise keep the last solved state.
if (coupling.enabled() && !coupling.lastExchangeWasWriteTime() && runTime.timeIndex() > 0)
{
    runTime.writeNow();
}
if (coupling.enabled())
{
    Info<< "Coupling: largest momentum imbalance |sum F + int f| / sum|F| = "
        << coupling.maxBalanceError() << nl << endl;
}
