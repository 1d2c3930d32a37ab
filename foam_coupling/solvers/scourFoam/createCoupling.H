// The coupling with YADE and the fluid properties (constant/couplingProperties).
// MPI starts here when K = 1 (no -parallel); see yadeExchange.
Foam::yade::particleCoupling coupling(mesh, U, p, alpha, fPart, Kimp, KUp, DUDt);
const dimensionedScalar& nu = coupling.nu();
