# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Developed turbulent open-channel inflow over a smooth bed: U(z), k(z), omega(z).

Velocity: the smooth-wall law of the wall, in two layers that meet continuously,

    u+ = z+                      for z+ < yPlusLam   (viscous sublayer)
    u+ = ln(E z+) / kappa        for z+ >= yPlusLam  (log layer)

with u+ = u/u*, z+ = z u*/nu, and yPlusLam the root of yPlusLam = ln(E yPlusLam)/kappa
(11.53). The log layer is carried up to the lid: in a uniform open-channel flow the
boundary layer fills the depth and the log law describes it to within a few per cent
of V (the wake is small), and the lid is rigid (slip) here. u* is found so that the
exact depth average (1/H) int_0^H u dz equals the given mean velocity V.

Why the log law and these constants: the bed is hydraulically smooth (Roulund et al.
2005, rigid-bed test), so the roughness length is viscous, z0 = nu/(E u*), and the
log law is u = (u*/kappa) ln(z/z0). With kappa = 0.41 and E = 9.8 -- the constants
of OpenFOAM v1912's wall functions (nutkWallFunction, omegaWallFunction,
nutUSpaldingWallFunction) -- the inflow is the profile those wall functions hold at
the bed, so the inlet does not start with a shear-stress jump. (The classical
Nikuradse value is z0 = nu/(9 u*), i.e. E = 9 with kappa = 0.40; pass E=9 if a
solver uses it: u* changes by under 1 %.) A 1/7 power law was not chosen: it has no
wall-function-consistent near-bed shear and its u* is only an empirical fit.
The linear sublayer keeps u(z) > 0 at every z > 0 (the bare log law turns negative
below z0) and makes the depth integral exact.

Turbulence (k-omega SST inflow), the local-equilibrium expressions of a uniform
channel flow whose shear stress falls linearly from u*^2 at the bed to 0 at the lid:

    k(z)     = u*^2 / sqrt(Cmu) * max(1 - z/H, k_floor_fraction)
    omega(z) = sqrt(omega_vis^2 + omega_log^2),
               omega_log = u* / (sqrt(Cmu) kappa z),   omega_vis = 6 nu / (beta1 z^2)

