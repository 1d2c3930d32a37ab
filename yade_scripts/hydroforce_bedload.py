# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A bedload baseline: YADE's own 1-D volume-averaged model (HydroForceEngine) on our bed.

DEM only (no OpenFOAM, no MPI). HydroForceEngine (Maurin et al. 2015 Phys. Fluids
27:113302; 2016 JFM 804:490) applies drag and buoyancy to the grains from a 1-D fluid
profile u_x(z), averages the grains into 1-D profiles (solid fraction, velocity, drag)
and solves the 1-D volume-averaged fluid momentum balance with a mixing-length closure
(two-way coupled). Run on the same periodic bed as our 3-D coupled model
(scene.kind periodic_bed, cases/bedload-coarse) at a given Shields number, it gives the
dimensionless bedload rate q*.

    HFE_CONFIG=cfg.json PYTHONPATH=/path/to/build/yadeimport:. \\
        /usr/bin/python3 -u yade_scripts/hydroforce_bedload.py

Config (JSON, flat), required:
    bed_csv            the deposited bed (header x_m,y_m,z_m,r_m), e.g. runs/beds/bed-<key>.csv
    cell_m             [Lx, Ly], the periodic cell along and across the flow (m)
    bed_top_m          nominal bed top T (m)
    fixed_base_m       grains whose centre is below are fixed (the rough base) (m)
    water_top_m        free surface H (m), shear-free; the fluid column is [0, H]
    d50_m              median grain diameter (m)
    grain_rho_kg_m3, contact_time_s, restitution (normal and tangential), friction
                       (coefficient; frictionAngle = atan) of the ViscElMat grains
    fluid_rho_kg_m3, fluid_mu_Pa_s
    gravity_m_s2       [0, 0, -g]: the grains' gravity (the bed is level)
    shields            theta = g_b (H - T) / ((s - 1) g d50): sets the fluid's body force g_b
    end_time_s         simulated time after the release (s)
    fluctuations       true: HydroForceEngine's discrete random walk of turbulent velocity
                       fluctuations (turbulentFluctuation, Maurin et al. 2015), renewed
                       every eddy turnover time; false: the mean profile only
    out_dir            where transport.csv, fluid_profile.csv, summary.json go
