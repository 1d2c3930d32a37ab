// Momentum of the volume-averaged fluid, per unit fluid mass:
// d(eps U)/dt + div(eps phi U) - div(eps nu grad U) - div(eps nu dev2(T(grad U)))
//   = -eps grad p + fPart - Kimp U + KUp
tmp<volScalarField> alphaNu(alpha*nu);

fvVectorMatrix UEqn
(
    fvm::ddt(alpha, U)
  + fvm::div(alphaPhi, U)
  - fvm::laplacian(alphaNu(), U)
  - fvc::div(alphaNu()*dev2(T(fvc::grad(U))))
 ==
    fPart
  - fvm::Sp(Kimp, U)
  + KUp
);

UEqn.relax();

if (piso.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p));
}