* k: equilibrium of production and dissipation gives -u'w' = sqrt(Cmu) k, hence k
  with the stress u*^2 (1 - z/H). It vanishes at the lid, which the SST model does
  not like (nut = 0 at the inlet's top), so it is floored at ``k_floor_fraction`` of
  the bed value: 0.2 gives 0.67 u*^2 at the lid, close to the measured surface value
  of open-channel flow (Nezu & Nakagawa 1993: k/u*^2 = 4.78 exp(-2 z/H) = 0.65 there).
* omega: omega_log does not carry the (1 - z/H) of k on purpose: nut = k/omega_log
  is then kappa u* z (1 - z/H), the parabolic eddy viscosity that together with the
  log law gives exactly the linear shear stress u*^2 (1 - z/H). (omega =
  sqrt(k)/(Cmu^0.25 kappa z) with the same k would give kappa u* z sqrt(1 - z/H)
  instead.) omega_log with the bed's k is what omegaWallFunction imposes at the first
  cell, and the viscous part is blended in exactly as v1912's omegaWallFunction does
  by default (blended true, beta1 = 0.075), so the inlet's first face and the bed's
  first cell agree. omega_vis/omega_log = 6 sqrt(Cmu) kappa/(beta1 z+) = 9.8/z+: it
  adds 5 % to omega at z+ = 30, 0.3 % at z+ = 130.

Values on the inlet faces: read the faces' points from constant/polyMesh (written
by blockMesh; :func:`read_patch_faces`), give each face the exact mean of u(z) over
its z-extent (so the inflow flux is V W H to round-off, whatever the grading), and k
and omega at the face centre; :func:`write_inlet_values` writes them as
``value nonuniform List<...>`` entries to include into 0/U, 0/k, 0/omega, 0/nut.
"""
from __future__ import annotations

import gzip
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

KAPPA = 0.41      # OpenFOAM v1912 wall functions
E_SMOOTH = 9.8    # OpenFOAM v1912 wall functions
CMU = 0.09
BETA1 = 0.075     # k-omega SST inner-layer beta


def y_plus_lam(kappa: float = KAPPA, E: float = E_SMOOTH) -> float:
    """z+ where the sublayer u+ = z+ meets the log law u+ = ln(E z+)/kappa (11.53)."""
    y = 11.0
    for _ in range(200):
        y_new = math.log(max(E * y, 1.0)) / kappa
        if abs(y_new - y) < 1e-14 * y:
            break
        y = y_new
    return y_new


@dataclass(frozen=True)
class LogLawInflow:
    """Smooth-bed channel inflow with depth-mean velocity V over depth H (SI units).

    ``u_star`` (m/s) is solved on construction; ``u``, ``k``, ``omega``, ``nut``
    take z in m (array-like) and return numpy arrays.
    """
    V_m_s: float
    H_m: float
    nu_m2_s: float = 1.0e-6
    kappa: float = KAPPA
    E: float = E_SMOOTH
    Cmu: float = CMU
    k_floor_fraction: float = 0.2
    u_star: float = field(init=False)

    def __post_init__(self):
        for name, lo, hi in (("V_m_s", 0.0, 100.0), ("H_m", 0.0, 1.0e4),
                             ("nu_m2_s", 0.0, 1.0), ("kappa", 0.0, 1.0), ("E", 1.0, 100.0),
                             ("Cmu", 0.0, 1.0), ("k_floor_fraction", 0.0, 1.0)):
            v = getattr(self, name)
            if (isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                    or not lo < v <= hi) and not (name == "k_floor_fraction" and v == 0.0):
                raise ValueError(f"LogLawInflow.{name} = {v!r} is outside the allowed range "
                                 f"({lo!r}, {hi!r}]")
        object.__setattr__(self, "u_star", self._solve_u_star())
        H_plus = self.u_star * self.H_m / self.nu_m2_s
        if H_plus < 3.0 * self.y_plus_lam:
            raise ValueError(
                f"LogLawInflow: V_m_s = {self.V_m_s!r} m/s over H_m = {self.H_m!r} m with "
                f"nu = {self.nu_m2_s!r} m^2/s gives H+ = u* H/nu = {H_plus:.3g}, below "
                f"{3 * self.y_plus_lam:.3g}: no log layer (not a turbulent channel flow); "
                f"allowed: H+ >= 3 yPlusLam")

    # ---- velocity ----------------------------------------------------------------
    @property
    def y_plus_lam(self) -> float:
        return y_plus_lam(self.kappa, self.E)

    @property
    def z0_m(self) -> float:
        """Roughness length of the log law, nu / (E u*)."""
        return self.nu_m2_s / (self.E * self.u_star)

    def _integral(self, z, us):
        """int_0^z u dz' for friction velocity us (z >= 0, numpy)."""
        z = np.asarray(z, dtype=float)
        nu, kap = self.nu_m2_s, self.kappa
        zl = self.y_plus_lam * nu / us
        lin = us * us * np.minimum(z, zl) ** 2 / (2.0 * nu)
        zz = np.maximum(z, zl)

        def prim(s):
            return s * (np.log(self.E * us * s / nu) - 1.0)
        return lin + (us / kap) * (prim(zz) - prim(zl))

    def _solve_u_star(self) -> float:
        H, V = self.H_m, self.V_m_s

        def mean(us):
            return float(self._integral(H, us)) / H

        lo, hi = 1e-12, V
        while mean(hi) < V:
            hi *= 2.0
        for _ in range(300):            # bisection in log space: the mean grows with u*
            mid = math.sqrt(lo * hi)
            if mean(mid) < V:
                lo = mid
            else:
                hi = mid
            if hi - lo <= 1e-15 * hi:
                break
        return 0.5 * (lo + hi)

    def u(self, z) -> np.ndarray:
        """Streamwise velocity (m/s) at heights z (m), > 0 for z > 0."""
        z = np.asarray(z, dtype=float)
        us, nu = self.u_star, self.nu_m2_s
        zp = np.maximum(z, 0.0) * us / nu
        with np.errstate(divide="ignore"):
            log = np.log(np.maximum(self.E * zp, 1e-300)) / self.kappa
        return us * np.where(zp < self.y_plus_lam, zp, log)

    def mean_u(self, z_lo, z_hi) -> np.ndarray:
        """Exact mean of u over [z_lo, z_hi] (m/s): face averages of the inflow."""
        z_lo = np.clip(np.asarray(z_lo, dtype=float), 0.0, None)
        z_hi = np.clip(np.asarray(z_hi, dtype=float), 0.0, None)
        dz = z_hi - z_lo
        if np.any(dz <= 0):
            raise ValueError("mean_u: every z_hi must exceed its z_lo")
        return (self._integral(z_hi, self.u_star) - self._integral(z_lo, self.u_star)) / dz

    def depth_mean_u(self) -> float:
        """(1/H) int_0^H u dz (= V_m_s to round-off)."""
        return float(self._integral(self.H_m, self.u_star)) / self.H_m

    # ---- turbulence --------------------------------------------------------------------
    def k(self, z) -> np.ndarray:
        """Turbulent kinetic energy (m^2/s^2)."""
        z = np.asarray(z, dtype=float)
        k_bed = self.u_star ** 2 / math.sqrt(self.Cmu)
        return k_bed * np.maximum(1.0 - z / self.H_m, self.k_floor_fraction)

    def omega(self, z) -> np.ndarray:
        """Specific dissipation rate (1/s), for z > 0."""
        z = np.asarray(z, dtype=float)
        if np.any(z <= 0):
            raise ValueError("omega: z must be > 0 (it is infinite on the bed)")
        w_log = self.u_star / (math.sqrt(self.Cmu) * self.kappa * z)
        w_vis = 6.0 * self.nu_m2_s / (BETA1 * z * z)
        return np.sqrt(w_log ** 2 + w_vis ** 2)

    def nut(self, z) -> np.ndarray:
        """Eddy viscosity k/omega (m^2/s)."""
        return self.k(z) / self.omega(z)


