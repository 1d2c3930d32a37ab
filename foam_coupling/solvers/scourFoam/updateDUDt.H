// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (C) 2026 The scour project
// This file is part of scour; see LICENSE.
// Fluid acceleration DU/Dt = dU/dt + (U.grad)U, sampled at the grains for the added mass.
if (coupling.needDUDt())
{
    DUDt = fvc::ddt(U) + fvc::div(phi, U) - fvc::div(phi)*U;
}
