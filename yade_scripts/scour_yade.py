# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The parts of `scour run`'s YADE side, for a FoamCoupling script of one's own.

`scour run` is a user of this module (yade_scripts/run_coupled.py), so a script that
calls it gets the very rules `scour run` follows. Inside YADE's Python, after
`from yadeimport import *` and `initMPI()` (`scour yade` puts yade_scripts/ on
sys.path; by hand, `scour env` does):

    import scour_yade as sy
    case = sy.load_case()                     # the run's case.json ($SCOUR_CASE)
    grains = sy.deposited_bed(case)           # cached; first (it deposits in a scene of its own)
    mat = sy.grain_material(case)             # the case's grains, or your own material
    coupled, frozen = sy.add_bed(case, mat, grains)
    sy.add_pile(case, mat); sy.add_channel_walls(case, mat)
    ids = coupled + frozen
    O.dt = case["derived"]["dt_dem_s"]
    fc = sy.coupling_engine(case, ids)        # FoamCoupling from [coupling]
    run = sy.CoupledRun(case, fc)             # what the parts below share
    sy.coupled_engines(run)                   # or your own list, sy.guard(run) in a sy.runner
    sy.bed_account(run); sy.recorder(run)     # outlet, grain balance, grains/<t>.csv
    sy.run_to_end(run); sy.finish(run); sy.end_mpi(run)

The engines call Python through PyRunner. YADE's PyRunner runs its command string in
__main__'s namespace, where a library user has none of our names: each command here
only looks up a callable this module registered under its label (``runner``), so no
global of the script is named.

Function                     what it does
load_case(ref=None)          the resolved case dict: $SCOUR_CASE, a case.json, a case name/TOML
resume_checkpoint()          $SCOUR_RESUME_T's checkpoint loaded into O, its counters (or None)
CoupledRun(case, fc)         the state the engines share (counts, held grains, clocks)
grain_material(case)         the case's grain material (ViscElMat; added mass in the density)
build_scene(case)            the case's own scene ([scene].kind), coupled ids
deposited_bed(case)          the deposited sand bed's grains, from the cache or deposited
add_bed/add_pile/add_channel_walls/add_outlet_sill   the sand-bed scene's parts
add_facets_stl(path, mat)    a fixed structure of facets from an STL file
settle(run, ids)             DEM-only settling under the submerged weight (scene.settle_time_s)
coupling_engine(case, ids)   a FoamCoupling configured from [coupling]
coupled_engines(run)         O.engines: DEM + guard + FoamCoupling + monitor + progress
bed_account(run)             outlet removal, lost grains, the grain balance
recorder(run)                grains/<t>.csv and grain_balance.json every run.write_interval_s
spin_up(run, ids)            hold the bed while the current develops, release it
freezing(run)                deep-bed freezing and sleeping (scene.frozen_depth_m, sleep_*)
checkpointer(run)            the checkpoint engine (scene + counters) at the fluid's writes
blowup_guard(run)            stop on a non-finite or exploding grain, naming it
probe_trajectory(run, ids)   yade/trajectory.csv of the first grain (single-sphere cases)
transport(run, ids)          a periodic bed's bedload rate and grain snapshots
run_to_end(run)              O.run to run.end_time_s under engine timing
finish(run)                  timing.json, the last sweep and snapshot
end_mpi(run)                 end the fluid (killMPI() or a negative count)
abort_mpi(e)                 a failed YADE side: say why, MPI_Abort (the fluid would wait)
runner(fn, label, ...)       a PyRunner calling fn, for a script's own engines too

