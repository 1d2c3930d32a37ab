# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""YADE side of a coupled run: build the scene of a case and exchange with scourFoam.

Launched by `scour run` (scour/launch/run.py), never by hand:

    mpiexec --oversubscribe -n 1 /usr/bin/python3 -u yade_scripts/run_coupled.py -j N \
          : -n K scourFoam -case RUN/fluid [-parallel]

The case comes from the resolved JSON named by $SCOUR_CASE (YADE's argparse eats
command-line options). Output goes to $SCOUR_RUN_DIR/yade/. Wall time: seconds for
the test cases; the DEM dominates for beds (see docs/).
"""
import functools
import json
import math
import os
import sys
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import quick_import  # noqa: E402,F401  (before YADE: its start-up without IPython)
from yadeimport import O, FoamCoupling, initMPI  # noqa: E402  (YADE via yade-double)

CASE = json.load(open(os.environ["SCOUR_CASE"]))
OUT = os.path.join(os.environ["SCOUR_RUN_DIR"], "yade")
os.makedirs(OUT, exist_ok=True)

initMPI()                     # the one collective split YADE takes part in (colour 2)
from mpi4py import MPI        # noqa: E402  only after initMPI(): MPI is up already

import engines  # noqa: E402
from scour.core.atomic import remove_quietly, write_json  # noqa: E402  (repo root on path)
from scour.core import checkpoint_files  # noqa: E402
from scour.core import disk_full  # noqa: E402
from scour.core import lifeline  # noqa: E402

lifeline.die_with_parent()    # with mpiexec: a killed `scour run` leaves no DEM running
import scene    # noqa: E402

C = CASE["coupling"]
N = C["dem_steps_per_exchange"]
DOMAIN = CASE["domain"]
T0 = time.time()
SWEEP_EVERY_EXCHANGES = 5      # outlet removal / escape check of a sand bed
SCOUR_PROGRESS_EVERY_S = 30.0  # the progress line's max scour is recomputed this often
state = {"lost": set(), "traj": None, "t_coupling": 0.0}


def log(msg):
    print(f"[yade] {msg}", flush=True)


def say_disk_full(e):
    """One line the CLI turns into its message (launch/failures.py): the file that
    could not be written and the checkpoint a resume would start from."""
    if state.get("disk_full_said"):
        return
    state["disk_full_said"] = True
    ck = checkpoint_files.newest_resumable(os.path.join(OUT, "checkpoints"))
    log(f"ERROR {disk_full.LINE_MARK}{disk_full.path_of(e, OUT)}; {disk_full.mb_free(OUT)} "
        f"free; last complete checkpoint: {ck or 'none (no checkpoint written yet)'}")


def stops_on_full_disk(fn):
    """For the engine functions that write: a full disk is said in one line before
    the error ends the run (the MPI job is aborted in __main__)."""
    @functools.wraps(fn)
    def wrapped(*args, **kw):
        try:
            return fn(*args, **kw)
        except BaseException as e:
            if disk_full.is_enospc(e):
                say_disk_full(e)
            raise
    return wrapped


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


def inside_fluid(pos, margin=0.0):
    return all(DOMAIN["min_m"][k] - margin <= pos[k] <= DOMAIN["max_m"][k] + margin
               for k in range(3))


def guard():
    """On exchange iterations: un-couple grains that left the fluid box
    (a sand bed: erase those past the outlet, count the rest as lost).

    A grain within one diameter outside stays coupled: the fluid finds it
    nowhere and returns no force (MPI_PROC_NULL owner, protocol spec 3.4).
    """
    if state.get("idle") is not None:
        state["idle"].before_exchange()
    if state.get("bed") is not None:
        # A pass over every grain in Python: 3 us a grain, 7 % of the demo's wall
        # time when run every exchange. A grain that left the box meanwhile only
        # gets no fluid force for a few exchanges (protocol spec 3.4).
        if (O.iter // N) % SWEEP_EVERY_EXCHANGES == 0:
            fr = state.get("freezer")
            # only moving grains can have left: with a freezer its set of them
            state["bed"].sweep(log, ids=None if fr is None else list(fr.moving))
        return
    for b in list(fcp.getIdList()):
        pos = O.bodies[b].state.pos
        margin = 2.0 * O.bodies[b].shape.radius
        if not inside_fluid(pos, margin) and b not in state["lost"]:
            state["lost"].add(b)
            log(f"WARNING body {b} left the fluid domain at ({pos[0]:.6g}, {pos[1]:.6g}, "
                f"{pos[2]:.6g}) m at t = {O.time:.6g} s: removed from the coupling, "
                f"it gets no fluid force")
            fcp.eraseId(b)
    n = len(fcp.getIdList())
    if C["terminate_signal"] == "ten" and n == 10:
        raise RuntimeError("10 coupled grains would read as killMPI()'s terminate signal "
                           "in YADE 2023.02a; use coupling.terminate_signal = 'negative'")


@stops_on_full_disk
def monitor():
    """After the exchange: record the probe grains (single-sphere scenes)."""
    if state["traj"] is None:
        return
    t = O.time - state["t_coupling"]
    try:
        for b in state["probes"]:
            s = O.bodies[b].state
            state["traj"].write(f"{t!r},{b},{s.pos[0]!r},{s.pos[1]!r},{s.pos[2]!r},"
                                f"{s.vel[0]!r},{s.vel[1]!r},{s.vel[2]!r}\n")
    except OSError as e:
        e.filename = e.filename or state["traj"].name    # a file's write names no file
        raise


def progress():
    t = O.time - state["t_coupling"]
    end = CASE["run"]["end_time_s"]
    wall = time.time() - T0
    eta = max(wall / t * (end - t), 0.0) if t > 0 else float("nan")
    extra = ""
    if state.get("bed") is not None:
        c = state["bed"].counts()
        # the bed surface costs 0.3 s at 2.4e4 grains, seconds at 3.9e5: not on every
        # progress line, and never more than 2 % of the wall time
        every = max(SCOUR_PROGRESS_EVERY_S, 50.0 * state.get("scour_cost_s", 0.0))
        if time.time() - state.get("scour_at", -1e9) > every:
            t_s = time.time()
            state["scour_now"] = bed_scour_now()
            state["scour_at"] = time.time()
            state["scour_cost_s"] = state["scour_at"] - t_s
        extra = (f", grains in bed {c['grains_in_bed']}, removed {c['grains_removed']}, "
                 f"lost {c['grains_lost']}, max scour {state['scour_now']:.4g} m")
    log(f"progress t = {t:.5g} / {end:.5g} s, wall {wall:.1f} s, ETA {eta:.1f} s, "
        f"iter {O.iter}, coupled {len(fcp.getIdList())}{extra}")


def bed_scour_now():
    """Current maximum scour depth at the pile (m), from the grains' tops."""
    import numpy as np
    from postproc import bed as bed_mod
    pts = [(b.state.pos[0], b.state.pos[1], b.state.pos[2], b.shape.radius)
           for b in O.bodies if b is not None and hasattr(b.shape, "radius")]
    a = np.array(pts)
    return bed_mod.scour_depth_now(CASE, a[:, 0], a[:, 1], a[:, 2], a[:, 3])


