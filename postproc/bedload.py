# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The bedload of a periodic-bed run (scene.kind periodic_bed), and the laws it is
compared with.

Rate: yade/transport.csv (yade_scripts/bedload_rate.py) holds q_s(t) = sum(V_p u_x) /
(Lx Ly); the run's rate is its mean over the last AVERAGE_FRACTION of the released
time (the first part is the bed's start-up from rest), with the standard error of
that mean from BLOCKS block means (the samples are correlated; blocks are not).
Dimensionless: q* = q_s / sqrt((s - 1) g d50^3) (Einstein number).

Bed surface: from the last yade/bedload/<t>.csv, the solid fraction phi(z) in slices
of SLICE_D50 d50 (each grain cut exactly by the slices' planes); the surface z_b is
the highest z where phi falls through half its bulk value (the bulk: the median of
the slices between 1 d50 above the floor and 2 d50 below the nominal top). The Shields
number of the run is taken at z_b (tau_b = rho_f g_b (H - z_b)), not at the nominal top.

Laws (sediment-references.md):
    Meyer-Peter & Mueller (1948)   q* = 8 (theta - 0.047)^1.5
    Wong & Parker (2006)           q* = 3.97 (theta - 0.0495)^1.5
both for plane beds of unisize gravel at moderate theta (to about 0.2-0.3), with a
laboratory scatter of about a factor 2.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .readers import read_field

AVERAGE_FRACTION = 0.5
BLOCKS = 5
SLICE_D50 = 0.25


def q_star_mpm(theta):
    return 8.0 * np.maximum(np.asarray(theta, dtype=float) - 0.047, 0.0) ** 1.5


def q_star_wong_parker(theta):
    return 3.97 * np.maximum(np.asarray(theta, dtype=float) - 0.0495, 0.0) ** 1.5


def read_transport(run_dir) -> dict:
    path = Path(run_dir) / "yade" / "transport.csv"
    if not path.exists():
        raise FileNotFoundError(f"{path}: no transport record (not a periodic-bed run, or "
                                f"it never got past its spin-up)")
    a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {"t_s": a[:, 0], "q_m2_s": a[:, 1], "n_moving": a[:, 2], "u_x_max_m_s": a[:, 3]}


def mean_rate(tr: dict) -> dict:
    """Mean q_s over the last AVERAGE_FRACTION of the record, and its standard error."""
    t, q = tr["t_s"], tr["q_m2_s"]
    if len(t) < 2 * BLOCKS:
        raise ValueError(f"transport record of {len(t)} samples: too short to average "
                         f"(at least {2 * BLOCKS}); run longer")
    t0 = t[-1] - AVERAGE_FRACTION * (t[-1] - t[0])
    sel = q[t >= t0]
    blocks = np.array([b.mean() for b in np.array_split(sel, BLOCKS)])
    return {"q_m2_s": float(sel.mean()), "q_stderr_m2_s": float(blocks.std(ddof=1) / math.sqrt(BLOCKS)),
            "average_from_s": float(t0), "average_to_s": float(t[-1]),
            "n_moving_mean": float(tr["n_moving"][t >= t0].mean()),
            "drift": float((blocks[-1] - blocks[0]) / max(abs(sel.mean()), 1e-300))}


def last_snapshot(run_dir) -> np.ndarray:
    folder = Path(run_dir) / "yade" / "bedload"
    files = sorted(folder.glob("*.csv"), key=lambda p: float(p.stem))
    if not files:
        raise FileNotFoundError(f"{folder}: no grain snapshot")
    return np.loadtxt(files[-1], delimiter=",", skiprows=1, ndmin=2)


def solid_fraction_profile(grains: np.ndarray, area_m2: float, d50: float, z_top: float):
    """(z centres, phi) in slices of SLICE_D50 d50 from the floor to z_top."""
    dz = SLICE_D50 * d50
    edges = np.arange(0.0, z_top + dz, dz)
    z, r = grains[:, 3], grains[:, 4]

    def cap(h):   # volume of a sphere below height h above its centre (clipped)
        h = np.clip(h, -r, r)
        return np.pi * (r * r * h - h ** 3 / 3.0) + 2.0 / 3.0 * np.pi * r ** 3
    below = np.array([cap(e - z).sum() for e in edges])
    phi = np.diff(below) / (area_m2 * dz)
    return 0.5 * (edges[1:] + edges[:-1]), phi


def bed_surface(zc: np.ndarray, phi: np.ndarray, d50: float, nominal_top_m: float) -> dict:
    bulk = (zc > d50) & (zc < nominal_top_m - 2 * d50)
    phi_bulk = float(np.median(phi[bulk])) if bulk.any() else float(phi.max())
    half = 0.5 * phi_bulk
    above = np.nonzero(phi >= half)[0]
    k = above[-1]
    if k + 1 < len(phi):   # linear between the last slice above half and the next
        z_b = zc[k] + (phi[k] - half) / (phi[k] - phi[k + 1]) * (zc[k + 1] - zc[k])
    else:
        z_b = zc[k]
    return {"z_b_m": float(z_b), "phi_bulk": phi_bulk}


def flow_profile(run_dir, case, z_b_m: float) -> dict:
    """The fluid over the bed at the last written time, averaged over each layer of the
    uniform box mesh (blockMesh orders its cells x fastest, then y, then z): U_x, k and
    nu_t against z, and the independent check of the flow over the bed, the speed under
    the slip lid against the rough-bed log law, u/u* = ln(30 h / k_s)/kappa with
    k_s = 2.5 d50 and h = H - z_b; the bed's effective k_s follows from the same law."""
    from scour.case import sediment
    nx, ny, nz = case.domain.cells
    H = case.domain.max_m[2]
    dz = H / nz
    zc = (np.arange(nz) + 0.5) * dz
    ux = read_field(run_dir, "U")[:, 0].reshape(nz, ny * nx).mean(axis=1)
    out = {"z_m": zc.tolist(), "u_x_m_s": ux.tolist()}
    for name in ("k", "nut"):
        try:
            out[name] = read_field(run_dir, name).reshape(nz, ny * nx).mean(axis=1).tolist()
        except (FileNotFoundError, IndexError, ValueError):
            pass
    h = H - z_b_m
    u_star = math.sqrt(case.flow.body_force_m_s2[0] * h)
    d = case.grains.diameter_m
    z0_eff = h * math.exp(-sediment.KAPPA * ux[-1] / u_star)
    out.update(u_star_m_s=u_star,
               u_lid_over_u_star=float(ux[-1] / u_star),
               u_lid_over_u_star_log_law=math.log(h / sediment.roughness_length_m(d))
               / sediment.KAPPA,
               k_s_effective_over_d50=float(30 * z0_eff / d))
    return out


def analyse(run_dir, case) -> dict:
    """The run's bedload metrics (case: the run's Case)."""
    from scour.case import sediment
    g = math.sqrt(sum(c * c for c in case.run.gravity_m_s2))
    d, s = case.grains.diameter_m, case.grains.rho_kg_m3 / case.fluid.rho_kg_m3
    lx, ly, H = case.domain.max_m
    rate = mean_rate(read_transport(run_dir))
    grains = last_snapshot(run_dir)
    zc, phi = solid_fraction_profile(grains, lx * ly, d, H)
    surf = bed_surface(zc, phi, d, case.scene.bed_thickness_m)
    g_b = case.flow.body_force_m_s2[0]
    theta = g_b * (H - surf["z_b_m"]) / ((s - 1) * g * d)
    scale = math.sqrt((s - 1) * g * d ** 3)
    n = sediment.numbers(case)
    return {"shields": theta, "shields_nominal": n["shields"],
            "q_m2_s": rate["q_m2_s"], "q_star": rate["q_m2_s"] / scale,
            "q_star_stderr": rate["q_stderr_m2_s"] / scale,
            "q_star_wong_parker": float(q_star_wong_parker(theta)),
            "q_star_mpm": float(q_star_mpm(theta)),
            "body_force_m_s2": g_b, "bed_surface_m": surf["z_b_m"], "phi_bulk": surf["phi_bulk"],
            "d_star": n["d_star"], "shields_critical_soulsby_whitehouse": n["shields_critical"],
            "average_from_s": rate["average_from_s"], "average_to_s": rate["average_to_s"],
            "n_moving_mean": rate["n_moving_mean"], "grains": int(len(grains)),
            "rate_drift": rate["drift"],
            "profile": {"z_m": zc.tolist(), "phi": phi.tolist()},
            "flow": flow_profile(run_dir, case, surf["z_b_m"])}