# ---- constant/polyMesh (ascii) ------------------------------------------------------
def _read_foam_file(path: Path):
    """(header class, text after the header without comments) of an ascii file."""
    gz = Path(str(path) + ".gz")
    if not path.exists() and gz.exists():
        with gzip.open(gz, "rt") as fh:
            text = fh.read()
    else:
        text = path.read_text()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    head = re.search(r"FoamFile\s*\{(.*?)\}", text, re.S)
    if not head:
        return "", text
    if re.search(r"\bformat\s+binary\s*;", head.group(1)):
        raise ValueError(f"{path} is binary: mesh with writeFormat ascii (or run "
                         f"foamFormatConvert) before reading inlet faces")
    cls = re.search(r"\bclass\s+(\w+)\s*;", head.group(1))
    return (cls.group(1) if cls else ""), text[head.end():]


def _ints(text: str) -> np.ndarray:
    return np.array(text.replace("(", " ").replace(")", " ").split(), dtype=np.int64)


def read_boundary(mesh_dir) -> dict:
    """{patch name: (type, startFace, nFaces)} from polyMesh/boundary."""
    _, text = _read_foam_file(Path(mesh_dir) / "boundary")
    out = {}
    for name, body in re.findall(r"([A-Za-z_][\w.:-]*)\s*\{([^{}]*)\}", text):
        kind = re.search(r"\btype\s+(\w+)\s*;", body).group(1)
        start = int(re.search(r"\bstartFace\s+(\d+)\s*;", body).group(1))
        n = int(re.search(r"\bnFaces\s+(\d+)\s*;", body).group(1))
        out[name] = (kind, start, n)
    return out


def _read_faces(mesh_dir: Path, start: int, n: int) -> list:
    cls, text = _read_foam_file(mesh_dir / "faces")
    tok = _ints(text)
    if cls == "faceCompactList":                      # offsets list, then labels list
        n_off = int(tok[0])
        offsets = tok[1:1 + n_off]
        labels = tok[2 + n_off:]
        return [labels[offsets[f]:offsets[f + 1]] for f in range(start, start + n)]
    n_faces = int(tok[0])
    body = tok[1:]
    if body.size == 5 * n_faces and np.all(body[0::5] == 4):     # all quads (blockMesh)
        quads = body.reshape(n_faces, 5)[:, 1:]
        return list(quads[start:start + n])
    faces, i = [], 0
    for f in range(start + n):
        m = int(body[i])
        if f >= start:
            faces.append(body[i + 1:i + 1 + m])
        i += 1 + m
    return faces


def read_points(mesh_dir) -> np.ndarray:
    _, text = _read_foam_file(Path(mesh_dir) / "points")
    vals = np.array(text.replace("(", " ").replace(")", " ").split(), dtype=float)
    n = int(vals[0])
    return vals[1:1 + 3 * n].reshape(n, 3)


