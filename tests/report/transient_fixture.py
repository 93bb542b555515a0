#!/usr/bin/python3
"""Writes a synthetic focused_impact sweep for the report test, in the real formats: run folders
(manifest.json, gauges.csv, probes.csv, series.csv, snapshots.h5 laid out as
solvers/core/output/snapshot_writer.hpp says) below runs/<scene>/<solver>/dx<dx>/ as
solvers/runner/sweep_plan.hpp lays them out, and metrics.json with the keys of
solvers/runner/metrics_json.cpp. No solver is involved; every number is set here:
- gauges: the theory CSV (theory/focused_impact.csv, written before by `twinflume theory`)
  scaled by 1 + eps and delayed per run;
- probes: a Gaussian impact pulse of PEAK_PA at PEAK_T on FP1 (half that on FP2) and a suction
  dip of SUCTION_PA at SUCTION_T on BP1;
- snapshots: water from the bed up to the still level plus a Gaussian crest running at CREST_C
  to reach the focus x_f at t_f, with, from BREAK_T on, an air pocket under the crest's front
  (an ellipse AIR_HALF_HEIGHT high): resolved (more than 2 dx of air) at dx 0.04 m, not at 0.1 m;
  SPH as particles on a lattice, PFEM as the Delaunay triangles of lattice and wall nodes with
  the long ones (air, box) dropped;
- PFEM dx 0.1 is unstable (its folder holds what an unstable run leaves), so it must never be
  plotted;
- the per-gauge and per-probe records carry invented measure names (not the runner's), to show
  that the report renders any field metrics.json holds, the gauges also the runner's nrmse and
  max_error, for the accuracy-against-cost chart, and the probes the runner's impact measures
  (solvers/core/metrics/pressure_impact.hpp) of the pulses written here, which the report's
  probe table shows.
- a second scene, the variant focused_impact_shifting.toml beside SCENE_TOML, with one SPH run,
  for the probes drawn across the scenes, and one unfinished at dx 0.02 m (its folder holds what
  a paused run leaves: .part files, a manifest that says running), which a `--measure-only` sweep
  lists with how far it got (UNFINISHED_T) and must never be plotted.
Usage: transient_fixture.py SCENE_TOML SWEEP_DIR (SWEEP_DIR/theory/<scene>.csv must exist)"""
import csv
import hashlib
import json
import os
import sys
import tomllib

import h5py
import numpy as np
from matplotlib.tri import Triangulation

PEAK_T, PEAK_PA, PULSE_S = 18.74, 3000.0, 0.02
SUCTION_T, SUCTION_PA = 18.95, -800.0
PROBE_SCALE = {"FP1": 1.0, "FP2": 0.5, "BP1": 0.6, "BP2": 0.3}  # of PEAK_PA; BP1 also has the suction dip
EVENT_HALF_S = 0.78  # the event window's half width, half a peak period
BREAK_T = 18.69
CREST_A, CREST_SIGMA, CREST_C = 0.2, 0.5, 1.2  # m, m, m/s
AIR_HALF_WIDTH, AIR_HALF_HEIGHT = 0.25, 0.09    # m: 0.18 m of air, > 2 dx at 0.04, < 2 dx at 0.1
SNAPSHOT_TIMES = [15.0, 16.0, 17.0, 18.0, 18.69, 18.74, 18.77, 18.82, 19.0]
RUNS = [("sph", 0.1, "completed"), ("sph", 0.04, "completed"), ("pfem", 0.1, "unstable"), ("pfem", 0.04, "completed")]
# The variant beside the scene (focused_impact_shifting.toml extends focused_impact.toml): one SPH
# run at 0.04 m, so the page draws the probes of both scenes together at 0.04 m, and one unfinished.
VARIANT, VARIANT_RUNS = "focused_impact_shifting", [("sph", 0.04, "completed"), ("sph", 0.02, "unfinished")]
UNFINISHED_T = 9.5  # s: where the unfinished run's manifest was last written


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return rows[0], data


def write_csv(path, names, columns):
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in np.column_stack(columns):
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")


def crest_x(scene, t):
    return scene["paddle"]["x_focus"] + CREST_C * (t - scene["paddle"]["t_focus"])


def water(scene, dx, t):
    """Lattice points of the water at time t: from the bed to the surface, minus the air pocket."""
    bed = np.array(scene["flume"]["bathymetry"])
    level = scene["flume"]["still_water_level"]
    xc = crest_x(scene, t)
    x, y = np.meshgrid(np.arange(dx / 2, bed[-1, 0], dx), np.arange(dx / 2, level + 2 * CREST_A, dx))
    x, y = x.ravel(), y.ravel()
    surface = level + CREST_A * np.exp(-((x - xc) / CREST_SIGMA) ** 2)
    keep = (y > np.interp(x, bed[:, 0], bed[:, 1]) + dx / 2) & (y < surface)
    for o in scene.get("obstacle", []):
        v = np.array(o["vertices"])
        keep &= ~((x > v[:, 0].min() - dx / 2) & (x < v[:, 0].max() + dx / 2) &
                  (y > v[:, 1].min() - dx / 2) & (y < v[:, 1].max() + dx / 2))
    if t >= BREAK_T - 1e-9:
        keep &= ((x - xc - 0.15) / AIR_HALF_WIDTH) ** 2 + ((y - level - 0.02) / AIR_HALF_HEIGHT) ** 2 > 1
    return x[keep], y[keep], xc, level


