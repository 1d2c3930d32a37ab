// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// The coupling with YADE (constant/couplingProperties); MPI starts here when
// K = 1 (no -parallel), see yadeExchange. Drag and momentum see one viscosity:
// the transport model's (constant/transportProperties).
Foam::yade::particleCoupling coupling
(
    mesh, U, p, alpha, fPart, Kimp, KUp, DUDt,
    dimensionedScalar("nu", dimViscosity, laminarTransport)
);
