// Momentum of the plain incompressible fluid (no grains: no fluid-fraction terms)
//   dU/dt + div(phi U) + div(R_eff) = -grad p
fvVectorMatrix UEqn
(
    fvm::ddt(U)
  + fvm::div(phi, U)
  + turbulence->divDevReff(U)
);

UEqn.relax();

if (piso.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));
}