def write_snapshots(path, scene, solver, dx):
    with h5py.File(path, "w") as f:
        for k, t in enumerate(SNAPSHOT_TIMES):
            x, y, xc, level = water(scene, dx, t)
            vx = CREST_C * CREST_A / 0.7 * np.exp(-((x - xc) / CREST_SIGMA) ** 2)
            fields = {"velocity": np.column_stack([vx, 0 * vx]), "pressure": 1000 * 9.81 * np.maximum(level - y, 0)}
            g = f.create_group(f"snapshot_{k:06d}")
            g.attrs["time"] = t
            if solver == "pfem":  # wall nodes on the bed, then the mesh of fluid and wet wall nodes
                bed = np.array(scene["flume"]["bathymetry"])
                bx = np.arange(0, bed[-1, 0], dx)
                x = np.concatenate([x, bx])
                y = np.concatenate([y, np.interp(bx, bed[:, 0], bed[:, 1])])
                fields = {"velocity": np.vstack([fields["velocity"], np.zeros((len(bx), 2))]),
                          "pressure": np.concatenate([fields["pressure"], np.zeros(len(bx))])}
                tri = Triangulation(x, y).triangles
                tx, ty = x[tri], y[tri]
                edge = np.max(np.hypot(tx - np.roll(tx, 1, axis=1), ty - np.roll(ty, 1, axis=1)), axis=1)
                g["triangles"] = tri[edge < 1.6 * dx].astype(np.int32)
            g["x"], g["y"], g["z"] = x, y, np.zeros_like(x)
            for name, values in fields.items():
                g[name] = values