@stops_on_full_disk
def checkpoint():
    """First engine of exchange iterations at the fluid's write times: save the DEM
    scene and the run's counters (atomically), so `scour run --resume` continues
    from here. First, so the contacts are saved before this iteration's contact
    law updates their history (a later save would apply that increment twice on
    resume). The fluid writes its fields at the same time (its write interval)."""
    every = state.get("checkpoint_every", 0)
    k = O.iter - state["iter0"]
    if every <= 0 or k <= 0 or k % every:
        return
    t = round((O.time - state["t_coupling"]) / C["dt_fluid_s"]) * C["dt_fluid_s"]
    d = os.path.join(OUT, "checkpoints")
    os.makedirs(d, exist_ok=True)
    name = f"{round(t, 6):g}"
    tmp = os.path.join(d, f".{name}.tmp{checkpoint_files.SCENE_EXT}")
    scene_path = os.path.join(d, name + checkpoint_files.SCENE_EXT)
    save_scene(tmp)
    os.replace(tmp, scene_path)
    b = state["bed"]
    try:
        write_json(os.path.join(d, f"{name}.json"), {
            "t_s": t, "iter": O.iter, "iter0": state["iter0"],
            "t_coupling": state["t_coupling"],
            "ids": list(fcp.getIdList()), "held": state.get("held", []),
            "release_iter": state.get("release_iter"), "sleep_iter": state.get("sleep_iter"),
            "initial": b.initial,
            "removed": b.removed, "lost": b.lost, "lost_ids": b.lost_ids,
            "asleep": sorted(state["freezer"].asleep) if state.get("freezer") else []})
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
    log(f"checkpoint t = {t:.5g} s -> yade/checkpoints/{name}{checkpoint_files.SCENE_EXT}")


