# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Single-sphere settling (ten Cate et al. 2002): trajectory, metrics, figure.

Definitions (the same for every case and every solver):
    gap/d          (z_centre - z_floor - d/2) / d
    plateau        the largest downward speed before the gap falls below 0.5 d
    arrival        the first time the gap falls below 0.02 d
    gap RMS        RMS of gap/d(sim) - gap/d(exp) over the digitised points with
                   0 <= t <= the experiment's last point (its arrival)
Where a second, independent digitisation of the trajectory is shipped (E1), the
metrics add the gap RMS against it and the RMS between the two digitisations
(the first interpolated at the second's points): the data's own floor.
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from scour.core.atomic import write_text

from .plots import pyplot

DATA = Path(__file__).resolve().parent.parent / "cases" / "tencate2002" / "validation" / "data"


def _data_lines(path: Path) -> list:
    """The header and rows of a data CSV, without its # provenance block."""
    return [ln for ln in path.read_text().splitlines() if ln.strip() and not ln.startswith("#")]


def cases_table() -> dict:
    """E1-E4 rows of the cases file: rho_f, mu_f (Pa s), u_inf, Re, St, u_max."""
    out = {}
    for row in csv.DictReader(_data_lines(DATA / "tencate2002_cases.csv")):
        out[row["case"]] = {k: (v if k == "case" else float(v)) for k, v in row.items()}
    return out


def experiment(case: str):
    """(t, gap/d) and (t, u) digitised series, or None where not shipped (E2)."""
    def read(name):
        f = DATA / f"tencate2002_{case}_{name}.csv"
        if not f.exists():
            return None
        a = np.genfromtxt(_data_lines(f), delimiter=",", names=True)
        return a[np.argsort(a["t_s"], kind="stable")]
    return read("trajectory"), read("velocity")


def second_trajectory(case: str):
    """(t, gap/d) of the second digitisation, sorted in t, or None."""
    f = DATA / f"tencate2002_{case}_trajectory_second.csv"
    if not f.exists():
        return None
    a = np.genfromtxt(_data_lines(f), delimiter=",", names=True)
    return a[np.argsort(a["t_s"], kind="stable")]


def _gap_rms(t, gap, ref) -> float:
    sel = ref["t_s"] >= 0
    return float(np.sqrt(np.mean((np.interp(ref["t_s"][sel], t, gap)
                                  - ref["gap_over_d"][sel]) ** 2)))


def trajectory(t, z_centre, w, d, z_floor=0.0) -> dict:
    t, z, w = (np.asarray(a, float) for a in (t, z_centre, w))
    return {"t_s": t, "z_centre_m": z, "gap_over_d": (z - z_floor - 0.5 * d) / d, "w_m_per_s": w}


def metrics(traj: dict, case: str) -> dict:
    tab = cases_table()[case]
    t, gap, w = traj["t_s"], traj["gap_over_d"], traj["w_m_per_s"]
    falling = gap > 0.5
    plateau = float(np.max(-w[falling])) if falling.any() else float("nan")
    arrived = np.nonzero(gap < 0.02)[0]
    arrival = float(t[arrived[0]]) if arrived.size else None
    umax = float(tab["umax_exp_m_s_derived"])
    out = {"case": case, "plateau_velocity_m_s": plateau,
           "plateau_rel_error": plateau / umax - 1, "umax_exp_m_s": umax,
           "arrival_time_s": arrival, "gap_rms_error_d": None}
    exp_traj, _ = experiment(case)
    if exp_traj is not None:
        out["gap_rms_error_d"] = _gap_rms(t, gap, exp_traj)
    second = second_trajectory(case)
    if second is not None:
        out["gap_rms_error_d_second_digitisation"] = _gap_rms(t, gap, second)
        if exp_traj is not None:
            out["gap_rms_between_digitisations_d"] = _gap_rms(
                exp_traj["t_s"], exp_traj["gap_over_d"], second)
    return out


def write_csv(traj: dict, path: Path) -> None:
    cols = ["t_s", "z_centre_m", "gap_over_d", "w_m_per_s"]
    rows = [",".join(cols)] + [",".join(f"{v:.9g}" for v in row)
                               for row in zip(*(traj[c] for c in cols))]
    write_text(path, "\n".join(rows) + "\n")


def figure(trajs: dict, case: str, path: Path, title: str = "") -> None:
    """Gap/d and w against t: the simulations in trajs (label -> traj) and the experiment."""
    plt = pyplot()
    exp_traj, exp_vel = experiment(case)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for label, tr in trajs.items():
        a1.plot(tr["t_s"], tr["gap_over_d"], label=label)
        a2.plot(tr["t_s"], tr["w_m_per_s"], label=label)
    if exp_traj is not None:
        a1.plot(exp_traj["t_s"], exp_traj["gap_over_d"], "ko", ms=4, label="ten Cate et al. 2002")
    second = second_trajectory(case)
    if second is not None:
        a1.plot(second["t_s"], second["gap_over_d"], "k^", ms=5, mfc="none",
                label="same, second digitisation")
    if exp_vel is not None:
        a2.plot(exp_vel["t_s"], exp_vel["u_m_per_s"], "ko", ms=4, label="ten Cate et al. 2002")
    a1.set(xlabel="t (s)", ylabel="gap / d", ylim=(0, 8.5))
    a2.set(xlabel="t (s)", ylabel="w (m/s), negative down")
    a1.legend(fontsize=8)
    a2.legend(fontsize=8)
    fig.suptitle(title or f"ten Cate {case}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
