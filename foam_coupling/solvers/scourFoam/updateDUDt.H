// Fluid acceleration DU/Dt = dU/dt + (U.grad)U, sampled at the grains for the added mass.
if (coupling.needDUDt())
{
    DUDt = fvc::ddt(U) + fvc::div(phi, U) - fvc::div(phi)*U;
}