def blowup_check():
    """Every exchange, first engine: stop on a non-finite or exploding grain
    (yade_scripts/blowup.py), naming it and the last good checkpoint."""
    try:
        state["blowup"].check()
    except Exception as e:
        ck = state["blowup"].last_checkpoint()
        log(f"ERROR {e}; last good checkpoint: "
            f"{ck or 'none (no checkpoint written yet)'}")
        raise


def resume_state():
    """The checkpoint named by $SCOUR_RESUME_T, or None (a fresh run)."""
    t = os.environ.get("SCOUR_RESUME_T")
    if not t:
        return None
    d = os.path.join(OUT, "checkpoints")
    meta = json.load(open(os.path.join(d, f"{t}.json")))
    scene = checkpoint_files.scene_file(d, t)
    if scene is None:
        raise RuntimeError(f"checkpoint {t} has no scene file in {d}")
    O.load(scene)
    return meta


def hold_contacts(dead):
    """While every grain is held (the spin-up) no contact can change: the contact
    loop and the collider are switched off, and on again at the release."""
    for e in O.engines:
        if e.label in ("contacts", "collider"):
            e.dead = dead


def release():
    """End of the spin-up: the grains move from here on."""
    hold_contacts(False)
    if state.get("freezer") is not None:
        state["freezer"].paused = False
    for b in state.pop("held", []):
        body = O.bodies[b]
        if body is not None:
            body.dynamic = True
            body.state.vel = (0, 0, 0)
            body.state.angVel = (0, 0, 0)
    log(f"spin-up over at t = {O.time - state['t_coupling']:.4g} s: grains released")
    import yade_timing
    # the clocks so far: `scour bench paper` measures the released stretch alone
    state["at_release"] = {"loop_wall_s": time.perf_counter() - state["t_loop"],
                           "iter": O.iter, "exchange": (O.iter - state["iter0"]) // N,
                           "time_s": O.time - state["t_coupling"],
                           "grains": state["bed"].in_bed() if state.get("bed") else None,
                           "engines": yade_timing.engines()}
    if CASE["scene"].get("sleep_at_release") and state.get("freezer") is not None:
        delay = float(CASE["scene"].get("sleep_delay_s", 0.0))
        if delay > 0:
            schedule_sleep(O.iter + N * int(math.ceil(delay / C["dt_fluid_s"])))
        else:
            state["freezer"].fall_asleep_at_release()


def schedule_sleep(at_iter):
    """scene.sleep_delay_s: the bed falls asleep on exchange iteration at_iter."""
    from yadeimport import PyRunner
    state["sleep_iter"] = at_iter
    O.engines = O.engines + [PyRunner(command="sleep_bed()", firstIterRun=at_iter,
                                      iterPeriod=10 ** 9, label="sleep_bed")]
    log(f"sleeping: the bed falls asleep at iteration {at_iter} "
        f"({CASE['scene']['sleep_delay_s']:g} s after the release)")