def read_patch_faces(case_dir, patch: str = "inlet") -> dict:
    """The faces of one patch, in the mesh's order (the order a nonuniform list on that
    patch must follow): ``centres`` (N, 3), ``areas`` (N,), ``z_min``/``z_max`` (N,).
    Reads <case_dir>/constant/polyMesh in ascii (what scour writes)."""
    mesh_dir = Path(case_dir) / "constant" / "polyMesh"
    bnd = read_boundary(mesh_dir)
    if patch not in bnd:
        raise ValueError(f"patch {patch!r} not in {mesh_dir / 'boundary'}: {sorted(bnd)}")
    _, start, n = bnd[patch]
    pts = read_points(mesh_dir)
    centres, areas, zmin, zmax = [], [], [], []
    for f in _read_faces(mesh_dir, start, n):
        p = pts[f]
        c = p.mean(axis=0)
        # area vector of a (possibly non-planar) polygon: fan of triangles about c
        a = 0.5 * np.cross(p - c, np.roll(p, -1, axis=0) - c).sum(axis=0)
        centres.append(c)
        areas.append(np.linalg.norm(a))
        zmin.append(p[:, 2].min())
        zmax.append(p[:, 2].max())
    return {"centres": np.array(centres).reshape(-1, 3), "areas": np.array(areas),
            "z_min": np.array(zmin), "z_max": np.array(zmax)}


# ---- OpenFOAM lists -------------------------------------------------------------------
def nonuniform_list(values) -> str:
    """'nonuniform List<scalar|vector> N ( ... )' with full precision: a ``value``
    entry of a patch field (N scalars, or an (N, 3) array of vectors)."""
    a = np.asarray(values, dtype=float)
    if a.ndim == 1:
        body = "\n".join(repr(float(v)) for v in a)
        kind = "scalar"
    elif a.ndim == 2 and a.shape[1] == 3:
        body = "\n".join(f"({float(x)!r} {float(y)!r} {float(z)!r})" for x, y, z in a)
        kind = "vector"
    else:
        raise ValueError(f"nonuniform_list: need N values or (N, 3) vectors, got shape {a.shape}")
    return f"nonuniform List<{kind}>\n{len(a)}\n(\n{body}\n)\n"


def inlet_values(profile: LogLawInflow, faces: dict) -> dict:
    """Per-face inflow values: U (N, 3) = (face mean of u, 0, 0); k, omega, nut at
    the face centres."""
    z = faces["centres"][:, 2]
    u = profile.mean_u(faces["z_min"], faces["z_max"])
    U = np.zeros((len(z), 3))
    U[:, 0] = u
    return {"U": U, "k": profile.k(z), "omega": profile.omega(z), "nut": profile.nut(z)}


def inlet_values_above(profile: LogLawInflow, faces: dict, z_bed: float = 0.0) -> dict:
    """inlet_values for a current over a bed whose surface is at z_bed: the profile's
    z is height above the bed; a face's U is the mean over its part above the bed
    (0 for faces inside the bed), so the inflow flux is V W (H - z_bed)."""
    if z_bed <= 0:
        return inlet_values(profile, faces)
    lo = np.clip(faces["z_min"] - z_bed, 0.0, None)
    hi = np.clip(faces["z_max"] - z_bed, 0.0, None)
    wet = hi > lo
    u = np.zeros(len(lo))
    u[wet] = profile.mean_u(lo[wet], hi[wet]) * (hi[wet] - lo[wet]) / (
        faces["z_max"][wet] - faces["z_min"][wet])
    zc = np.maximum(faces["centres"][:, 2] - z_bed, 0.5 * (hi - lo) + 1e-6)
    U = np.zeros((len(lo), 3))
    U[:, 0] = u
    k = profile.k(zc)
    omega = profile.omega(zc)
    return {"U": U, "k": k, "omega": omega, "nut": k / omega}


def write_inlet_values(case_dir, profile: LogLawInflow, patch: str = "inlet",
                       time_dir: str = "0") -> dict:
    """Write <case_dir>/<time_dir>/include/<patch>{U,k,omega,nut}, each holding one
    ``value nonuniform List<...> ...;`` entry in the patch's face order. Use it in the
    field files as::

        inlet { type fixedValue; #include "include/inletU" }

    (a relative #include is looked up next to the field file). Needs the mesh
    (blockMesh first). Returns {field: path}."""
    from PyFoam.Basics.DataStructures import DictProxy
    from PyFoam.Basics.FoamFileGenerator import FoamFileGenerator

    from scour.core.atomic import write_text

    vals = inlet_values(profile, read_patch_faces(case_dir, patch))
    out_dir = Path(case_dir) / time_dir / "include"
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {}
    for name, v in vals.items():
        d = DictProxy()
        d["value"] = nonuniform_list(v)
        path = out_dir / f"{patch}{name}"
        write_text(path, f"// {patch} values of {name} written by scour.foam.inflow_profile: "
                         f"log law, V = {profile.V_m_s!r} m/s, H = {profile.H_m!r} m, "
                         f"u* = {profile.u_star!r} m/s\n" + str(FoamFileGenerator(d)))
        paths[name] = path
    return paths