def write_run(run_dir, scene_file, scene, solver, dx, status, theory):
    os.makedirs(run_dir, exist_ok=True)
    t_end = {"unstable": 17.2, "unfinished": UNFINISHED_T}.get(status, scene["time"]["end"])
    part = ".part" if status == "unfinished" else ""  # the CSV files of a run not ended
    names, data = theory
    t = data[:, 0]
    keep = t <= t_end
    eps, lag = distortion(solver, dx)
    cols = [t[keep]] + [np.nan_to_num(np.interp(t[keep] - lag, t, data[:, i])) * (1 + eps)
                        for i in range(1, len(names))]
    write_csv(os.path.join(run_dir, "gauges.csv" + part), names, cols)
    probes = [p["name"] for p in scene["probe"]]
    tp = np.arange(0, t_end + 1e-9, 1.0 / scene["output"]["probe_hz"])
    pulse = np.exp(-((tp - PEAK_T - lag) / PULSE_S) ** 2)
    dip = np.exp(-((tp - SUCTION_T - lag) / (4 * PULSE_S)) ** 2)
    shapes = {p: PROBE_SCALE[p] * PEAK_PA * pulse + (SUCTION_PA * dip if p == "BP1" else 0) for p in probes}
    write_csv(os.path.join(run_dir, "probes.csv" + part), ["time_s"] + probes, [tp] + [shapes[p] for p in probes])
    ts = np.arange(0, t_end + 1e-9, 1.0 / scene["output"]["series_hz"])
    speed = 0.3 + 0.5 * np.exp(-((ts - 18.8) / 0.3) ** 2)
    write_csv(os.path.join(run_dir, "series.csv" + part),
              ["time_s", "dt_s", "fluid_amount", "kinetic_J", "potential_J", "front_x_m", "max_speed_mps"],
              [ts, 0 * ts + 1e-3, 0 * ts + 13.65, 10 * speed, 0 * ts + 4.7e4, 0 * ts + 23.0, speed])
    if status == "completed":
        write_snapshots(os.path.join(run_dir, "snapshots.h5"), scene, solver, dx)
    reason = {"completed": "", "unstable": "fluid area drift 6.1 % above 5 %",
              "unfinished": "not measured (--measure-only): killed or paused at its restart's t = 9.5 s"}[status]
    manifest = {"status": "running" if status == "unfinished" else status, "reason": reason,
                "failure_time_s": t_end if status == "unstable" else None, "solver": solver,
                "scene": scene_file, "dx": dx, "n_fluid": int(13.65 / dx ** 2), "n_wall": int(60 / dx),
                "steps": int(t_end / 1e-3), "sim_time_s": t_end, "time_start_s": scene["time"]["start"],
                "time_end_s": scene["time"]["end"], "wall_s": 4.0 / dx, "cpu_s": 3.9 / dx, "threads": 1}
    with open(os.path.join(run_dir, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1)
    return manifest


def distortion(solver, dx):
    """(eps, lag): a run's gauges are the theory scaled by 1 + eps and delayed by lag (s), its
    probe pulses delayed by lag."""
    return (-0.5 * dx, 0.2 * dx) if solver == "sph" else (-0.3 * dx, 0.4 * dx)


def probe_record(name, solver, dx):
    """The runner's measures of the pulse write_run gives this probe: the Gaussian's peak, its
    integral PEAK * PULSE_S * sqrt(pi) as the impulse, and as suction BP1's dip (the others stay
    above zero: their lowest value is the pulse's tail at the window's start)."""
    lag = distortion(solver, dx)[1]
    t_peak = PEAK_T + lag
    peak = PROBE_SCALE[name] * PEAK_PA
    suction = (SUCTION_PA, SUCTION_T + lag) if name == "BP1" else (0.0, t_peak - EVENT_HALF_S)
    return {"probe": name, "reached": True, "p_max_pa": peak, "t_p_max_s": t_peak, "p_min_pa": suction[0],
            "t_p_min_s": suction[1], "impulse_pa_s": peak * PULSE_S * np.sqrt(np.pi),
            "event_window_s": [t_peak - EVENT_HALF_S, t_peak + EVENT_HALF_S], "test_peak_error": 0.1 * dx}


def run_record(sweep, run_dir, name, scene, scene_file, solver, dx, m):
    done = m["status"] == "completed"
    wall = m["wall_s"]
    return {
        "scene": name, "solver": solver, "dx": dx, "run_dir": os.path.relpath(run_dir, sweep),
        "status": "unfinished" if m["status"] == "running" else m["status"], "reason": m["reason"], "reused": False,
        "failure_time_s": m["failure_time_s"],
        "n_fluid": m["n_fluid"], "n_wall": m["n_wall"], "steps": m["steps"], "sim_time_s": m["sim_time_s"],
        "time_start_s": m["time_start_s"], "time_end_s": m["time_end_s"],
        "wall_s": wall, "cpu_s": m["cpu_s"], "threads": 1, "peak_rss_mb": 50.0,
        "throughput": {"points_steps_per_s": (m["n_fluid"] + m["n_wall"]) * m["steps"] / wall,
                       "steps_per_s": m["steps"] / wall, "sim_s_per_wall_s": m["sim_time_s"] / wall},
        "fluid_amount_drift": 1e-4 if done else 0.061 if m["status"] == "unstable" else None,
        "provenance": {"commit": "synthetic", "host": "test", "started_utc": "2026-01-01T00:00:00Z",
                       "finished_utc": "2026-01-01T00:01:00Z", "twinflume_version": "test",
                       "scene_sha256": hashlib.sha256(open(scene_file, "rb").read()).hexdigest(), "threads": 1},
        # invented measure names (the report must show whatever fields these records hold) beside
        # two of the runner's, which the accuracy-against-cost chart plots
        "gauges": [{"gauge": g["name"], "x_m": g["x"], "test_crest_error": -0.5 * dx, "test_arrival_lag_s": 0.2 * dx,
                    "nrmse": 0.5 * dx, "max_error": -dx}
                   for g in scene["gauge"]] if done else [],
        "probes": [probe_record(p["name"], solver, dx) for p in scene["probe"]] if done else [],
        "height_decay": None,
    }


def main(scene_file, sweep):
    with open(scene_file, "rb") as f:
        scene = tomllib.load(f)
    theory = read_csv(os.path.join(sweep, "theory", "focused_impact.csv"))
    variant_file = os.path.join(os.path.dirname(scene_file), VARIANT + ".toml")
    runs = []
    for name, file, plan in (("focused_impact", scene_file, RUNS), (VARIANT, variant_file, VARIANT_RUNS)):
        for solver, dx, status in plan:
            run_dir = os.path.join(sweep, "runs", name, solver, f"dx{dx:g}")
            m = write_run(run_dir, file, scene, solver, dx, status, theory)
            runs.append(run_record(sweep, run_dir, name, scene, file, solver, dx, m))
            if name == VARIANT and status == "completed":  # made as a branch of the scene's run
                runs[-1]["provenance"]["branched_from"] = {"scene": scene_file, "time_s": 18.0, "commit": "abcdef0123"}
    metrics = {
        "benchmark": "focused_impact (synthetic test data, no solver)", "benchmark_dir": os.path.dirname(scene_file),
        "resolution_set": "custom", "jobs": 1, "threads_per_job": 1, "sweep_wall_s": 42.0,
        "generated_utc": "2026-01-01T00:02:00Z", "commit": "synthetic", "host": "test", "hardware_threads": 2,
        "scenes": {"focused_impact": {
            "name": scene["scene"]["name"], "file": scene_file, "description": scene["scene"]["description"],
            "assumed": scene.get("assumed", {}), "theory_csv": os.path.join("theory", "focused_impact.csv"),
            "gauges": [{"name": g["name"], "x_m": g["x"]} for g in scene["gauge"]], "reference": None},
            VARIANT: {"name": VARIANT, "file": variant_file, "description": "the variant, SPH only",
                      "assumed": {}, "theory_csv": os.path.join("theory", "focused_impact.csv"),
                      "gauges": [{"name": g["name"], "x_m": g["x"]} for g in scene["gauge"]], "reference": None}},
        "runs": runs, "convergence": []}
    with open(os.path.join(sweep, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=1)
    print(f"wrote a synthetic focused_impact sweep into {sweep}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