def sleep_bed():
    if state.pop("sleep_iter", None) is not None:
        state["freezer"].fall_asleep_at_release()


def start_freezing():
    """Deep grains (frozen by sand_bed.add_bed, or in the checkpoint) skip the
    integrator and, with the collider's mask, every frozen-frozen contact; they
    are woken as the surface comes down (yade_scripts/freezing.py)."""
    import freezing
    import sand_bed
    from yadeimport import PyRunner
    collider = next(e for e in O.engines if e.label == "collider")
    sand_bed.exclude_frozen_pairs(collider)
    resumed = state.get("resumed") or {}
    state["freezer"] = freezing.Freezer(CASE, collider, log,
                                        asleep_ids=resumed.get("asleep"))
    # no grain wakes while the spin-up holds the bed (its contacts are off)
    state["freezer"].paused = bool(state.get("held"))
    # The integrator stays on while the spin-up holds the bed, although nothing
    # moves: switched off (to save its pass over every body), the bed changed at the
    # release (measured on scour-paper-tiny: the bed change within the sleep radius
    # doubled, 0.12 -> 0.24 mm rms, the deposition 0.30 -> 0.60 mm; on the paper bed
    # a 0.5 mm heave after the release). Likely cause, not proven: the forces
    # FoamCoupling adds every step are only synced by the integrator
    every = N * freezing.WAKE_EVERY_EXCHANGES
    if state["freezer"].wake_force > 0:
        # the sleepers' contact forces just ahead of the fluid's, on the same
        # iterations as the check: their difference is the hydrodynamic force
        k = next(i for i, e in enumerate(O.engines) if e.label == "foam")
        O.engines = O.engines[:k] + [PyRunner(command="state['freezer'].before_fluid()",
                                              iterPeriod=every, initRun=False,
                                              label="before_fluid")] + O.engines[k:]
    O.engines = O.engines + [PyRunner(command="state['freezer'].check()", iterPeriod=every,
                                      initRun=False, label="wake")]
    log(f"freezing: {len(state['freezer'].frozen)} grains frozen, checked for waking "
        f"every {freezing.WAKE_EVERY_EXCHANGES} exchanges")


@stops_on_full_disk
def snapshot():
    """Every run.write_interval_s: the bed's grains, the grain balance."""
    # label by the exchange the grains belong to (the run's last DEM step is one
    # past the final exchange)
    t = round((O.time - state["t_coupling"]) / C["dt_fluid_s"]) * C["dt_fluid_s"]
    name = state["bed"].snapshot(t)
    c = state["bed"].counts()
    log(f"snapshot t = {t:.5g} s -> yade/grains/{name}: in bed {c['grains_in_bed']}, "
        f"removed {c['grains_removed']}, lost {c['grains_lost']} (initial "
        f"{c['grains_initial']}, {'balanced' if c['balanced'] else 'NOT BALANCED'})")
    write_json(os.path.join(OUT, "grain_balance.json"), c)
    try:   # the bed surface of this snapshot, for users watching the run
        from postproc import bed as bed_mod
        bed_mod.export_bed(os.environ["SCOUR_RUN_DIR"], formats="csv", times="last",
                           history=False)    # the whole history at the end
    except Exception as e:  # post-processing must not stop the run, but a full disk does
        if disk_full.is_enospc(e):
            raise
        log(f"WARNING bed export at t = {t:.5g} s failed: {e}")


