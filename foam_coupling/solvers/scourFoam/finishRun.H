// Write the last state (also when YADE ended the run between write times)
if (!runTime.writeTime())
{
    runTime.writeNow();
}
if (coupling.enabled())
{
    Info<< "Coupling: largest momentum imbalance |sum F + int f| / sum|F| = "
        << coupling.maxBalanceError() << nl << endl;
}
