# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Equilibrium scour depth at a circular pile from the empirical references in
../shared/data/scour_equilibrium_references.csv (order-of-magnitude references,
not data; the file lists their sources and limits).

The formulas and coefficients are coded here (with the file's sources), so a
checkout without ../shared still has them; the file, where present, is only read
to list what it holds.

Evaluated for a circular pile aligned with the flow: HEC-18 CSU with K1 = K2 = 1,
K3 = 1.1 (clear water / plane bed, marked "verify" in the file), K4 = 1; Froehlich
(1991) with Phi = 1, in analysis mode (without its '+ a' safety term); both capped
at 2.4 a for Fr <= 0.8 and 3.0 a above, as the file says. Sumer & Fredsoe's S/D =
1.3 is for a live bed. Lengths in m.
"""
from __future__ import annotations

import csv
from pathlib import Path

REFERENCES_CSV = (Path(__file__).resolve().parents[2] / "shared" / "data"
                  / "scour_equilibrium_references.csv")


def read_references(path=REFERENCES_CSV) -> dict:
    """{id: row} of the references file (a '#' comment block, then a header); {} if absent."""
    path = Path(path)
    if not path.exists():
        return {}
    lines = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
    return {r["id"]: r for r in csv.DictReader(lines)}


KNOWN = ("sumer_fredsoe_livebed", "hec18_csu", "froehlich_1991")


def S_over_D(pile_diameter_m: float, water_depth_m: float, froude: float, d50_m: float,
             refs=KNOWN) -> dict:
    """{reference name: equilibrium S/D} for the reference ids in refs (default: all)."""
    a, y1, fr = pile_diameter_m, water_depth_m, froude
    cap = (2.4 if fr <= 0.8 else 3.0) * a
    out = {}
    if "sumer_fredsoe_livebed" in refs:
        out["Sumer & Fredsoe live bed, S/D = 1.3"] = 1.3
    if "hec18_csu" in refs:
        ys = 2.0 * 1.0 * 1.0 * 1.1 * 1.0 * a ** 0.65 * y1 ** 0.35 * fr ** 0.43
        out["HEC-18 CSU"] = min(ys, cap) / a
    if "froehlich_1991" in refs:
        ys = 0.32 * 1.0 * a ** 0.62 * y1 ** 0.47 * fr ** 0.22 * d50_m ** -0.09
        out["Froehlich (1991)"] = min(ys, cap) / a
    return out
