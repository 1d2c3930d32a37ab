// S1-S6 of the FoamCoupling exchange at the start of the step: the grains of
// YADE's iteration k N, the fields of the previous step. Updates alpha and the
// sources; the interface flux is re-weighted with the new fluid fraction.
const bool running = coupling.exchange();
if (running && coupling.enabled())
{
    alphaf = fvc::interpolate(alpha);
    alphaPhi = alphaf*phi;
}