Set O.dt = case["derived"]["dt_dem_s"] (dt_fluid / N): the recorder's and checkpoints'
periods are counted in exchanges of the case's N DEM steps.
"""
import functools
import json
import math
import os
import sys
import time

_HERE = os.path.dirname(os.path.abspath(__file__))
if _HERE not in sys.path:             # our helper modules (engines, scene, sand_bed, ...)
    sys.path.insert(0, _HERE)
_ROOT = os.path.dirname(_HERE)
if _ROOT not in sys.path:             # scour.core, scour.case, postproc.bed
    sys.path.append(_ROOT)

from yadeimport import O, FoamCoupling, PyRunner  # noqa: E402

import engines as _engines  # noqa: E402
import scene as _scene  # noqa: E402
from scour.core import checkpoint_files, disk_full  # noqa: E402
from scour.core.atomic import remove_quietly, write_json  # noqa: E402

SWEEP_EVERY_EXCHANGES = 5      # outlet removal / escape check of a sand bed
SCOUR_PROGRESS_EVERY_S = 30.0  # the progress line's max scour is recomputed this often


def log(msg):
    print(f"[yade] {msg}", flush=True)


# ---------------------------------------------------------------- PyRunner hooks
_HOOKS = {}
_RUNS = []        # the CoupledRun of this process (abort_mpi's look at its checkpoint)


def runner(fn, label, **pyrunner_args):
    """A PyRunner (labelled `label`) that calls fn(). The command names only this module,
    by its entry in sys.modules: the script's __main__, where PyRunner runs it, needs
    no name of ours, and no second copy of the module is imported."""
    _HOOKS[label] = fn
    cmd = f"__import__('sys').modules[{__name__!r}]._HOOKS[{label!r}]()"
    return PyRunner(command=cmd, label=label, **pyrunner_args)


# ---------------------------------------------------------------- the case
def load_case(ref=None):
    """The resolved case as a dict (what case.json holds). ref None: the run's own,
    $SCOUR_CASE as `scour run` and `scour yade` set it; else a case.json, or a case
    name, folder or TOML (resolved and checked as `scour check` does)."""
    if ref is None:
        path = os.environ.get("SCOUR_CASE")
        if not path:
            raise ValueError("load_case(): $SCOUR_CASE is not set (run the script with "
                             "`scour yade`, or give load_case a case name or case.json)")
        with open(path) as fh:
            return json.load(fh)
    from scour.case import load
    from scour.core.paths import resolve_case
    return load(resolve_case(str(ref))).as_dict()


def default_out_dir():
    """$SCOUR_RUN_DIR/yade (the run folder `scour run`/`scour yade` made), else ./yade."""
    return os.path.join(os.environ.get("SCOUR_RUN_DIR", os.getcwd()), "yade")


class CoupledRun:
    """What the engines of one coupled run share: the case, the FoamCoupling engine, the
    bed's accounts, the freezer, the held grains of the spin-up, the clocks.

    t_coupling / iter0 are the simulated time and iteration at which coupling starts
    (the run's t = 0): `start_clock` sets them, at construction and again by a caller
    that settles first."""

    def __init__(self, case, fc=None, out_dir=None, resumed=None):
        self.case = case
        self.N = case["coupling"]["dem_steps_per_exchange"]
        self.dt_fluid = case["coupling"]["dt_fluid_s"]
        self.out = out_dir or default_out_dir()
        os.makedirs(self.out, exist_ok=True)
        self.fc = fc
        self.T0 = time.time()
        self.lost = set()          # un-coupled grains of a scene without bed accounts
        self.bed = None            # bed_accounting.BedAccount
        self.recording = False     # recorder(): finish() writes the last snapshot
        self.freezer = None        # freezing.Freezer
        self.idle = None           # idle_sleep.YadeIdleSleep
        self.blowup = None         # blowup.BlowupGuard
        self.held = []             # grains held by the spin-up
        self.hold_still = False    # ... in a scene where nothing moves (hold_steps)
        self.hold_snapshot = None  # the first snapshot written in that hold
        self.hold_positions = None  # every body's position when that hold began
        self.release_iter = None
        self.sleep_iter = None     # a pending scene.sleep_delay_s
        self.resumed = resumed     # the checkpoint's counters (resume_checkpoint)
        self.checkpoint_every = 0
        self.saver = None          # checkpoint_saver.BackgroundSaver
        self.traj, self.probes = None, []
        self.transport = None      # bedload_rate.TransportRecorder (a periodic bed)
        self.t_loop, self.at_release = None, None
        self.scour_now, self.scour_at, self.scour_cost_s = None, -1e9, 0.0
        self.start_clock()
        _RUNS.append(self)

    def start_clock(self):
        """Coupling starts now (or where the resumed checkpoint says it did)."""
        r = self.resumed
        self.t_coupling = r["t_coupling"] if r else O.time
        self.iter0 = r["iter0"] if r else O.iter

    def t(self):
        """Coupled time now, s."""
        return O.time - self.t_coupling

    def t_exchange(self):
        """Coupled time of the exchange this iteration belongs to: files are named by
        it (the run's last DEM step is one past the final exchange)."""
        return round(self.t() / self.dt_fluid) * self.dt_fluid

    def write_every(self):
        """Iterations between two of the fluid's writes (run.write_interval_s)."""
        return self.N * max(1, int(round(self.case["run"]["write_interval_s"] / self.dt_fluid)))


_said = {"disk_full": False}


def say_disk_full(out_dir, e):
    """One line the CLI turns into its message (launch/failures.py): the file that
    could not be written and the checkpoint a resume would start from. Once."""
    if _said["disk_full"]:
        return
    _said["disk_full"] = True
    ck = checkpoint_files.newest_resumable(os.path.join(out_dir, "checkpoints"))
    log(f"ERROR {disk_full.LINE_MARK}{disk_full.path_of(e, out_dir)}; "
        f"{disk_full.mb_free(out_dir)} free; last complete checkpoint: "
        f"{ck or 'none (no checkpoint written yet)'}")


def stops_on_full_disk(fn):
    """For the engine functions that write: a full disk is said in one line before
    the error ends the run (the MPI job is aborted by the script: abort_mpi)."""
    @functools.wraps(fn)
    def wrapped(run, *args, **kw):
        try:
            return fn(run, *args, **kw)
        except BaseException as e:
            if disk_full.is_enospc(e):
                say_disk_full(run.out, e)
            raise
    return wrapped


# ---------------------------------------------------------------- the scene
def grain_material(case):
    """The case's grain material (ViscElMat from [grains]; the implicit added mass in
    its density, scene.py); returns its material id."""
    return _scene.grain_material(case)


def build_scene(case, log=log):
    """The case's own scene ([scene].kind: sand_bed, single_sphere, floor_layer, ...);
    the ids of the grains to couple."""
    return _scene.build(case, log)


def deposited_bed(case, log=log):
    """The sand bed's grains [(x, y, z, r)], deposited under gravity once and cached
    under runs/beds/ by the parameters they depend on (yade_scripts/sand_bed.py)."""
    import sand_bed
    grains, info = sand_bed.load_or_deposit(case, _scene.BED_CACHE)
    log(f"sand bed: {info}")
    return grains


def add_bed(case, mat, grains):
    """The bed's grains into the scene: (coupled ids, frozen ids) (sand_bed.add_bed)."""
    import sand_bed
    return sand_bed.add_bed(case, mat, grains)


def add_pile(case, mat):
    """The case's circular pile as fixed facets (the one the fluid mesh holds); ids."""
    import sand_bed
    return sand_bed.add_pile(case, mat)


def add_channel_walls(case, mat):
    """Floor, sides and the bed's upstream end (no outlet wall); ids."""
    import sand_bed
    return sand_bed.add_channel_walls(case, mat)


def add_outlet_sill(case, mat):
    """A sill as high as the bed at its downstream end; ids."""
    return _scene.add_outlet_sill(case, mat)


def add_facets_stl(path, mat, shift=(0.0, 0.0, 0.0), scale=1.0):
    """A fixed structure of facets from an STL file (yade.ymport.stl), static like the
    pile (no contacts among static bodies once the collider excludes them); ids.
    The fluid does not see it: our pile-channel mesh holds one circular pile."""
    import sand_bed
    from yade import ymport
    if not os.path.isfile(path):
        raise ValueError(f"add_facets_stl: path = {path!r} is not a file")
    ids = O.bodies.append(ymport.stl(path, shift=tuple(shift), scale=float(scale),
                                     fixed=True, material=mat))
    if not ids:
        raise ValueError(f"add_facets_stl: path = {path!r} holds no facet")
    for b in ids:
        O.bodies[b].groupMask = 1 | sand_bed.STATIC_MASK
    return ids


def settle(run, ids):
    """scene.settle_time_s of DEM only under the submerged weight, so that coupling
    starts in equilibrium; the fluid waits for the first exchange meanwhile."""
    case, C = run.case, run.case["coupling"]
    settle_s = case["scene"]["settle_time_s"]
    if settle_s <= 0:
        return
    O.engines = _engines.dem_engines(case)
    rho_f = case["fluid"]["rho_kg_m3"]
    rho_p = case["grains"]["rho_kg_m3"]
    rho_yade = rho_p + C["added_mass_coefficient"] * rho_f
    g = case["run"]["gravity_m_s2"]
    O.engines[-1].gravity = tuple(gk * (rho_p - rho_f) / rho_yade for gk in g)
    # A whole number of exchange intervals keeps O.iter % N == 0 aligned.
    O.run(run.N * int(math.ceil(settle_s / O.dt / run.N)), True)
    log(f"settled for {O.time:.4g} s (DEM only)")
    for b in ids:
        O.bodies[b].state.vel = (0, 0, 0)
        O.bodies[b].state.angVel = (0, 0, 0)


# ---------------------------------------------------------------- coupling
def coupling_engine(case, ids):
    """YADE's FoamCoupling, labelled 'foam', coupling `ids` under the case's [coupling]
    (point or Gaussian force exchange must match the fluid's, or the exchange hangs)."""
    fc = FoamCoupling(label="foam")
    fc.getRank()
    fc.setNumParticles(len(ids))
    fc.setIdList(ids)
    fc.isGaussianInterp = (case["coupling"]["force_exchange"] == "gaussianSum")
    return fc


def coupled_engines(run):
    """O.engines of a coupled run: ForceResetter, collider, contacts, the guard and
    FoamCoupling, NewtonIntegrator, the monitor, the progress line (engines.py).
    coupling.yade_idle_sleep_fraction > 0: the guard sleeps part of the fluid wait."""
    C = run.case["coupling"]
    if C.get("yade_idle_sleep_fraction", 0.0) > 0:
        import idle_sleep
        run.idle = idle_sleep.YadeIdleSleep(C["yade_idle_sleep_fraction"], run.fc)
    O.engines = _engines.coupled_engines(
        run.case, run.fc,
        runner(lambda: guard(run), "guard", iterPeriod=run.N, initRun=False),
        runner(lambda: monitor(run), "monitor", iterPeriod=run.N, initRun=True),
        runner(lambda: progress(run), "progress",
               realPeriod=run.case["run"]["progress_interval_s"]))


def _inside_fluid(dom, pos, margin=0.0):
    return all(dom["min_m"][k] - margin <= pos[k] <= dom["max_m"][k] + margin
               for k in range(3))


def guard(run):
    """On exchange iterations: un-couple grains that left the fluid box
    (a sand bed: erase those past the outlet, count the rest as lost).

    A grain within one diameter outside stays coupled: the fluid finds it
    nowhere and returns no force (MPI_PROC_NULL owner, protocol spec 3.4).
    """
    if run.idle is not None:
        run.idle.before_exchange()
    fcp = run.fc
    if run.bed is not None:
        # A pass over every grain in Python: 3 us a grain, 7 % of the demo's wall
        # time when run every exchange. A grain that left the box meanwhile only
        # gets no fluid force for a few exchanges (protocol spec 3.4).
        if (O.iter // run.N) % SWEEP_EVERY_EXCHANGES == 0:
            fr = run.freezer
            # only moving grains can have left: with a freezer its set of them
            run.bed.sweep(log, ids=None if fr is None else list(fr.moving))
        return
    for b in list(fcp.getIdList()):
        pos = O.bodies[b].state.pos
        if O.periodic:      # FoamCoupling sends the fluid the position in the cell
            pos = O.cell.wrap(pos)
        margin = 2.0 * O.bodies[b].shape.radius
        if not _inside_fluid(run.case["domain"], pos, margin) and b not in run.lost:
            run.lost.add(b)
            log(f"WARNING body {b} left the fluid domain at ({pos[0]:.6g}, {pos[1]:.6g}, "
                f"{pos[2]:.6g}) m at t = {O.time:.6g} s: removed from the coupling, "
                f"it gets no fluid force")
            fcp.eraseId(b)
    n = len(fcp.getIdList())
    if run.case["coupling"]["terminate_signal"] == "ten" and n == 10:
        raise RuntimeError("10 coupled grains would read as killMPI()'s terminate signal "
                           "in YADE 2023.02a; use coupling.terminate_signal = 'negative'")


def probe_trajectory(run, ids):
    """yade/trajectory.csv: the first grain's state after every exchange (single-sphere
    scenes; a floor layer has none)."""
    run.probes = ids[:1] if run.case["scene"]["kind"] not in ("floor_layer", "periodic_bed") else []
    if run.probes:
        run.traj = open(os.path.join(run.out, "trajectory.csv"), "w", buffering=1)
        run.traj.write("t_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n")


@stops_on_full_disk
def monitor(run):
    """After the exchange: record the probe grains."""
    if run.traj is None:
        return
    t = run.t()
    try:
        for b in run.probes:
            s = O.bodies[b].state
            run.traj.write(f"{t!r},{b},{s.pos[0]!r},{s.pos[1]!r},{s.pos[2]!r},"
                           f"{s.vel[0]!r},{s.vel[1]!r},{s.vel[2]!r}\n")
    except OSError as e:
        e.filename = e.filename or run.traj.name    # a file's write names no file
        raise


def bed_scour_now(case):
    """Current maximum scour depth at the pile (m), from the grains' tops."""
    import numpy as np
    from postproc import bed as bed_mod
    pts = [(b.state.pos[0], b.state.pos[1], b.state.pos[2], b.shape.radius)
           for b in O.bodies if b is not None and hasattr(b.shape, "radius")]
    a = np.array(pts)
    return bed_mod.scour_depth_now(case, a[:, 0], a[:, 1], a[:, 2], a[:, 3])


def progress(run):
    """The progress line: simulated and wall time, ETA, and a bed's counts."""
    t = run.t()
    end = run.case["run"]["end_time_s"]
    wall = time.time() - run.T0
    eta = max(wall / t * (end - t), 0.0) if t > 0 else float("nan")
    extra = ""
    if run.bed is not None:
        c = run.bed.counts()
        # the bed surface costs 0.3 s at 2.4e4 grains, seconds at 3.9e5: not on every
        # progress line, and never more than 2 % of the wall time
        every = max(SCOUR_PROGRESS_EVERY_S, 50.0 * run.scour_cost_s)
        if time.time() - run.scour_at > every:
            t_s = time.time()
            run.scour_now = bed_scour_now(run.case)
            run.scour_at = time.time()
            run.scour_cost_s = run.scour_at - t_s
        extra = (f", grains in bed {c['grains_in_bed']}, removed {c['grains_removed']}, "
                 f"lost {c['grains_lost']}, max scour {run.scour_now:.4g} m")
    log(f"progress t = {t:.5g} / {end:.5g} s, wall {wall:.1f} s, ETA {eta:.1f} s, "
        f"iter {O.iter}, coupled {len(run.fc.getIdList())}{extra}")


# ---------------------------------------------------------------- the bed's books
def bed_account(run):
    """Every grain is in the bed, removed (past the outlet) or lost (elsewhere): the
    guard sweeps every SWEEP_EVERY_EXCHANGES exchanges (bed_accounting.py); a
    resumed run continues the checkpoint's counts."""
    import bed_accounting
    run.bed = bed_accounting.BedAccount(run.case, run.out, run.fc)
    r = run.resumed
    if r is not None:
        b = run.bed
        b.initial, b.removed, b.lost = r["initial"], r["removed"], r["lost"]
        b.lost_ids = r["lost_ids"]
    return run.bed


def recorder(run):
    """Every run.write_interval_s (the fluid's writes), from t = 0: yade/grains/<t>.csv
    (id, x_m, y_m, z_m, r_m of every sphere; what `scour export-bed` reads),
    grain_balance.json with bed accounts, and the bed surface of the snapshot.
    `finish` adds yade/timing.json (what `scour bench profile` reads)."""
    run.recording = True
    O.engines = O.engines + [runner(lambda: snapshot(run), "snapshot",
                                    iterPeriod=run.write_every(), initRun=True)]


@stops_on_full_disk
def snapshot(run):
    """The bed's grains and the grain balance, now."""
    import bed_accounting
    t = run.t_exchange()
    folder = os.path.join(run.out, "grains")
    if run.held and run.hold_still and run.hold_snapshot is not None:
        # nothing has moved since the hold's first snapshot: the same grains, linked
        # (on the paper bed a write and its bed export took 10 s, 11 in the spin-up);
        # the bed export of every snapshot is made at the run's end
        name = bed_accounting.link_snapshot(folder, run.hold_snapshot, t)
        log(f"snapshot t = {t:.5g} s -> yade/grains/{name}: the held bed of "
            f"{run.hold_snapshot}")
        return
    if run.bed is None:          # a script's scene without outlet bookkeeping
        name = bed_accounting.write_snapshot(folder, t)
        log(f"snapshot t = {t:.5g} s -> yade/grains/{name}")
    else:
        name = run.bed.snapshot(t)
        c = run.bed.counts()
        log(f"snapshot t = {t:.5g} s -> yade/grains/{name}: in bed {c['grains_in_bed']}, "
            f"removed {c['grains_removed']}, lost {c['grains_lost']} (initial "
            f"{c['grains_initial']}, {'balanced' if c['balanced'] else 'NOT BALANCED'})")
        write_json(os.path.join(run.out, "grain_balance.json"), c)
    if run.held and run.hold_still:
        run.hold_snapshot = name
    try:   # the bed surface of this snapshot, for users watching the run
        from postproc import bed as bed_mod
        bed_mod.export_bed(os.path.dirname(run.out), formats="csv", times="last",
                           history=False)    # the whole history at the end
    except Exception as e:  # post-processing must not stop the run, but a full disk does
        if disk_full.is_enospc(e):
            raise
        log(f"WARNING bed export at t = {t:.5g} s failed: {e}")


def transport(run, ids):
    """A periodic bed's bedload: yade/transport.csv after the release, yade/bedload/<t>.csv
    at the fluid's writes (bedload_rate.py)."""
    import bedload_rate
    run.transport = bedload_rate.TransportRecorder(run.case, run.out, ids)
    every = run.N * bedload_rate.SAMPLE_EVERY_EXCHANGES
    O.engines = O.engines + [
        runner(lambda: _transport_sample(run), "transport", iterPeriod=every, initRun=False),
        runner(lambda: run.transport.snapshot(run.t_exchange()), "bedload_snapshot",
               iterPeriod=run.write_every(), initRun=True)]


@stops_on_full_disk
def _transport_sample(run):
    if not run.held:           # the bed moves only once released
        run.transport.sample(run.t())


# ---------------------------------------------------------------- spin-up
def hold_contacts(dead):
    """While every grain is held (the spin-up) no contact can change: the contact
    loop and the collider are switched off, and on again at the release."""
    for e in O.engines:
        if e.label in ("contacts", "collider"):
            e.dead = dead


# Between two exchanges of a held bed, a DEM step has nothing to do: no contact
# (hold_contacts), no force that moves a grain (every grain is held), no velocity to
# carry one. FoamCoupling still added the held forces to every coupled grain and the
# integrator still walked every body on each of those steps. So while nothing can
# move, both run on exchange iterations only (the exchange and the integrator's force
# sync stay there): on the paper bed the integrator's share of the 0.1 s spin-up fell
# from 190 to 10 s, FoamCoupling's from 244 to 203 s (now the exchange itself).
HOLD_ENGINES = ("foam", "newton")


def _nothing_moves():
    """Every body is held or static, at rest: a DEM step cannot move any of them."""
    for b in O.bodies:
        if b is None:
            continue
        s = b.state
        if b.dynamic or s.vel.squaredNorm() > 0 or s.angVel.squaredNorm() > 0:
            return False
    return True


def hold_steps(run):
    """While the spin-up holds a scene where nothing moves, FoamCoupling and the
    integrator skip the DEM steps between exchanges (HOLD_ENGINES); release() ends it."""
    run.hold_still = _nothing_moves()
    if run.hold_still:
        run.hold_positions = _positions()
    else:
        log("spin-up: a body of the scene moves while the grains are held, so every DEM "
            "step of the hold is integrated")
        return
    engines = [e for e in O.engines if e.label in HOLD_ENGINES]

    def step():
        exchange = O.iter % max(1, run.fc.dataExchangeInterval) == 0
        for e in engines:
            e.dead = bool(run.held) and not exchange
    O.engines = [runner(step, "hold_steps", iterPeriod=1)] + O.engines


def _positions():
    """(id, x, y, z) of every body, one row each."""
    import numpy as np
    return np.array([(b.id, *b.state.pos) for b in O.bodies if b is not None], float)


def end_hold_steps(run):
    """The engines back on every step; a body that moved in the hold is said (the
    hold's snapshots were linked as if none could)."""
    if run.hold_positions is not None:
        before, now = run.hold_positions, _positions()
        same = before.shape == now.shape and bool((before == now).all())
        if not same:
            log("WARNING spin-up: bodies moved (or came or went) during the hold; its "
                "snapshots were linked to the first as if none could")
        run.hold_positions = None
    for e in O.engines:
        if e.label in HOLD_ENGINES:
            e.dead = False
        elif e.label == "hold_steps":
            e.dead = True


def spin_up(run, ids):
    """scene.spinup_time_s: hold the grains while the current develops over the bed;
    release them on an exchange iteration. A resumed run holds them again if the
    checkpoint was written before (or on) the release's iteration. A held grain is
    at rest: a velocity left from before would carry it through the hold."""
    r = run.resumed
    if r is not None:
        if r.get("held") and r["release_iter"] >= O.iter:
            run.held, run.release_iter = r["held"], r["release_iter"]
            hold_contacts(True)
            hold_steps(run)
            O.engines = O.engines + [runner(lambda: release(run), "release",
                                            firstIterRun=r["release_iter"], iterPeriod=10 ** 9)]
        return
    spin = run.case["scene"]["spinup_time_s"]
    if spin <= 0:
        return
    held = [b for b in ids if O.bodies[b].dynamic]
    for b in held:
        body = O.bodies[b]
        body.dynamic = False
        body.state.vel = (0, 0, 0)
        body.state.angVel = (0, 0, 0)
    run.held = held
    hold_contacts(True)
    hold_steps(run)
    at = O.iter + run.N * int(math.ceil(spin / run.dt_fluid))
    run.release_iter = at
    O.engines = O.engines + [runner(lambda: release(run), "release", firstIterRun=at,
                                    iterPeriod=10 ** 9)]
    log(f"spin-up: {len(held)} grains held fixed for {spin:g} s (to iteration {at})")


def release(run):
    """End of the spin-up: the grains move from here on."""
    hold_contacts(False)
    end_hold_steps(run)
    if run.freezer is not None:
        run.freezer.paused = False
    held, run.held = run.held, []
    for b in held:
        body = O.bodies[b]
        if body is not None:
            body.dynamic = True
            body.state.vel = (0, 0, 0)
            body.state.angVel = (0, 0, 0)
    log(f"spin-up over at t = {run.t():.4g} s: grains released")
    import yade_timing
    # the clocks so far: `scour bench paper` measures the released stretch alone
    run.at_release = {"loop_wall_s": time.perf_counter() - run.t_loop,
                      "iter": O.iter, "exchange": (O.iter - run.iter0) // run.N,
                      "time_s": run.t(),
                      "grains": run.bed.in_bed() if run.bed is not None else None,
                      "engines": yade_timing.engines()}
    s = run.case["scene"]
    if s.get("sleep_at_release") and run.freezer is not None:
        delay = float(s.get("sleep_delay_s", 0.0))
        if delay > 0:
            schedule_sleep(run, O.iter + run.N * int(math.ceil(delay / run.dt_fluid)))
        else:
            run.freezer.fall_asleep_at_release()


# ---------------------------------------------------------------- freezing, sleeping
def freezing(run):
    """Deep-bed freezing and sleeping when the case asks for it (scene.frozen_depth_m,
    scene.sleep_move_d50), else only the fixed base's contacts dropped
    (scene.fixed_base_m). Call after spin_up: nothing wakes while the bed is held."""
    import sand_bed
    s = run.case["scene"]
    if s["frozen_depth_m"] > 0 or s.get("sleep_move_d50", 0) > 0:
        start_freezing(run)
        r = run.resumed
        if r is not None and (r.get("sleep_iter") or -1) >= O.iter:
            schedule_sleep(run, r["sleep_iter"])
    elif s.get("fixed_base_m", 0.0) > 0:
        # no contacts among the fixed base's grains
        sand_bed.exclude_frozen_pairs(next(e for e in O.engines if e.label == "collider"))


def start_freezing(run):
    """Deep grains (frozen by sand_bed.add_bed, or in the checkpoint) skip the
    integrator and, with the collider's mask, every frozen-frozen contact; they
    are woken as the surface comes down (yade_scripts/freezing.py)."""
    import freezing as freezing_mod
    import sand_bed
    collider = next(e for e in O.engines if e.label == "collider")
    sand_bed.exclude_frozen_pairs(collider)
    resumed = run.resumed or {}
    fr = run.freezer = freezing_mod.Freezer(run.case, collider, log,
                                            asleep_ids=resumed.get("asleep"))
    # no grain wakes while the spin-up holds the bed (its contacts are off)
    fr.paused = bool(run.held)
    # The integrator stays on while the spin-up holds the bed, although nothing
    # moves: switched off for the whole hold (to save its pass over every body), the
    # bed changed at the release (measured on scour-paper-tiny: the bed change within
    # the sleep radius doubled, 0.12 -> 0.24 mm rms, the deposition 0.30 -> 0.60 mm;
    # on the paper bed a 0.5 mm heave after the release). Likely cause, not proven:
    # the forces FoamCoupling adds are only synced by the integrator. hold_steps
    # skips both on the same steps, between exchanges: grains and fluid fields
    # bit-identical to integrating every step (scour-paper-tiny, 2026-12-22)
    every = run.N * freezing_mod.WAKE_EVERY_EXCHANGES
    if fr.wake_force > 0:
        # the sleepers' contact forces just ahead of the fluid's, on the same
        # iterations as the check: their difference is the hydrodynamic force
        k = next(i for i, e in enumerate(O.engines) if e.label == "foam")
        O.engines = O.engines[:k] + [runner(fr.before_fluid, "before_fluid", iterPeriod=every,
                                            initRun=False)] + O.engines[k:]
    O.engines = O.engines + [runner(fr.check, "wake", iterPeriod=every, initRun=False)]
    log(f"freezing: {len(fr.frozen)} grains frozen, checked for waking "
        f"every {freezing_mod.WAKE_EVERY_EXCHANGES} exchanges")


def schedule_sleep(run, at_iter):
    """scene.sleep_delay_s: the bed falls asleep on exchange iteration at_iter."""
    run.sleep_iter = at_iter
    O.engines = O.engines + [runner(lambda: sleep_bed(run), "sleep_bed", firstIterRun=at_iter,
                                    iterPeriod=10 ** 9)]
    log(f"sleeping: the bed falls asleep at iteration {at_iter} "
        f"({run.case['scene']['sleep_delay_s']:g} s after the release)")


def sleep_bed(run):
    if run.sleep_iter is not None:
        run.sleep_iter = None
        run.freezer.fall_asleep_at_release()


# ---------------------------------------------------------------- checkpoints
def checkpointer(run):
    """With run.checkpoints: a checkpoint at every fluid write, as the first engine
    (see checkpoint). Call after the other engines are in place and the clock set."""
    run.checkpoint_every = run.write_every() if run.case["run"]["checkpoints"] else 0
    if run.checkpoint_every and run.case["run"].get("checkpoint_in_background", False):
        import checkpoint_saver
        run.saver = checkpoint_saver.BackgroundSaver(log)
    if run.checkpoint_every:
        O.engines = [runner(lambda: checkpoint(run), "checkpoint",
                            iterPeriod=run.checkpoint_every, initRun=False)] + O.engines


def save_scene(tmp):
    """O.save(tmp). On a full disk YADE's save may raise a stream error with no errno,
    or cut the file short without raising; either way the disk is left (nearly)
    full, so a save that leaves it so is not trusted: tmp is removed (its space
    freed, the checkpoints before it untouched) and an ENOSPC OSError raised."""
    try:
        O.save(tmp)
        full = disk_full.is_full(tmp)
    except Exception as e:
        free = disk_full.free_bytes(tmp)
        full = disk_full.is_full(tmp) or disk_full.is_enospc(e)
        remove_quietly(tmp)
        if full:
            raise disk_full.error(tmp) from e
        log(f"WARNING saving {tmp} failed with {free} bytes free: {e}")
        raise
    if full:
        remove_quietly(tmp)
        raise disk_full.error(tmp)


@stops_on_full_disk
def checkpoint(run):
    """First engine of exchange iterations at the fluid's write times: save the DEM
    scene and the run's counters (atomically), so a resume continues from here.
    First, so the contacts are saved before this iteration's contact law updates
    their history (a later save would apply that increment twice on resume). The
    fluid writes its fields at the same time (its write interval).
    run.checkpoint_in_background: a forked child saves them (checkpoint_saver.py)."""
    every = run.checkpoint_every
    k = O.iter - run.iter0
    if every <= 0 or k <= 0 or k % every:
        return
    t = run.t_exchange()
    d = os.path.join(run.out, "checkpoints")
    os.makedirs(d, exist_ok=True)
    name = f"{round(t, 6):g}"
    b = run.bed
    counters = {
        "t_s": t, "iter": O.iter, "iter0": run.iter0,
        "t_coupling": run.t_coupling,
        "ids": list(run.fc.getIdList()), "held": run.held,
        "release_iter": run.release_iter, "sleep_iter": run.sleep_iter,
        "initial": b.initial if b else None,
        "removed": b.removed if b else 0, "lost": b.lost if b else 0,
        "lost_ids": b.lost_ids if b else [],
        "asleep": sorted(run.freezer.asleep) if run.freezer else []}
    tmp = os.path.join(d, f".{name}.tmp{checkpoint_files.SCENE_EXT}")
    scene_path = os.path.join(d, name + checkpoint_files.SCENE_EXT)
    what = f"checkpoint t = {t:.5g} s -> yade/checkpoints/{name}{checkpoint_files.SCENE_EXT}"
    if run.saver is not None:
        run.saver.save(lambda: save_scene(tmp),
                       lambda: publish_checkpoint(d, name, counters, tmp),
                       lambda: remove_quietly(tmp), what, scene_path)
        log(f"{what}: saving in the background")
    else:
        save_scene(tmp)
        publish_checkpoint(d, name, counters, tmp)
        log(what)


def publish_checkpoint(d, name, counters, tmp):
    """The scene saved in tmp becomes d/<name>.yade, then d/<name>.json (counters)
    makes it a checkpoint; the two newest checkpoints are kept."""
    scene_path = os.path.join(d, name + checkpoint_files.SCENE_EXT)
    os.replace(tmp, scene_path)
    try:
        write_json(os.path.join(d, f"{name}.json"), counters)
    except BaseException:
        # a scene without its counters is no checkpoint (the resume needs both): it
        # goes, so its space is free and the newest checkpoint whole is the last one
        remove_quietly(scene_path)
        raise
    # keep the two newest checkpoints
    olds = sorted((f for f in os.listdir(d) if f.endswith(".json")),
                  key=lambda f: float(f[:-5]))[:-2]
    for f in olds:
        for ext in (".json",) + checkpoint_files.READ_EXTS:
            remove_quietly(os.path.join(d, f[:-5] + ext))


@stops_on_full_disk
def wait_for_checkpoint(run):
    """The background checkpoint under way, finished (at the run's end)."""
    if run.saver is not None:
        run.saver.wait()


def resume_checkpoint(out_dir=None):
    """The checkpoint named by $SCOUR_RESUME_T (set by `scour run --resume`), loaded
    into O; its counters, or None (a fresh run). Give them to CoupledRun.resumed."""
    t = os.environ.get("SCOUR_RESUME_T")
    if not t:
        return None
    d = os.path.join(out_dir or default_out_dir(), "checkpoints")
    meta = json.load(open(os.path.join(d, f"{t}.json")))
    scene_file = checkpoint_files.scene_file(d, t)
    if scene_file is None:
        raise RuntimeError(f"checkpoint {t} has no scene file in {d}")
    O.load(scene_file)
    return meta


# ---------------------------------------------------------------- blow-up
def blowup_guard(run):
    """Every exchange, first engine of all (ahead of the checkpoint: a blown-up state
    is never checkpointed): stop on a non-finite or exploding grain (blowup.py)."""
    import blowup
    run.blowup = blowup.BlowupGuard(run.case, run.fc, run.out, run.t_coupling)
    O.engines = [runner(lambda: blowup_check(run), "blowup", iterPeriod=run.N,
                        initRun=True)] + O.engines


def blowup_check(run):
    try:
        run.blowup.check()
    except Exception as e:
        ck = run.blowup.last_checkpoint()
        log(f"ERROR {e}; last good checkpoint: {ck or 'none (no checkpoint written yet)'}")
        raise


# ---------------------------------------------------------------- the loop, the end
def n_exchange_steps(run):
    """Fluid steps to run.end_time_s."""
    return int(round(run.case["run"]["end_time_s"] / run.dt_fluid))


def run_to_end(run):
    """Exchanges at iterations 0, N, ..., n N: the last one hands the fluid the
    final grain state (it writes the per-grain forces at the end time). Engine
    timing (yade.timing) of the coupled loop, for `scour bench profile`."""
    O.timingEnabled = True
    run.t_loop = time.perf_counter()
    O.run(run.iter0 + n_exchange_steps(run) * run.N + 1 - O.iter, True)


def finish(run):
    """After run_to_end: yade/timing.json, the last progress line and, with bed
    accounts, the last grains past the outlet swept before the final snapshot."""
    import yade_timing
    wait_for_checkpoint(run)
    yade_timing.write(os.path.join(run.out, "timing.json"), time.perf_counter() - run.t_loop,
                      time.time() - run.T0, at_release=run.at_release,
                      slept_s=run.idle.slept_s if run.idle is not None else 0.0)
    progress(run)
    if run.traj is not None:
        run.traj.close()
    if run.bed is not None:
        run.bed.sweep(log)
    if run.recording:
        snapshot(run)
    if run.transport is not None:
        run.transport.snapshot(run.t_exchange())
        run.transport.close()
    if run.bed is not None:
        write_json(os.path.join(run.out, "grain_balance.json"), run.bed.counts())


def end_mpi(run):
    """End the fluid: killMPI() broadcasts 10 (coupling.terminate_signal 'ten'), else
    a negative count; then MPI_Finalize. A checkpoint still being saved is waited
    for first (a saver whose YADE has gone publishes nothing)."""
    wait_for_checkpoint(run)
    if run.case["coupling"]["terminate_signal"] == "ten":
        run.fc.killMPI()
    else:
        import numpy as np
        from mpi4py import MPI
        MPI.COMM_WORLD.Bcast(np.array([-1], dtype=np.intc), root=0)
        MPI.Finalize()
    log("finalised")


# How long a failed run waits for a background save before it aborts MPI: a save of
# the paper scene takes 11-20 s; a hung one must not keep the fluid waiting.
ABORT_SAVE_WAIT_S = 120.0


def _let_the_checkpoint_finish():
    """A failed run keeps the checkpoint a background save is writing: it is waited
    for, up to ABORT_SAVE_WAIT_S (MPI's abort may take the child with it)."""
    run = _RUNS[-1] if _RUNS else None
    if run is not None and run.saver is not None:
        try:
            run.saver.wait(timeout_s=ABORT_SAVE_WAIT_S)
        except Exception as e:
            log(f"WARNING the last checkpoint did not get saved: {e}")


def abort_mpi(e, out_dir=None):
    """The YADE side failed with e: the traceback, a full disk in its own line, and the
    MPI job aborted, so the fluid does not wait for an exchange that never comes."""
    import traceback
    from mpi4py import MPI
    traceback.print_exc()
    _let_the_checkpoint_finish()
    if disk_full.is_enospc(e):
        say_disk_full(out_dir or default_out_dir(), e)
    log("ERROR: the YADE side failed; aborting the MPI job so the fluid does not wait")
    sys.stdout.flush()
    MPI.COMM_WORLD.Abort(3)