optional (default):
    dt_dem_s (5e-4: the 3-D model's 2 ms exchange / 4 DEM steps), fluid_period_s (2e-3:
    averageProfile + fluidResolution every 2 ms, the 3-D exchange), dt_fluid_s (1e-4;
    Maurin's scripts take 1e-5: at Shields 0.3 over 10 fluid periods from the same state
    the profiles differ by 1e-4 m/s of 0.59, 3 % of their change, for a third of the
    wall time), dz_over_d50 (1/30: Maurin's d/33), phi_max (null: the bed's own packing,
    the mean solid fraction of the still bed from 2 d50 above the fixed base to 2 d50
    under the top; the Li & Sawamoto mixing length's dense limit), expo_rz (3.1:
    Richardson-Zaki), sample_period_s (4e-3: the 3-D transport.csv's), history_period_s
    (0.05), spinup_max_s (10) and spinup_tol (1e-3: the flow over the still bed, from the
    rough-bed log law, until the surface velocity changes less than this in 0.5 s),
    fluct_bed_phi (0.5: grains above the highest cell this dense get fluctuations),
    progress_interval_s (10). No seed: HydroForceEngine's fluctuations draw from a
    generator seeded from the clock, so a run with fluctuations is not repeatable.

Driving: HydroForceEngine's fluid momentum balance takes its streamwise source from
gravity[0] (the slope's share of gravity) and its buoyancy from gravity with the
streamwise part dropped (steadyFlow = True); the grains' weight is NewtonIntegrator's
gravity, a separate vector. So HydroForceEngine.gravity = (g_b, 0, -g) and
NewtonIntegrator.gravity = (0, 0, -g): the body force g_b acts on the fluid alone, as in
the 3-D model, and the grains get no downslope weight (no slope).

Outputs in out_dir:
    transport.csv     t_s,q_m2_s,n_moving,u_x_max_m_s every sample_period_s after the
                      release: q = sum(V_p u_x) / (Lx Ly) over every grain, n_moving =
                      grains faster than 0.1 sqrt((s - 1) g d50) (bedload_rate.py's rule)
    fluid_profile.csv z_m,u_x_m_s,solid_fraction,u_p_x_m_s,tau_xz_Pa at the end (cell
                      centres; u_p_x the grains' mean u_x, tau_xz the Reynolds stress)
    fluid_history.csv t_s,u_surface_m_s,max_reynolds_stress_Pa,bed_surface_m,q_hfe_m2_s
                      every history_period_s: the 1-D model's own state (q_hfe its
                      depth-integrated sum(phi <u_p,x> dz), a check on q)
    summary.json      q* over the second half (5 block means: stderr and drift), the
                      driving, the HydroForceEngine set-up, wall time, dt, steps
A bad or missing config key is one line on stderr (exit 2), no traceback; so is a run
that cannot go on (exit 3).
"""
import json
import math
import os
import sys
import time

PROG = "[hfe]"

REQUIRED = {
    # key: (kind, check, what it must be)
    "bed_csv": ("path", None, "an existing CSV file"),
    "cell_m": ("vec2", lambda v: min(v) > 0, "[Lx, Ly], both > 0"),
    "bed_top_m": ("num", lambda v: v > 0, "> 0"),
    "fixed_base_m": ("num", lambda v: v >= 0, ">= 0"),
    "water_top_m": ("num", lambda v: v > 0, "> 0"),
    "d50_m": ("num", lambda v: v > 0, "> 0"),
    "grain_rho_kg_m3": ("num", lambda v: v > 0, "> 0"),
    "contact_time_s": ("num", lambda v: v > 0, "> 0"),
    "restitution": ("num", lambda v: 0 < v <= 1, "in (0, 1]"),
    "friction": ("num", lambda v: v >= 0, ">= 0"),
    "fluid_rho_kg_m3": ("num", lambda v: v > 0, "> 0"),
    "fluid_mu_Pa_s": ("num", lambda v: v > 0, "> 0"),
    "gravity_m_s2": ("vec3", lambda v: v[2] < 0 and v[0] == 0 and v[1] == 0,
                     "[0, 0, -g] (a level bed: the driving is `shields`)"),
    "shields": ("num", lambda v: v >= 0, ">= 0"),
    "end_time_s": ("num", lambda v: v > 0, "> 0"),
    "fluctuations": ("bool", None, "true or false"),
    "out_dir": ("str", lambda v: len(v) > 0, "a folder path"),
}
OPTIONAL = {
    "dt_dem_s": ("num", 5e-4, lambda v: v > 0, "> 0"),
    "fluid_period_s": ("num", 2e-3, lambda v: v > 0, "> 0"),
    "dt_fluid_s": ("num", 1e-4, lambda v: v > 0, "> 0"),
    "dz_over_d50": ("num", 1.0 / 30.0, lambda v: 0 < v <= 1, "in (0, 1]"),
    "phi_max": ("num_or_null", None, lambda v: 0 < v < 1, "in (0, 1) or null"),
    "expo_rz": ("num", 3.1, lambda v: v >= 0, ">= 0"),
    "sample_period_s": ("num", 4e-3, lambda v: v > 0, "> 0"),
    "spinup_max_s": ("num", 10.0, lambda v: v >= 0, ">= 0"),
    "spinup_tol": ("num", 1e-3, lambda v: v > 0, "> 0"),
    "fluct_bed_phi": ("num", 0.5, lambda v: 0 < v < 1, "in (0, 1)"),
    "progress_interval_s": ("num", 10.0, lambda v: v > 0, "> 0"),
    "history_period_s": ("num", 0.05, lambda v: v > 0, "> 0"),
}
MOVING_OVER_SCALE = 0.1    # n_moving: faster than this times sqrt((s - 1) g d50)
N_BLOCKS = 5               # block means of the averaged (second) half
FLOOR_FACETS_PER_SIDE = 3  # the periodic collider refuses a body wider than half the cell


def fail(msg):
    print(f"{PROG} ERROR {msg}", file=sys.stderr, flush=True)
    sys.exit(2)


def _is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _typed(key, kind, v):
    """v as its kind, or None when it is not of it."""
    if kind in ("num", "num_or_null"):
        return float(v) if _is_num(v) else None
    if kind == "int":
        return v if isinstance(v, int) and not isinstance(v, bool) else None
    if kind == "bool":
        return v if isinstance(v, bool) else None
    if kind in ("str", "path"):
        return v if isinstance(v, str) else None
    if kind in ("vec2", "vec3"):
        n = 2 if kind == "vec2" else 3
        if isinstance(v, list) and len(v) == n and all(_is_num(x) for x in v):
            return [float(x) for x in v]
        return None
    raise AssertionError(kind)


def load_config():
    path = os.environ.get("HFE_CONFIG")
    if not path:
        fail("HFE_CONFIG is not set: name the run's JSON config file")
    try:
        with open(path) as fh:
            raw = json.load(fh)
    except OSError as e:
        fail(f"HFE_CONFIG {path}: cannot read it ({e.strerror})")
    except ValueError as e:
        fail(f"HFE_CONFIG {path}: not JSON ({e})")
    if not isinstance(raw, dict):
        fail(f"HFE_CONFIG {path}: a JSON object of keys is needed")
    cfg = {}
    for key, (kind, check, what) in REQUIRED.items():
        if key not in raw:
            fail(f"config {path}: key '{key}' is missing (it must be {what})")
        v = _typed(key, kind, raw[key])
        if v is None or (check is not None and not check(v)):
            fail(f"config {path}: '{key}' = {raw[key]!r} must be {what}")
        if kind == "path" and not os.path.isfile(v):
            fail(f"config {path}: '{key}' = {v!r}: no such file")
        cfg[key] = v
    for key, (kind, default, check, what) in OPTIONAL.items():
        if key not in raw or (kind == "num_or_null" and raw[key] is None):
            cfg[key] = default
            continue
        v = _typed(key, kind, raw[key])
        if v is None or (check is not None and not check(v)):
            fail(f"config {path}: '{key}' = {raw[key]!r} must be {what}")
        cfg[key] = v
    unknown = sorted(set(raw) - set(REQUIRED) - set(OPTIONAL))
    if unknown:
        fail(f"config {path}: unknown key(s) {', '.join(unknown)}")
    if not cfg["fixed_base_m"] < cfg["bed_top_m"] < cfg["water_top_m"]:
        fail(f"config {path}: need fixed_base_m < bed_top_m < water_top_m, got "
             f"{cfg['fixed_base_m']:g}, {cfg['bed_top_m']:g}, {cfg['water_top_m']:g}")
    if cfg["grain_rho_kg_m3"] <= cfg["fluid_rho_kg_m3"]:
        fail(f"config {path}: grain_rho_kg_m3 must exceed fluid_rho_kg_m3 (s > 1)")
    return cfg


def read_bed(path):
    """[(x, y, z, r)] of the bed CSV (header x_m,y_m,z_m,r_m)."""
    rows = []
    try:
        with open(path) as fh:
            head = fh.readline().strip().split(",")
            if head[:4] != ["x_m", "y_m", "z_m", "r_m"]:
                fail(f"bed_csv {path}: header {','.join(head)!r}, want x_m,y_m,z_m,r_m")
            for n, line in enumerate(fh, start=2):
                if line.strip():
                    rows.append(tuple(float(v) for v in line.split(",")[:4]))
    except ValueError:
        fail(f"bed_csv {path}: line {n} is not four numbers")
    if not rows:
        fail(f"bed_csv {path}: no grains")
    return rows


# ---------------------------------------------------------------- derived numbers
def derived(cfg):
    g = -cfg["gravity_m_s2"][2]
    s = cfg["grain_rho_kg_m3"] / cfg["fluid_rho_kg_m3"]
    d = cfg["d50_m"]
    H, T = cfg["water_top_m"], cfg["bed_top_m"]
    g_b = cfg["shields"] * (s - 1.0) * g * d / (H - T)
    dz_target = cfg["dz_over_d50"] * d
    n_cell = int(round(H / dz_target)) + 1        # nodes 0..n_cell-1 over [0, H]
    dz = H / (n_cell - 1)
    return {"g": g, "s": s, "g_b": g_b, "dz": dz, "n_cell": n_cell,
            "q_scale": math.sqrt((s - 1.0) * g * d ** 3),
            "v_moving": MOVING_OVER_SCALE * math.sqrt((s - 1.0) * g * d),
            "u_star_nominal": math.sqrt(g_b * (H - T))}


def wong_parker(theta):
    return 3.97 * max(theta - 0.0495, 0.0) ** 1.5


def mpm(theta):
    return 8.0 * max(theta - 0.047, 0.0) ** 1.5


def block_stats(t, q, t_from, n_blocks=N_BLOCKS):
    """Mean of q over t >= t_from, its standard error from n_blocks block means, and the
    drift (last block mean - first) / |mean|."""
    sel = [v for tt, v in zip(t, q) if tt >= t_from]
    if len(sel) < n_blocks:
        return None
    size = len(sel) // n_blocks
    blocks = [sum(sel[k * size:(k + 1) * size]) / size for k in range(n_blocks)]
    mean = sum(sel) / len(sel)
    bm = sum(blocks) / n_blocks
    var = sum((b - bm) ** 2 for b in blocks) / (n_blocks - 1)
    return {"mean": mean, "stderr": math.sqrt(var / n_blocks), "blocks": blocks,
            "samples": len(sel),
            "drift": (blocks[-1] - blocks[0]) / abs(mean) if mean != 0 else 0.0}


# ---------------------------------------------------------------- the run
class Run:
    def __init__(self, cfg):
        self.cfg, self.d = cfg, derived(cfg)
        self.out = cfg["out_dir"]
        os.makedirs(self.out, exist_ok=True)
        self.t, self.q = [], []
        self.fluct_updates, self.next_fluct = 0, 0.0
        self.bed_elevation = cfg["bed_top_m"]

    def log(self, msg):
        print(f"{PROG} {msg}", flush=True)

    # ------------------------------------------------------------ scene
    def build(self):
        c = self.cfg
        Lx, Ly = c["cell_m"]
        H = c["water_top_m"]
        O.reset()
        O.periodic = True
        O.cell.setBox(Lx, Ly, 2.0 * H)    # twice the water: the z wrap never moves a grain
        mat = O.materials.append(ViscElMat(
            density=c["grain_rho_kg_m3"], tc=c["contact_time_s"], en=c["restitution"],
            et=c["restitution"], frictionAngle=math.atan(c["friction"]), label="grains"))
        n = FLOOR_FACETS_PER_SIDE
        for i in range(n):
            for j in range(n):
                xa, xb, ya, yb = i * Lx / n, (i + 1) * Lx / n, j * Ly / n, (j + 1) * Ly / n
                for tri in (((xa, ya, 0), (xb, ya, 0), (xb, yb, 0)),
                            ((xa, ya, 0), (xb, yb, 0), (xa, yb, 0))):
                    f = O.bodies.append(utils.facet(tri, fixed=True, material=mat))
                    O.bodies[f].groupMask = 1 | 2
        self.grains, self.moving = [], []
        for (x, y, z, r) in read_bed(c["bed_csv"]):
            b = O.bodies.append(sphere((x, y, z), r, material=mat))
            self.grains.append(b)
            if z < c["fixed_base_m"]:
                O.bodies[b].state.blockedDOFs = "xyzXYZ"
                O.bodies[b].dynamic = False
                O.bodies[b].groupMask = 1 | 2
            else:
                self.moving.append(b)
        self.vol = [4.0 / 3.0 * math.pi * O.bodies[b].shape.radius ** 3 for b in self.grains]
        r3 = sum(O.bodies[b].shape.radius ** 3 for b in self.grains) / len(self.grains)
        self.radius_part = r3 ** (1.0 / 3.0)
        n_fixed = len(self.grains) - len(self.moving)
        self.log(f"bed {c['bed_csv']}: {len(self.grains)} grains, {n_fixed} "
                 f"fixed (centres below {c['fixed_base_m']:g} m), cell {Lx:g} x {Ly:g} m, "
                 f"volume-mean radius {self.radius_part:.5g} m")

    def engines(self):
        c, d = self.cfg, self.d
        Lx, Ly = c["cell_m"]
        g = d["g"]
        self.hydro = HydroForceEngine(
            densFluid=c["fluid_rho_kg_m3"], viscoDyn=c["fluid_mu_Pa_s"],
            zRef=0.0, deltaZ=d["dz"], nCell=d["n_cell"], vCell=Lx * Ly * d["dz"],
            # the fluid's source is gravity[0] (the body force); buoyancy is -rho_f V
            # gravity with gravity[0] dropped (steadyFlow): the vertical only
            gravity=Vector3(d["g_b"], 0.0, -g), steadyFlow=True,
            radiusPart=self.radius_part, expoRZ=c["expo_rz"], lift=False,
            lubrication=False, ids=self.moving,
            iturbu=1, ilm=2, iusl=1, irheolf=0, viscousSubLayer=0,
            fluidWallFriction=False, label="hydro", dead=True)
        collider = InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()], label="collider")
        collider.avoidSelfInteractionMask = 2      # no contacts among the fixed base and floor
        dt = c["dt_dem_s"]
        every = lambda period: max(1, int(round(period / dt)))
        self.fluid_every = every(c["fluid_period_s"])
        self.sample_every = every(c["sample_period_s"])
        self.history_every = every(c["history_period_s"])
        O.engines = [
            ForceResetter(),
            collider,
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                            [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                            [Law2_ScGeom_ViscElPhys_Basic()], label="contacts"),
            _runner(self.fluid_step, "fluid", iterPeriod=self.fluid_every),
            self.hydro,
            NewtonIntegrator(gravity=(0.0, 0.0, -g), damping=0.0, label="newton"),
            _runner(self.sample, "sample", iterPeriod=self.sample_every),
            _runner(self.history, "history", iterPeriod=self.history_every),
            _runner(self.progress, "progress", realPeriod=c["progress_interval_s"]),
        ]
        O.dt = dt

    # ------------------------------------------------------------ fluid
    def fluid_step(self):
        """Every fluid_period_s: the grains' profiles, then the fluid over the period
        (and, with fluctuations, new ones once an eddy turnover time has passed)."""
        h, c = self.hydro, self.cfg
        h.averageProfile()
        self._check_phi_max()
        h.fluidResolution(c["fluid_period_s"], c["dt_fluid_s"])
        if c["fluctuations"] and O.time >= self.next_fluct:
            self.new_fluctuations()

    def _check_phi_max(self):
        # ilm = 2 (Li & Sawamoto) scans phiPart down from the top for the first cell at
        # phiMax; with none it runs off the array (HydroForceEngine.cpp): refuse first
        if max(self.hydro.phiPart) < self.hydro.phiMax:
            raise RuntimeError(f"no cell of the bed reaches phiMax = {self.hydro.phiMax:.4g} "
                               f"(max {max(self.hydro.phiPart):.4g}): the mixing length "
                               f"would read past its profile; give a lower phi_max")

    def bed_surface(self):
        """Height (m above the floor) of the top of the highest cell whose solid
        fraction is at least fluct_bed_phi (Maurin's bed for the fluctuations)."""
        phi, dz = self.hydro.phiPart, self.d["dz"]
        for n in range(len(phi) - 1, -1, -1):
            if phi[n] >= self.cfg["fluct_bed_phi"]:
                return (n + 1) * dz
        return 0.0

    def new_fluctuations(self):
        """HydroForceEngine.turbulentFluctuation: every grain above the bed gets a random
        fluid velocity fluctuation of the local u* = sqrt(R_xz / rho_f), kept for an eddy
        turnover time (H - bed) / (mean u_x above the bed) (Maurin et al. 2015)."""
        h, c, d = self.hydro, self.cfg, self.d
        zb = self.bed_surface()
        self.bed_elevation = zb
        h.bedElevation = zb
        u = h.vxFluid
        nb = min(int(zb / d["dz"]) + 1, d["n_cell"] - 1)
        u_mean = sum(u[nb:]) / len(u[nb:])
        depth = c["water_top_m"] - zb
        turnover = depth / u_mean if u_mean > 0 else c["fluid_period_s"]
        h.turbulentFluctuation()
        self.fluct_updates += 1
        self.turnover = turnover
        self.next_fluct = O.time + turnover

    def spin_up(self):
        """The flow over the still bed (no force on the grains), to steady state: the
        3-D model too starts from a developed flow over a still bed."""
        h, c = self.hydro, self.cfg
        h.initialization()
        h.averageProfile()
        phi = list(h.phiPart)
        if c["phi_max"] is None:
            # the bed's own packing: the mean solid fraction of the mobile bed's interior
            # (2 d50 above the base to 2 d50 below the top)
            lo = c["fixed_base_m"] + 2 * c["d50_m"]
            hi = c["bed_top_m"] - 2 * c["d50_m"]
            sel = [p for n, p in enumerate(phi) if lo <= (n + 0.5) * self.d["dz"] <= hi]
            h.phiMax = sum(sel) / len(sel)
        else:
            h.phiMax = c["phi_max"]
        self._check_phi_max()
        # start from the rough-bed log law u*/kappa ln(30 (z - z0) / d50) above
        # z0 = T - d50/2 (the 3-D model's start), zero below
        d, dz, n = self.d, self.d["dz"], self.d["n_cell"]
        z0 = c["bed_top_m"] - 0.5 * c["d50_m"]
        nodes = [0.0] + [(j + 0.5) * dz for j in range(n - 1)] + [(n - 1) * dz]
        h.vxFluid = [d["u_star_nominal"] / h.kappa * math.log(30.0 * (z - z0) / c["d50_m"])
                     if z - z0 > c["d50_m"] / 30.0 else 0.0 for z in nodes]
        # HydroForceEngine's drag on the fluid (taufsi) is the grains' averageDrag from
        # the last averageProfile: alternate them as in the run, every fluid_period_s
        period, dt_f = c["fluid_period_s"], c["dt_fluid_s"]
        per_check = max(1, int(round(0.5 / period)))
        t, k, u_old, change = 0.0, 0, h.vxFluid[-1], float("nan")
        wall0 = last = time.time()
        while t < c["spinup_max_s"]:
            if time.time() - last >= c["progress_interval_s"]:
                last = time.time()
                eta = (last - wall0) * (c["spinup_max_s"] - t) / t
                self.log(f"spin-up: fluid time {t:.3g}/{c['spinup_max_s']:g} s, surface u "
                         f"{h.vxFluid[-1]:.4g} m/s, ETA at most {eta:.0f} s")
            h.averageProfile()
            h.fluidResolution(period, dt_f)
            t += period
            k += 1
            if k % per_check == 0:
                u_top = h.vxFluid[-1]
                change = abs(u_top - u_old) / max(abs(u_top), 1e-12)
                u_old = u_top
                if change < c["spinup_tol"]:
                    break
        umax = max(h.vxFluid)
        self.spinup_fluid_s = t
        self.spinup_change = change
        nu_t = max(h.turbulentViscosity)
        if self.d["g_b"] > 0 and not nu_t > 0:
            raise RuntimeError("the mixing length gave no eddy viscosity anywhere (ilm = 2 "
                               "found no open fluid above phiMax): the flow would be laminar")
        tau_b = c["fluid_rho_kg_m3"] * self.d["g_b"] * (c["water_top_m"] - c["bed_top_m"])
        self.log(f"spin-up: fluid over the still bed for {t:.3g} s (u_max {umax:.4g} m/s, "
                 f"surface u changed {change:.2g} in the last 0.5 s), phiMax {h.phiMax:.4g}, "
                 f"surface u {h.vxFluid[-1]:.4g} m/s, max R_xz {max(h.ReynoldStresses):.4g} Pa "
                 f"(rho g_b (H - T) {tau_b:.4g} Pa)")
        if c["fluctuations"]:
            self.new_fluctuations()
        h.dead = False

    # ------------------------------------------------------------ measures
    def sample(self):
        q, n, umax, v2 = 0.0, 0, -1e30, self.d["v_moving"] ** 2
        bodies = O.bodies
        for b, vol in zip(self.grains, self.vol):
            v = bodies[b].state.vel
            q += vol * v[0]
            if v[0] > umax:
                umax = v[0]
            if v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > v2:
                n += 1
        Lx, Ly = self.cfg["cell_m"]
        q /= Lx * Ly
        t = O.time
        self.t.append(t)
        self.q.append(q)
        self.n_moving, self.umax = n, umax
        self.fh.write(f"{t!r},{q!r},{n},{umax!r}\n")

    def history(self):
        """fluid_history.csv: the 1-D model's own state (averageProfile of the last
        fluid step): surface velocity, max Reynolds stress, bed surface, and its
        depth-integrated transport sum(phi <u_p,x> dz)."""
        h, dz = self.hydro, self.d["dz"]
        q_hfe = sum(p * v[0] for p, v in zip(h.phiPart, h.vPart)) * dz
        self.hist.append((O.time, h.vxFluid[-1], max(h.ReynoldStresses)))
        self.hist_fh.write(f"{O.time!r},{h.vxFluid[-1]!r},{max(h.ReynoldStresses)!r},"
                           f"{self.bed_surface()!r},{q_hfe!r}\n")

    def progress(self):
        if not self.t:
            return
        end = self.cfg["end_time_s"]
        wall = time.time() - self.wall0
        t = O.time
        eta = wall * (end - t) / t if t > 0 else float("nan")
        recent = [v for tt, v in zip(self.t, self.q) if tt > t - 0.2]
        qs = sum(recent) / len(recent) / self.d["q_scale"]
        self.log(f"t {t:.3f}/{end:g} s, step {O.iter}, q* (last 0.2 s) {qs:.4g}, moving "
                 f"{self.n_moving}, u_x max {self.umax:.3g} m/s, surface u "
                 f"{self.hydro.vxFluid[-1]:.4g} m/s, wall {wall:.0f} s, ETA {eta:.0f} s")

    def write_profile(self):
        h, dz = self.hydro, self.d["dz"]
        u, phi, R = h.vxFluid, h.phiPart, h.ReynoldStresses
        vp = [v[0] for v in h.vPart]
        rows = ["z_m,u_x_m_s,solid_fraction,u_p_x_m_s,tau_xz_Pa"]
        for j in range(self.d["n_cell"] - 1):      # cell j: centre (j + 1/2) dz, u node j + 1
            tau = 0.5 * (R[j] + R[j + 1])            # R at the nodes j, j + 1
            rows.append(f"{(j + 0.5) * dz!r},{u[j + 1]!r},{phi[j]!r},{vp[j]!r},{tau!r}")
        with open(os.path.join(self.out, "fluid_profile.csv"), "w") as fh:
            fh.write("\n".join(rows) + "\n")

    # ------------------------------------------------------------ main
    def run(self):
        c, d = self.cfg, self.d
        wall_start = time.time()
        self.build()
        self.engines()
        self.log(f"shields {c['shields']:g}: body force g_b = {d['g_b']:.5g} m/s2 on the fluid "
                 f"(no slope: the grains' gravity is vertical), u* {d['u_star_nominal']:.4g} m/s, "
                 f"fluctuations {'on' if c['fluctuations'] else 'off'}, {d['n_cell']} fluid "
                 f"nodes dz {d['dz']:.4g} m, dt_dem {O.dt:g} s, fluid every {self.fluid_every} "
                 f"steps (dt_fluid {c['dt_fluid_s']:g} s)")
        self.spin_up()
        self.fh = open(os.path.join(self.out, "transport.csv"), "w", buffering=1)
        self.fh.write("t_s,q_m2_s,n_moving,u_x_max_m_s\n")
        self.hist = []
        self.hist_fh = open(os.path.join(self.out, "fluid_history.csv"), "w", buffering=1)
        self.hist_fh.write("t_s,u_surface_m_s,max_reynolds_stress_Pa,bed_surface_m,q_hfe_m2_s\n")
        steps = int(math.ceil(c["end_time_s"] / O.dt - 1e-9))
        self.wall0 = time.time()
        O.run(steps, True)
        wall_run = time.time() - self.wall0
        self.fh.close()
        self.hist_fh.close()
        self.write_profile()
        self.summary(steps, wall_run, time.time() - wall_start)

    def summary(self, steps, wall_run, wall_total):
        c, d, h = self.cfg, self.d, self.hydro
        half = c["end_time_s"] / 2.0
        st = block_stats(self.t, self.q, half)
        if st is None:
            raise RuntimeError("too few samples in the second half for 5 block means")
        qs = d["q_scale"]
        theta = c["shields"]
        R = max(h.ReynoldStresses)
        late = [row for row in self.hist if row[0] >= half] or [(0.0, h.vxFluid[-1], R)]
        shields_R = 1.0 / ((c["grain_rho_kg_m3"] - c["fluid_rho_kg_m3"]) * d["g"] * c["d50_m"])
        out = {
            "shields": theta,
            "q_star": st["mean"] / qs,
            "q_star_stderr": st["stderr"] / qs,
            "q_star_blocks": [b / qs for b in st["blocks"]],
            "q_star_drift": st["drift"],
            "q_m2_s": st["mean"],
            "averaged_from_s": half,
            "samples_averaged": st["samples"],
            "q_star_wong_parker": wong_parker(theta),
            "q_star_mpm": mpm(theta),
            "driving": {"body_force_m_s2": d["g_b"], "on": "fluid only",
                        "slope_rad": 0.0, "grains_downslope_force_over_submerged_weight": 0.0,
                        "hydro_gravity_m_s2": [d["g_b"], 0.0, -d["g"]],
                        "newton_gravity_m_s2": [0.0, 0.0, -d["g"]]},
            "fluctuations": c["fluctuations"],
            "fluctuation_updates": self.fluct_updates,
            "last_turnover_s": getattr(self, "turnover", None),
            "bed_elevation_m": self.bed_surface(),
            # the example scripts' Shields number: max R_xz / ((rho_p - rho_f) g d50),
            # mean over the averaged half (fluid_history.csv), and the final surface u
            "shields_from_max_reynolds_stress": shields_R * sum(r[2] for r in late) / len(late),
            "surface_velocity_m_s": sum(r[1] for r in late) / len(late),
            "surface_velocity_end_m_s": h.vxFluid[-1],
            "hydro": {"nCell": d["n_cell"], "deltaZ_m": d["dz"], "zRef_m": 0.0,
                      "phiMax": h.phiMax, "radiusPart_m": self.radius_part,
                      "expoRZ": h.expoRZ, "ilm": h.ilm, "iturbu": h.iturbu, "iusl": h.iusl,
                      "irheolf": h.irheolf, "kappa": h.kappa, "lift": h.lift,
                      "steadyFlow": h.steadyFlow, "dt_fluid_s": c["dt_fluid_s"],
                      "fluid_period_s": c["fluid_period_s"]},
            "spinup_fluid_s": self.spinup_fluid_s,
            "grains": len(self.grains), "moving_grains": len(self.moving),
            "end_time_s": c["end_time_s"],
            "dt": O.dt, "steps": steps, "wall_s": wall_total, "wall_run_s": wall_run,
            "config": c,
        }
        with open(os.path.join(self.out, "summary.json"), "w") as fh:
            json.dump(out, fh, indent=2)
            fh.write("\n")
        self.log(f"shields {theta:g}: q* = {out['q_star']:.4g} +- {out['q_star_stderr']:.2g} "
                 f"(drift {st['drift']:+.2f}; Wong & Parker {out['q_star_wong_parker']:.4g}, "
                 f"MPM {out['q_star_mpm']:.4g}), wall {wall_total:.0f} s -> "
                 f"{os.path.join(self.out, 'summary.json')}")


_HOOKS = {}


def _runner(fn, label, **kw):
    """A PyRunner calling fn(): the command names this module by its sys.modules entry."""
    _HOOKS[label] = fn
    return PyRunner(command=f"__import__('sys').modules[{__name__!r}]._HOOKS[{label!r}]()",
                    label=label, **kw)


def main():
    cfg = load_config()
    global O, ViscElMat, utils, sphere, HydroForceEngine, Vector3, PyRunner
    global ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, Bo1_Facet_Aabb
    global InteractionLoop, Ig2_Sphere_Sphere_ScGeom, Ig2_Facet_Sphere_ScGeom
    global Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator
    # one thread: YADE's OpenMP loops only spin for 1e3 grains on a shared machine
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import quick_import  # noqa: F401  (YADE without IPython)
    from yadeimport import (O, ViscElMat, utils, sphere, HydroForceEngine, Vector3, PyRunner,
                            ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb,
                            Bo1_Facet_Aabb, InteractionLoop, Ig2_Sphere_Sphere_ScGeom,
                            Ig2_Facet_Sphere_ScGeom, Ip2_ViscElMat_ViscElMat_ViscElPhys,
                            Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator)
    try:
        Run(cfg).run()
    except RuntimeError as e:       # the run's own refusals (phiMax, no turbulence)
        print(f"{PROG} ERROR {e}", file=sys.stderr, flush=True)
        sys.exit(3)


if __name__ == "__main__":
    main()