def main():
    global fcp
    O.reset()
    resumed = resume_state()
    state["resumed"] = resumed
    if resumed is not None:
        ids = resumed["ids"]
        log(f"resumed from checkpoint {os.environ['SCOUR_RESUME_T']}: "
            f"t = {resumed['t_s']:.6g} s, iteration {resumed['iter']}, {len(ids)} coupled")
    else:
        ids = scene.build(CASE, log)
    O.dt = CASE["derived"]["dt_dem_s"]
    log(f"scene {CASE['scene']['kind']}: {len(ids)} coupled grains, dt_dem = {O.dt:.6g} s, "
        f"{N} DEM steps per exchange, {O.numThreads} OpenMP thread(s)")

    settle = CASE["scene"]["settle_time_s"]
    if settle > 0 and resumed is None:
        # DEM only; the fluid waits for the first exchange meanwhile.
        O.engines = engines.dem_engines(CASE)
        # Settle under the submerged weight, so coupling starts in equilibrium.
        rho_f = CASE["fluid"]["rho_kg_m3"]
        rho_p = CASE["grains"]["rho_kg_m3"]
        rho_yade = rho_p + C["added_mass_coefficient"] * rho_f
        g = CASE["run"]["gravity_m_s2"]
        O.engines[-1].gravity = tuple(gk * (rho_p - rho_f) / rho_yade for gk in g)
        # A whole number of exchange intervals keeps O.iter % N == 0 aligned.
        O.run(N * int(math.ceil(settle / O.dt / N)), True)
        log(f"settled for {O.time:.4g} s (DEM only)")
        for b in ids:
            O.bodies[b].state.vel = (0, 0, 0)
            O.bodies[b].state.angVel = (0, 0, 0)

    fcp = FoamCoupling(label="foam")
    fcp.getRank()
    fcp.setNumParticles(len(ids))
    fcp.setIdList(ids)
    fcp.isGaussianInterp = (C["force_exchange"] == "gaussianSum")
    if C.get("yade_idle_sleep_fraction", 0.0) > 0:
        import idle_sleep
        state["idle"] = idle_sleep.YadeIdleSleep(C["yade_idle_sleep_fraction"], fcp)
    O.engines = engines.coupled_engines(CASE, fcp, "guard()", "monitor()",
                                        CASE["run"]["progress_interval_s"])
    if CASE["scene"]["kind"] == "sand_bed":
        import bed_accounting
        from yadeimport import PyRunner
        state["bed"] = bed_accounting.BedAccount(CASE, OUT, fcp)
        if resumed is not None:
            b = state["bed"]
            b.initial, b.removed, b.lost = resumed["initial"], resumed["removed"], resumed["lost"]
            b.lost_ids = resumed["lost_ids"]
        every = N * max(1, int(round(CASE["run"]["write_interval_s"] / C["dt_fluid_s"])))
        O.engines = O.engines + [PyRunner(command="snapshot()", iterPeriod=every,
                                          initRun=True, label="snapshot")]
        spin = CASE["scene"]["spinup_time_s"]
        if resumed is not None:
            if resumed.get("held") and resumed["release_iter"] >= O.iter:
                state["held"], state["release_iter"] = resumed["held"], resumed["release_iter"]
                hold_contacts(True)
                O.engines = O.engines + [PyRunner(command="release()",
                                                  firstIterRun=resumed["release_iter"],
                                                  iterPeriod=10 ** 9, label="release")]
        elif spin > 0:
            # Hold the grains while the current develops over the bed; release
            # them on an exchange iteration.
            held = [b for b in ids if O.bodies[b].dynamic]
            for b in held:
                O.bodies[b].dynamic = False
            state["held"] = held
            hold_contacts(True)
            at = O.iter + N * int(math.ceil(spin / C["dt_fluid_s"]))
            state["release_iter"] = at
            O.engines = O.engines + [PyRunner(command="release()", firstIterRun=at,
                                              iterPeriod=10 ** 9, label="release")]
            log(f"spin-up: {len(held)} grains held fixed for {spin:g} s (to iteration {at})")
        if CASE["scene"]["frozen_depth_m"] > 0 or CASE["scene"].get("sleep_move_d50", 0) > 0:
            start_freezing()
            if resumed is not None and (resumed.get("sleep_iter") or -1) >= O.iter:
                schedule_sleep(resumed["sleep_iter"])
        elif CASE["scene"].get("fixed_base_m", 0.0) > 0:
            import sand_bed     # no contacts among the fixed base's grains
            sand_bed.exclude_frozen_pairs(next(e for e in O.engines if e.label == "collider"))
    state["t_coupling"] = resumed["t_coupling"] if resumed else O.time
    state["iter0"] = resumed["iter0"] if resumed else O.iter
    every_write = max(1, int(round(CASE["run"]["write_interval_s"] / C["dt_fluid_s"])))
    state["checkpoint_every"] = N * every_write if CASE["run"]["checkpoints"] else 0
    if state["checkpoint_every"] and state.get("bed") is not None:
        from yadeimport import PyRunner
        O.engines = [PyRunner(command="checkpoint()", iterPeriod=state["checkpoint_every"],
                              initRun=False, label="checkpoint")] + O.engines
    import blowup
    from yadeimport import PyRunner
    state["blowup"] = blowup.BlowupGuard(CASE, fcp, OUT, state["t_coupling"])
    # first of all on exchange iterations: a blown-up state is never checkpointed
    O.engines = [PyRunner(command="blowup_check()", iterPeriod=N, initRun=True,
                          label="blowup")] + O.engines
    state["probes"] = ids[:1] if CASE["scene"]["kind"] != "floor_layer" else []
    if state["probes"]:
        state["traj"] = open(os.path.join(OUT, "trajectory.csv"), "w", buffering=1)
        state["traj"].write("t_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n")

    # Exchanges at iterations 0, N, ..., n N: the last one hands the fluid the
    # final grain state (it writes the per-grain forces at the end time).
    n_steps = int(round(CASE["run"]["end_time_s"] / C["dt_fluid_s"]))
    n_exchanges = n_steps + 1
    # Engine timing (yade.timing) of the coupled loop, for `scour bench profile`
    O.timingEnabled = True
    state["t_loop"] = time.perf_counter()
    O.run(state["iter0"] + n_steps * N + 1 - O.iter, True)
    import yade_timing
    yade_timing.write(os.path.join(OUT, "timing.json"), time.perf_counter() - state["t_loop"],
                      time.time() - T0, at_release=state.get("at_release"),
                      slept_s=state["idle"].slept_s if state.get("idle") else 0.0)
    progress()
    if state["traj"] is not None:
        state["traj"].close()
    if state.get("bed") is not None:
        state["bed"].sweep(log)        # the last grains past the outlet, before counting
        snapshot()
        write_json(os.path.join(OUT, "grain_balance.json"), state["bed"].counts())
    final = {"iterations": O.iter, "exchanges": n_exchanges, "lost_bodies": sorted(state["lost"]),
             "foam_dt_s": fcp.foamDeltaT, "exchange_interval": fcp.dataExchangeInterval,
             "wall_s": time.time() - T0,
             "freezing": state["freezer"].counts() if state.get("freezer") else None,
             "grains": [{"id": b, "pos": list(O.bodies[b].state.pos),
                         "vel": list(O.bodies[b].state.vel)} for b in ids
                        if CASE["scene"]["kind"] != "sand_bed"]}
    write_json(os.path.join(OUT, "final.json"), final)
    log(f"done: {n_exchanges} exchanges, interval {fcp.dataExchangeInterval}, "
        f"wall {final['wall_s']:.1f} s")
    return fcp


if __name__ == "__main__":
    try:
        fc = main()
    except BaseException as e:
        traceback.print_exc()
        if disk_full.is_enospc(e):
            say_disk_full(e)
        log("ERROR: the YADE side failed; aborting the MPI job so the fluid does not wait")
        sys.stdout.flush()
        MPI.COMM_WORLD.Abort(3)
    if C["terminate_signal"] == "ten":
        fc.killMPI()                      # broadcasts 10, then MPI_Finalize
    else:
        import numpy as np
        MPI.COMM_WORLD.Bcast(np.array([-1], dtype=np.intc), root=0)
        MPI.Finalize()
    log("finalised")
