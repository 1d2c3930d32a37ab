# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Flow around a pile on a rigid bed (Roulund et al. 2005, issue 4): from one run
directory of a ``domain.kind = 'pile_channel'`` case, the validation outputs.

    profiles.csv / .png   U_x on the plane of symmetry (y = W/2) at z = 5 cm and 10 cm
                          from inlet to outlet, and beside the pile (x = pile axis, from
                          the pile surface to each side wall) at the same heights
                          (the paper's Figure 6)
    bed_shear.csv / .png  bed shear stress amplification tau/tau_inf on the bed faces
    metrics.json          amplification maximum, horseshoe-vortex separation, Strouhal
                          number, mean drag coefficient (keys in :func:`analyse`)

Conventions (SI; lengths over D are measured from the pile axis x = pile.x_m, y = W/2):

* fields: UMean / wallShearStressMean (fieldAverage from flow.average_start_s) at the
  latest write time if both are there ('mean'), else U / wallShearStress
  ('instantaneous');
* bed shear: OpenFOAM's wallShearStress is the wall's stress on the fluid,
  (-n) . R_eff with n the outward normal: on the bed it points against the flow.
  Here tau = -wallShearStress (the fluid's stress on the bed, along the flow), and
  |tau| is the magnitude of its bed-parallel (x, y) part, kinematic (m^2/s^2);
* tau_inf: area-weighted mean |tau| over the full-width strip 1 D after the inlet to
  2 D before the pile axis (:data:`TAU_INF_STRIP`). At 2 D upstream the potential-flow
  deficit of the pile is (R/x)^2 = 6 % on the plane of symmetry and it vanishes in the
  width mean; the strip's own streamwise change is reported (tau_inf_strip_change);
* theta: angle around the pile axis from the upstream stagnation line, degrees,
  positive towards +y (90 = the +y side, +-180 = the wake line);
* separation / reversal positions: distances *upstream* (positive numbers) of the
  pile axis or of the pile front (x = x_axis - D/2), over D;
* Strouhal number St = f D / V from the lift coefficient Cl (force along y) written by
  the 'pileForces' function object each step, samples with t >= flow.average_start_s.

The numerics are pure functions of numpy arrays (tested in tests/unit/test_pile_flow.py);
only :func:`read_state`, :func:`sample_points` and :func:`bed_faces` touch pyvista.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scour import case as case_mod
from scour.core.atomic import write_json, write_text

from .plots import pyplot

#: Heights of the paper's velocity profiles (m above the bed).
PROFILE_HEIGHTS_M = (0.05, 0.10)
#: Undisturbed upstream strip for tau_inf: x from inlet + a*D to axis - b*D.
TAU_INF_STRIP = (1.0, 2.0)
#: Bed-shear map (and the search window of the maximum), x/D and |y|/D from the axis.
MAP_WINDOW = ((-3.0, 5.0), (-3.0, 3.0))
MIN_CYCLES = 2.0
#: Below this Cl RMS (over the window) the wake is taken as not shedding: no St.
MIN_CL_RMS = 0.01


@dataclass(frozen=True)
class Geometry:
    """What the analysis needs from the case (SI)."""
    D: float
    x_axis: float
    y_axis: float
    L: float
    W: float
    H: float
    V: float
    nu: float
    average_start_s: float

    @classmethod
    def from_case(cls, case) -> "Geometry":
        if case.domain.kind != "pile_channel":
            raise ValueError(f"case {case.name!r}: domain.kind = {case.domain.kind!r}, "
                             f"the pile analysis needs 'pile_channel'")
        if case.pile.shape != "circle" or case.pile.count != 1:
            # its bed windows, profile lines and Strouhal number are about one cylinder
            raise ValueError(f"case {case.name!r}: pile.shape = {case.pile.shape!r}, "
                             f"pile.count = {case.pile.count}: the pile-flow analysis knows "
                             f"one circular pile; allowed: pile.shape = 'circle', "
                             f"pile.count = 1")
        L, W, H = case.domain.max_m
        return cls(D=case.pile.diameter_m, x_axis=case.pile.x_m, y_axis=0.5 * W, L=L, W=W,
                   H=H, V=case.flow.mean_velocity_m_s, nu=case.fluid.nu_m2_s,
                   average_start_s=case.flow.average_start_s)


# ==== pure numerics ==================================================================
def polar(x, y, g: Geometry):
    """(r/D, theta in degrees) around the pile axis; theta = 0 upstream, +90 at +y."""
    dx, dy = np.asarray(x, float) - g.x_axis, np.asarray(y, float) - g.y_axis
    return np.hypot(dx, dy) / g.D, np.degrees(np.arctan2(dy, -dx))


def profile_lines(g: Geometry, heights=PROFILE_HEIGHTS_M, step_over_D: float = 0.02) -> dict:
    """Sample points (n, 3) of the Figure 6 lines, named 'symmetry_z<cm>cm',
    'side+_z<cm>cm' (x = axis, pile surface to y = W) and 'side-_z<cm>cm'
    (pile surface to y = 0). Points inside the pile are left out."""
    step = step_over_D * g.D
    xs = np.linspace(0.0, g.L, int(round(g.L / step)) + 1)
    xs = xs[np.abs(xs - g.x_axis) >= 0.5 * g.D]
    half = g.W - g.y_axis - 0.5 * g.D
    ys = 0.5 * g.D + np.linspace(0.0, half, int(round(half / step)) + 1)
    out = {}
    for z in heights:
        tag = f"z{100 * z:g}cm"
        out[f"symmetry_{tag}"] = np.column_stack([xs, np.full_like(xs, g.y_axis),
                                                  np.full_like(xs, z)])
        for sign, name in ((1.0, "side+"), (-1.0, "side-")):
            out[f"{name}_{tag}"] = np.column_stack([np.full_like(ys, g.x_axis),
                                                    g.y_axis + sign * ys,
                                                    np.full_like(ys, z)])
    return out


def tau_from_wall_shear(wss) -> np.ndarray:
    """The fluid's stress on the bed (along the flow) from OpenFOAM's wallShearStress."""
    return -np.asarray(wss, float)


def tau_inf(centres, areas, tau_mag, g: Geometry, strip=TAU_INF_STRIP) -> dict:
    """Area-weighted mean |tau| over the full-width strip x in [a D, x_axis - b D]
    (strip = (a, b)); also the relative change between its downstream and upstream
    halves (a check that the strip is undisturbed)."""
    x = np.asarray(centres, float)[:, 0]
    a = np.asarray(areas, float)
    t = np.asarray(tau_mag, float)
    x0, x1 = strip[0] * g.D, g.x_axis - strip[1] * g.D
    if not x1 > x0:
        raise ValueError(f"tau_inf strip x in [{x0:.4g}, {x1:.4g}] m is empty: the pile is "
                         f"too close to the inlet for strip = {strip}")
    sel = (x >= x0) & (x <= x1)
    if not sel.any():
        raise ValueError(f"no bed face centre in the tau_inf strip x in [{x0:.4g}, {x1:.4g}] m")
    mean = float(np.sum(a[sel] * t[sel]) / np.sum(a[sel]))
    xm = 0.5 * (x0 + x1)
    up, down = sel & (x < xm), sel & (x >= xm)
    change = None
    if up.any() and down.any():
        m_up = np.sum(a[up] * t[up]) / np.sum(a[up])
        m_down = np.sum(a[down] * t[down]) / np.sum(a[down])
        change = float((m_down - m_up) / mean)
    return {"tau_inf": mean, "x0_over_D": (x0 - g.x_axis) / g.D,
            "x1_over_D": (x1 - g.x_axis) / g.D, "faces": int(sel.sum()), "change": change}


def amplification_max(centres, amp, g: Geometry, window=MAP_WINDOW) -> dict:
    """Largest tau/tau_inf among the bed faces whose centre is in the window
    (x/D, y/D ranges from the pile axis), with its position."""
    c = np.asarray(centres, float)
    amp = np.asarray(amp, float)
    xd, yd = (c[:, 0] - g.x_axis) / g.D, (c[:, 1] - g.y_axis) / g.D
    (xa, xb), (ya, yb) = window
    sel = (xd >= xa) & (xd <= xb) & (yd >= ya) & (yd <= yb) & np.isfinite(amp)
    if not sel.any():
        raise ValueError(f"no bed face in the window x/D {window[0]}, y/D {window[1]}")
    i = np.flatnonzero(sel)[np.argmax(amp[sel])]
    r, th = polar(c[i, 0], c[i, 1], g)
    return {"max": float(amp[i]), "x_over_D": float(xd[i]), "y_over_D": float(yd[i]),
            "r_over_D": float(r), "theta_deg": float(th)}


def centreline(centres, ybounds, values, y_c: float, tol: float = 1e-9):
    """Values along the line y = y_c from the faces that touch it: faces whose
    y-extent [ymin, ymax] contains y_c (the two rows either side when a mesh line
    lies on it), averaged at equal x. Returns (x sorted, values)."""
    c = np.asarray(centres, float)
    yb = np.asarray(ybounds, float)
    v = np.asarray(values, float)
    sel = (yb[:, 0] <= y_c + tol) & (yb[:, 1] >= y_c - tol)
    if not sel.any():
        return np.empty(0), np.empty(0)
    x = c[sel, 0]
    key = np.round(x, 9)
    ux, inv = np.unique(key, return_inverse=True)
    out = np.zeros(ux.size)
    np.add.at(out, inv, v[sel])
    return ux, out / np.bincount(inv)


def first_reversal(x, f):
    """Where f, read from the smallest x upwards (far upstream towards the pile),
    first turns from positive to negative: the zero of the linear interpolant between
    the last positive and first negative sample. None if it never does."""
    x, f = np.asarray(x, float), np.asarray(f, float)
    order = np.argsort(x)
    x, f = x[order], f[order]
    ok = np.isfinite(f)
    x, f = x[ok], f[ok]
    pos = np.flatnonzero(f > 0)
    if pos.size == 0:
        return None
    for i in range(pos[0] + 1, f.size):
        if f[i] < 0:
            f0, f1 = f[i - 1], f[i]
            return float(x[i - 1] + (x[i] - x[i - 1]) * f0 / (f0 - f1))
    return None


def separation(x, tau_x, g: Geometry) -> dict:
    """Horseshoe-vortex separation on the plane of symmetry from the streamwise bed
    shear tau_x (along the flow) upstream of the pile front: distances upstream of
    the axis and of the front, over D (None if tau_x never reverses)."""
    x, tau_x = np.asarray(x, float), np.asarray(tau_x, float)
    up = x < g.x_axis - 0.5 * g.D
    xs = first_reversal(x[up], tau_x[up])
    if xs is None:
        return {"x_m": None, "from_axis_over_D": None, "from_front_over_D": None}
    return {"x_m": xs, "from_axis_over_D": (g.x_axis - xs) / g.D,
            "from_front_over_D": (g.x_axis - 0.5 * g.D - xs) / g.D}


def dominant_frequency(t, s, pad: int = 64) -> dict:
    """Dominant frequency of a signal sampled at times t: mean removed, Hann window,
    zero padding (pad x the length, to a power of 2), the largest spectral peak at or
    above one cycle per record (f >= 1/T), refined by a parabola through the log
    magnitudes. Also the upward zero crossings (a check: f_zc = (n - 1) / time between
    the first and last). cycles = f T."""
    t, s = np.asarray(t, float), np.asarray(s, float)
    out = {"f_hz": None, "cycles": 0.0, "f_zero_crossing_hz": None, "upcrossings": 0,
           "duration_s": 0.0, "samples": int(t.size)}
    if t.size < 8:
        return out
    order = np.argsort(t)
    t, s = t[order], s[order]
    dt = float(np.median(np.diff(t)))
    T = float(t[-1] - t[0])
    out["duration_s"] = T
    if not (dt > 0 and T > 0):
        return out
    tu = t[0] + dt * np.arange(int(math.floor(T / dt + 1e-9)) + 1)
    su = np.interp(tu, t, s)
    su = su - su.mean()
    if not np.any(su):
        return out
    n = 1 << int(math.ceil(math.log2(pad * su.size)))
    mag = np.abs(np.fft.rfft(su * np.hanning(su.size), n))
    freq = np.fft.rfftfreq(n, dt)
    band = freq >= 1.0 / (tu[-1] - tu[0] + dt)
    if not band.any():
        return out
    i = int(np.flatnonzero(band)[np.argmax(mag[band])])
    f = freq[i]
    if 0 < i < mag.size - 1 and np.all(mag[i - 1:i + 2] > 0):
        a, b, c = np.log(mag[i - 1:i + 2])
        den = a - 2 * b + c
        if den < 0:
            f = freq[i] + 0.5 * (a - c) / den * (freq[1] - freq[0])
    out["f_hz"] = float(f)
    out["cycles"] = float(f * T)
    sm = s - s.mean()
    k = np.flatnonzero((sm[:-1] < 0) & (sm[1:] >= 0))
    tz = t[k] - sm[k] * (t[k + 1] - t[k]) / (sm[k + 1] - sm[k])
    out["upcrossings"] = int(tz.size)
    if tz.size >= 2:
        out["f_zero_crossing_hz"] = float((tz.size - 1) / (tz[-1] - tz[0]))
    return out


def shedding(t, cl, cd, g: Geometry, t_start: float | None = None) -> dict:
    """Strouhal number f D / V from the lift coefficient and the mean Cd, samples with
    t >= t_start (default flow.average_start_s). St is None if there are no samples or
    Cl's RMS is below MIN_CL_RMS (no shedding; the peak frequency is still given);
    with fewer than MIN_CYCLES cycles St is given with note 'too few cycles'.
    cd_change: mean Cd of the window's second half minus its first half, over the
    mean (a drift check)."""
    t0 = g.average_start_s if t_start is None else t_start
    t, cl, cd = (np.asarray(a, float) for a in (t, cl, cd))
    sel = t >= t0
    fr = dominant_frequency(t[sel], cl[sel])
    cl_rms = float(np.std(cl[sel])) if sel.any() else None
    st = fr["f_hz"] * g.D / g.V if fr["f_hz"] is not None else None
    if not sel.any():
        note = f"no force samples at t >= {t0:g} s"
    elif fr["f_hz"] is None:
        note = "no oscillation in Cl"
    elif cl_rms < MIN_CL_RMS:
        note = f"no shedding: Cl RMS {cl_rms:.2g} < {MIN_CL_RMS:g}"
        st = None
    elif fr["cycles"] < MIN_CYCLES:
        note = f"too few cycles ({fr['cycles']:.2f} < {MIN_CYCLES:g}): St unreliable"
    else:
        note = "ok"
    cd_mean = float(cd[sel].mean()) if sel.any() else None
    cd_change = None
    if sel.sum() >= 4:
        ts = t[sel]
        half = ts < 0.5 * (ts[0] + ts[-1])
        cd_change = float((cd[sel][~half].mean() - cd[sel][half].mean()) / cd_mean)
    return {"strouhal": st, "cycles": fr["cycles"], "note": note,
            "f_hz": fr["f_hz"], "f_zero_crossing_hz": fr["f_zero_crossing_hz"],
            "upcrossings": fr["upcrossings"], "t_start_s": t0,
            "window_s": fr["duration_s"], "samples": int(sel.sum()),
            "cd_mean": cd_mean, "cd_change": cd_change, "cl_rms": cl_rms}


# ==== files =========================================================================
def read_force_coeffs(fun_dir) -> dict:
    """Columns of a forceCoeffs function object (v1912: <fun_dir>/<start>/coefficient.dat,
    older: forceCoeffs.dat), by the names of the '# Time ...' header line. Restarts
    (several start directories) are joined; a later file replaces the overlap."""
    fun_dir = Path(fun_dir)
    starts = []
    for d in fun_dir.iterdir() if fun_dir.is_dir() else ():
        try:
            t0 = float(d.name)
        except ValueError:
            continue
        for name in ("coefficient.dat", "forceCoeffs.dat"):
            if (d / name).is_file():
                starts.append((t0, d / name))
                break
    if not starts:
        raise FileNotFoundError(f"no coefficient.dat under {fun_dir}/<time>/")
    cols, blocks = None, []
    for _, path in sorted(starts):
        names, rows = None, []
        for line in path.read_text().splitlines():
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                parts = s[1:].split()
                if parts and parts[0] == "Time":
                    names = parts
                continue
            rows.append([float(v) for v in s.split()])
        if names is None:
            raise ValueError(f"{path}: no '# Time ...' header line")
        if cols is not None and names != cols:
            raise ValueError(f"{path}: columns {names} differ from the earlier file's {cols}")
        cols = names
        a = np.array(rows, float).reshape(-1, len(names))
        if blocks and a.size:
            blocks[-1] = blocks[-1][blocks[-1][:, 0] < a[0, 0]]
        blocks.append(a)
    data = np.concatenate(blocks)
    return {name: data[:, k] for k, name in enumerate(cols)}


def _fmt(v) -> str:
    return f"{v:.7g}" if isinstance(v, (float, np.floating)) else str(v)


def write_table(path, cols: list, columns: list) -> None:
    rows = [",".join(cols)] + [",".join(_fmt(v) for v in row) for row in zip(*columns)]
    write_text(path, "\n".join(rows) + "\n")


# ==== reading the OpenFOAM case (pyvista) ===========================================
@dataclass
class FoamState:
    time_s: float
    cells: int
    fields_used: str          # 'mean' | 'instantaneous'
    u_name: str
    tau_name: str
    layout: str               # 'reconstructed' | 'decomposed'
    mesh: object              # pyvista UnstructuredGrid, the internal mesh
    bed: object               # pyvista PolyData, patch 'bed'


def _times(base: Path) -> list:
    out = []
    for p in base.iterdir() if base.is_dir() else ():
        try:
            t = float(p.name)
        except ValueError:
            continue
        if p.is_dir() and t > 0:
            out.append(t)
    return sorted(out)


def latest_reader(fluid_dir, layout: str | None = None, patches=()):
    """A pyvista OpenFOAM reader of the fluid case at its latest write time, with the
    internal mesh and `patches` enabled: reconstructed time directories if they reach
    the latest time, else the processor* ones (layout forces one). A ``fluid.foam``
    marker is created if missing."""
    import pyvista as pv
    fluid_dir = Path(fluid_dir)
    t_rec = _times(fluid_dir)
    procs = sorted(fluid_dir.glob("processor[0-9]*"))
    t_dec = _times(procs[0]) if procs else []
    if not t_rec and not t_dec:
        raise FileNotFoundError(f"{fluid_dir}: no write time after 0 (reconstructed or "
                                f"processor*)")
    decomposed = bool(t_dec) and (not t_rec or t_dec[-1] > t_rec[-1])
    if layout is not None:
        if layout not in ("reconstructed", "decomposed"):
            raise ValueError(f"layout = {layout!r}: 'reconstructed' or 'decomposed'")
        decomposed = layout == "decomposed"
        if not (t_dec if decomposed else t_rec):
            raise FileNotFoundError(f"{fluid_dir}: no {layout} write time after 0")
    foam = fluid_dir / "fluid.foam"
    if not foam.exists():
        foam.touch()
    reader = pv.POpenFOAMReader(str(foam))
    reader.case_type = "decomposed" if decomposed else "reconstructed"
    reader.disable_all_patch_arrays()
    reader.enable_patch_array("internalMesh")
    for patch in patches:
        reader.enable_patch_array(patch)
    t = (t_dec if decomposed else t_rec)[-1]
    reader.set_active_time_value(min(reader.time_values, key=lambda v: abs(v - t)))
    return reader


def read_state(fluid_dir, layout: str | None = None) -> FoamState:
    """Internal mesh and bed patch at the latest write time of the fluid case.

    Reconstructed time directories are read if they reach the latest time; otherwise
    the processor* directories (pyvista's POpenFOAMReader, case_type 'decomposed',
    serially: all processors appended); layout = 'reconstructed' | 'decomposed' forces
    one. A ``fluid.foam`` marker is created if missing
    (what ParaView opens; postproc/export.py writes the same)."""
    fluid_dir = Path(fluid_dir)
    reader = latest_reader(fluid_dir, layout, patches=("patch/bed",))
    data = reader.read()
    mesh = data["internalMesh"]
    bed = data["boundary"]["bed"]
    have = set(mesh.cell_data.keys()) & set(bed.cell_data.keys())
    mean = {"UMean", "wallShearStressMean"} <= have
    u_name, tau_name = ("UMean", "wallShearStressMean") if mean else ("U", "wallShearStress")
    for name in (u_name, tau_name):
        if name not in have:
            raise KeyError(f"{fluid_dir} at t = {reader.active_time_value:g} s has no field "
                           f"{name!r} (fields: {sorted(have)})")
    return FoamState(time_s=float(reader.active_time_value), cells=int(mesh.n_cells),
                     fields_used="mean" if mean else "instantaneous", u_name=u_name,
                     tau_name=tau_name, layout=reader.case_type, mesh=mesh, bed=bed)


def sample_points(mesh, points, name: str) -> np.ndarray:
    """The field `name` interpolated at points (n, 3) from the reader's point data
    (cell-to-point); NaN where a point is outside the mesh."""
    import pyvista as pv
    probe = pv.PolyData(np.asarray(points, float)).sample(mesh, pass_cell_data=False)
    vals = np.array(probe.point_data[name], float)
    valid = np.asarray(probe.point_data["vtkValidPointMask"]).astype(bool)
    vals[~valid] = np.nan
    return vals


def bed_faces(bed, name: str) -> dict:
    """Bed faces: centres (n, 3), areas (n,), y-extent (n, 2), polygons (list of
    (k, 2) x-y arrays) and the face field `name`."""
    pts = np.asarray(bed.points, float)
    faces = np.asarray(bed.faces)
    polys, i = [], 0
    while i < faces.size:
        k = int(faces[i])
        polys.append(pts[faces[i + 1:i + 1 + k]])
        i += k + 1
    sizes = bed.compute_cell_sizes(length=False, area=True, volume=False)
    return {"centres": np.asarray(bed.cell_centers().points, float),
            "areas": np.asarray(sizes.cell_data["Area"], float),
            "ybounds": np.array([[p[:, 1].min(), p[:, 1].max()] for p in polys]),
            "polygons": [p[:, :2] for p in polys],
            "field": np.asarray(bed.cell_data[name], float)}


# ==== figures =======================================================================
def _gapped(x, y, gap: float):
    """x, y with a NaN between samples farther apart than gap (no line across the pile)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    cut = np.flatnonzero(np.abs(np.diff(x)) > gap) + 1
    return np.insert(x, cut, np.nan), np.insert(y, cut, np.nan)


def figure_profiles(lines: dict, g: Geometry, path, title: str = "") -> None:
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7))
    for name, ln in lines.items():
        if name.startswith("symmetry"):
            a1.plot(*_gapped(ln["x_over_D"], ln["Ux_over_V"], 0.5),
                    label=f"z = {ln['z_m']:g} m")
        else:
            a2.plot(ln["y_over_D"], ln["Ux_over_V"],
                    label=f"z = {ln['z_m']:g} m, {'+y' if '+' in name else '-y'} side")
    for a in (a1, a2):
        a.axvspan(-0.5, 0.5, color="0.85")
        a.axhline(0.0, color="k", lw=0.5)
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    a1.set(xlabel="x / D (from the pile axis)", ylabel="U_x / V",
           title="plane of symmetry y = W/2")
    a2.set(xlabel="y / D (from the pile axis)", ylabel="U_x / V",
           title="beside the pile, x = pile axis")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_bed_shear(faces: dict, amp, g: Geometry, amax: dict, sep: dict, cl_x, cl_amp,
                     path, title: str = "") -> None:
    plt = pyplot()
    from matplotlib.collections import PolyCollection
    (xa, xb), (ya, yb) = MAP_WINDOW
    c = faces["centres"]
    xd, yd = (c[:, 0] - g.x_axis) / g.D, (c[:, 1] - g.y_axis) / g.D
    pad = 0.5
    sel = (xd > xa - pad) & (xd < xb + pad) & (yd > ya - pad) & (yd < yb + pad)
    polys = [(p - [g.x_axis, g.y_axis]) / g.D for p, s in zip(faces["polygons"], sel) if s]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 9), gridspec_kw={"height_ratios": [3, 1.3]})
    pc = PolyCollection(polys, array=np.asarray(amp)[sel], cmap="viridis", edgecolors="face",
                        linewidths=0.3)
    pc.set_clim(0.0, max(1.0, float(np.nanmax(np.asarray(amp)[sel]))))
    a1.add_collection(pc)
    fig.colorbar(pc, ax=a1, label="tau / tau_inf")
    ph = np.linspace(0, 2 * np.pi, 200)
    a1.fill(0.5 * np.cos(ph), 0.5 * np.sin(ph), color="w", ec="k")
    a1.plot(amax["x_over_D"], amax["y_over_D"], "rx", ms=9,
            label=f"max {amax['max']:.2f} (theta {amax['theta_deg']:.0f} deg)")
    if sep["from_axis_over_D"] is not None:
        a1.plot(-sep["from_axis_over_D"], 0.0, "w^", ms=8,
                label=f"separation {sep['from_axis_over_D']:.2f} D upstream of axis")
    a1.set(xlim=(xa, xb), ylim=(ya, yb), aspect="equal", xlabel="x / D", ylabel="y / D",
           title="bed shear stress amplification")
    a1.legend(fontsize=8, loc="upper right")
    a2.plot(*_gapped((np.asarray(cl_x) - g.x_axis) / g.D, cl_amp, 0.5), ".-", ms=3)
    a2.axhline(0.0, color="k", lw=0.5)
    a2.axvspan(-0.5, 0.5, color="0.85")
    if sep["from_axis_over_D"] is not None:
        a2.axvline(-sep["from_axis_over_D"], color="r", lw=0.8)
    a2.set(xlim=(xa, xb), xlabel="x / D (plane of symmetry)", ylabel="tau_x / tau_inf")
    a2.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ==== the whole analysis ============================================================
def analyse(run_dir, out_dir=None) -> dict:
    """All outputs of one pile-channel run into out_dir (default run_dir/pile_flow);
    returns the metrics written to metrics.json:

    tau_amplification_max, tau_max_x_over_D, tau_max_y_over_D, tau_max_theta_deg
        (also tau_max_r_over_D): largest tau/tau_inf on bed faces in MAP_WINDOW
    tau_inf_m2_s2, tau_inf_loglaw_m2_s2: strip mean |tau|, and u*^2 of the inflow
    separation_x_over_D_from_axis / _from_front: where tau_x on the plane of symmetry
        first reverses upstream of the pile, distance upstream over D (None: no reversal)
    reversal_z5cm_x_over_D: where U_x(z = 5 cm) on the plane of symmetry first turns
        negative upstream, distance upstream of the axis over D (None: it does not)
    strouhal, shedding_cycles, cd_mean (and strouhal_note, f_hz, ...)
    cells, fields_used ('mean' | 'instantaneous'), time_s
    """
    from scour.foam.inflow_profile import LogLawInflow
    run_dir = Path(run_dir)
    out_dir = Path(out_dir) if out_dir is not None else run_dir / "pile_flow"
    out_dir.mkdir(parents=True, exist_ok=True)
    case = case_mod.load(run_dir / "case.json")
    g = Geometry.from_case(case)
    st = read_state(run_dir / "fluid")
    label = (f"{case.name}: t = {st.time_s:g} s, "
             f"{'time-averaged' if st.fields_used == 'mean' else 'instantaneous'} fields "
             f"({st.u_name}, {st.tau_name})")

    # ---- velocity profiles (Figure 6) ----
    lines, cols = {}, [[] for _ in range(6)]
    for name, pts in profile_lines(g).items():
        ux = sample_points(st.mesh, pts, st.u_name)[:, 0]
        ok = np.isfinite(ux)
        xd, yd = (pts[ok, 0] - g.x_axis) / g.D, (pts[ok, 1] - g.y_axis) / g.D
        ln = {"x_over_D": xd, "y_over_D": yd, "z_m": float(pts[0, 2]), "Ux": ux[ok],
              "Ux_over_V": ux[ok] / g.V}
        lines[name] = ln
        for k, v in enumerate(([name] * int(ok.sum()), xd, yd, pts[ok, 2], ux[ok], ux[ok] / g.V)):
            cols[k].extend(v)
    write_table(out_dir / "profiles.csv",
                ["line", "x_over_D", "y_over_D", "z_m", "Ux_m_s", "Ux_over_V"], cols)
    figure_profiles(lines, g, out_dir / "profiles.png", label)
    sym5 = lines[f"symmetry_z{100 * PROFILE_HEIGHTS_M[0]:g}cm"]
    up = sym5["x_over_D"] < -0.5
    rev = first_reversal(sym5["x_over_D"][up], sym5["Ux"][up])

    # ---- bed shear ----
    bf = bed_faces(st.bed, st.tau_name)
    tau = tau_from_wall_shear(bf["field"])
    tau_mag = np.hypot(tau[:, 0], tau[:, 1])
    ti = tau_inf(bf["centres"], bf["areas"], tau_mag, g)
    amp = tau_mag / ti["tau_inf"]
    amax = amplification_max(bf["centres"], amp, g)
    r_d, th = polar(bf["centres"][:, 0], bf["centres"][:, 1], g)
    write_table(out_dir / "bed_shear.csv",
                ["x_over_D", "y_over_D", "r_over_D", "theta_deg", "tau_over_tau_inf"],
                [(bf["centres"][:, 0] - g.x_axis) / g.D, (bf["centres"][:, 1] - g.y_axis) / g.D,
                 r_d, th, amp])
    cl_x, cl_tx = centreline(bf["centres"], bf["ybounds"], tau[:, 0], g.y_axis,
                             tol=1e-9 * g.W)
    sep = separation(cl_x, cl_tx, g)
    figure_bed_shear(bf, amp, g, amax, sep, cl_x, cl_tx / ti["tau_inf"],
                     out_dir / "bed_shear.png", label)
    loglaw = LogLawInflow(V_m_s=g.V, H_m=g.H, nu_m2_s=g.nu)

    # ---- shedding ----
    try:
        fc = read_force_coeffs(run_dir / "fluid" / "postProcessing" / "pileForces")
        sh = shedding(fc["Time"], fc["Cl"], fc["Cd"], g)
    except FileNotFoundError as e:
        sh = {"strouhal": None, "cycles": 0.0, "note": str(e), "cd_mean": None}

    m = {
        "tau_amplification_max": amax["max"],
        "tau_max_x_over_D": amax["x_over_D"],
        "tau_max_y_over_D": amax["y_over_D"],
        "tau_max_theta_deg": amax["theta_deg"],
        "tau_max_r_over_D": amax["r_over_D"],
        "tau_inf_m2_s2": ti["tau_inf"],
        "tau_inf_loglaw_m2_s2": loglaw.u_star ** 2,
        "tau_inf_strip_x_over_D": [ti["x0_over_D"], ti["x1_over_D"]],
        "tau_inf_strip_change": ti["change"],
        "separation_x_over_D_from_axis": sep["from_axis_over_D"],
        "separation_x_over_D_from_front": sep["from_front_over_D"],
        "reversal_z5cm_x_over_D": None if rev is None else -rev,
        "strouhal": sh["strouhal"],
        "shedding_cycles": sh["cycles"],
        "strouhal_note": sh["note"],
        "shedding_f_hz": sh.get("f_hz"),
        "shedding_f_zero_crossing_hz": sh.get("f_zero_crossing_hz"),
        "force_window_s": [sh.get("t_start_s"), sh.get("window_s")],
        "cd_mean": sh["cd_mean"],
        "cd_change": sh.get("cd_change"),
        "cl_rms": sh.get("cl_rms"),
        "cells": st.cells,
        "fields_used": st.fields_used,
        "time_s": st.time_s,
        "case_layout": st.layout,
        "definitions": {
            "x_over_D, y_over_D": "from the pile axis (x = pile.x_m, y = W/2)",
            "theta_deg": "around the pile axis, 0 = upstream stagnation line, +90 = +y side",
            "tau": "-wallShearStress (fluid on bed), |tau| of its x-y part, kinematic m2/s2",
            "tau_inf": "area-weighted mean |tau| over the full-width strip "
                       "tau_inf_strip_x_over_D (change: downstream half minus upstream half "
                       "over the mean)",
            "tau_max": f"over bed faces with x/D in {list(MAP_WINDOW[0])}, "
                       f"y/D in {list(MAP_WINDOW[1])}",
            "separation_*": "first reversal of tau_x on y = W/2 upstream of the pile, "
                            "distance upstream of the axis / of the front, over D",
            "reversal_z5cm_x_over_D": "first U_x < 0 at z = 5 cm on y = W/2 upstream, "
                                      "distance upstream of the axis over D",
            "strouhal": "f D / V, f the Hann/zero-padded FFT peak of Cl over force_window_s "
                        "(start, length); None if Cl RMS < %g (no shedding)" % MIN_CL_RMS,
            "cd_change": "mean Cd of the window's second half minus its first half, over "
                         "the mean",
        },
    }
    write_json(out_dir / "metrics.json", m)
    return m


if __name__ == "__main__":  # python3 -m postproc.pile_flow RUN_DIR [OUT_DIR]
    import json
    import sys
    print(json.dumps(analyse(*sys.argv[1:3]), indent=2))
