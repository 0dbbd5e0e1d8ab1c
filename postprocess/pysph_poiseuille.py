#!/usr/bin/python3
"""PySPH's own Poiseuille example beside this project's solver on the identical case.

Runs, in one invocation and on the same threads:
  1. PySPH's examples/poiseuille.py as shipped (Debian python3-pysph: transport-velocity SPH,
     60 particles across, Re = 0.0125, to t = 100), with --openmp;
  2. rbc-study's Poiseuille scene on the identical physical case (gap 1, period 0.4, nu = 0.01,
     rho = 1, F = 1e-5, c = 10 U_max = 1.25e-3, 60 particles across, to t = 100), with its default
     numerics and explicit viscosity at the viscous bound 0.125 h^2/nu; with dual time stepping
     (--set time_stepping=dual: its advection step 0.25 h^2/nu, which here, where the acoustic bound
     is a thousand times larger, is one acoustic sub-step per advection step); and with
     Crank-Nicolson viscosity;
and prints each whole command's wall time, each L2 error of the fluid particles' u against the
startup series at the final time (normalised by U_max = F l^2 / (8 nu), docs/physics.md section 2), and
the wall-time ratios. The series here is the one of reference_fem/startup_flow.h, checked against
the values rbc-study writes (u_exact in its results.h5) before it is used.

    /usr/bin/python3 postprocess/pysph_poiseuille.py [--rbc-study build/bin/rbc-study]
        [--output results/pysph-poiseuille] [--threads 2] [--time-step-factor 0.1]

Writes OUTPUT/comparison.json and leaves both programs' outputs under OUTPUT. Needs the Debian
packages python3-pysph, python3-h5py and python3-numpy (scripts/install-dependencies.sh --pysph).
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np

# The case of PySPH's poiseuille.py: d = 0.5, Ly = 2d, Lx = 0.4 Ly, nu = 0.01, Re = 0.0125,
# Vmax = nu Re / (2 d), c0 = 10 Vmax, fx = 2 nu Vmax / d^2, dx = 1/60, h = dx, tf = 100.
GAP, PERIOD, NU, RHO = 1.0, 0.4, 0.01, 1.0
U_MAX = NU * 0.0125 / GAP
SOUND_SPEED = 10.0 * U_MAX
BODY_FORCE = 2.0 * NU * U_MAX / (0.5 * GAP) ** 2
ACROSS, END_TIME = 60, 100.0


def poiseuille_series(y, t):
    """u(y,t) = F/(2 nu) y (l - y) - sum_n 4 F l^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / l)
    exp(-(2n+1)^2 pi^2 nu t / l^2), summed until a term is below 1e-14 U_max."""
    y = np.asarray(y, dtype=float)
    u = BODY_FORCE / (2.0 * NU) * y * (GAP - y)
    n = 0
    while True:
        k = 2 * n + 1
        amplitude = 4.0 * BODY_FORCE * GAP ** 2 / (NU * math.pi ** 3 * k ** 3)
        decay = math.exp(-k * k * math.pi ** 2 * NU * t / GAP ** 2)
        if amplitude * decay < 1e-14 * U_MAX:
            return u
        u -= amplitude * decay * np.sin(k * math.pi * y / GAP)
        n += 1


def l2_error(u, u_exact):
    return float(np.sqrt(np.mean((np.asarray(u) - np.asarray(u_exact)) ** 2)) / U_MAX)


def timed(command, log_path, env=None):
    start = time.perf_counter()
    with open(log_path, "w") as log:
        result = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT, env=env)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit("pysph_poiseuille: '%s' failed with exit code %d; see %s" % (" ".join(command), result.returncode, log_path))
    return elapsed


def run_pysph(output, threads):
    try:
        import pysph.examples.poiseuille as example
        from pysph.solver.utils import get_files, load
    except ImportError:
        sys.exit("pysph_poiseuille: PySPH is not installed; install the Debian package python3-pysph "
                 "(bash scripts/install-dependencies.sh --pysph) and run with /usr/bin/python3")
    folder = os.path.join(output, "pysph")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    wall = timed([sys.executable, example.__file__, "--openmp", "-d", folder], os.path.join(output, "pysph.log"), env)
    last = get_files(folder, "poiseuille")[-1]
    data = load(last)
    fluid = data["arrays"]["fluid"]
    real = fluid.tag == 0  # without the periodic ghost copies
    t = float(data["solver_data"]["t"])
    u_exact = poiseuille_series(fluid.y[real], t)
    return {"program": "PySPH %s examples/poiseuille.py (transport velocity, --openmp)" % pysph_version(),
            "wall_time_s": wall, "time": t, "fluid_particles": int(real.sum()),
            "L2": l2_error(fluid.u[real], u_exact), "output": last}


def pysph_version():
    import pysph
    return getattr(pysph, "__version__", "")


def run_rbc_study(executable, output, threads, name, extra):
    folder = os.path.join(output, name)
    command = [executable, "run", "poiseuille-convergence", "--output", folder, "--threads", str(threads),
               "--set", "resolutions=%d" % ACROSS, "--set", "times=%g" % END_TIME,
               "--set", "channel_width=%r" % GAP, "--set", "channel_length=%r" % PERIOD,
               "--set", "kinematic_viscosity=%r" % NU, "--set", "density=%r" % RHO,
               "--set", "sound_speed=%r" % SOUND_SPEED, "--set", "body_force=%r" % BODY_FORCE,
               "--set", "snapshots=false", "--no-plots"] + extra
    wall = timed(command, os.path.join(output, name + ".log"))
    with open(os.path.join(folder, "summary.json")) as f:
        run = json.load(f)["runs"][0]
    # The series above against rbc-study's own (reference_fem/startup_flow.h) at its particles.
    with h5py.File(os.path.join(folder, "results.h5"), "r") as h5:
        group = h5["poiseuille"]["n%03d" % ACROSS]
        last = max((k for k in group.keys() if k[0] == "t" and k[1:].isdigit()), key=lambda k: int(k[1:]))
        y, u_sph, u_exact = (np.array(group[last][k]) for k in ("y", "u_sph", "u_exact"))
        t = float(group[last].attrs["time_s"])
    mismatch = float(np.max(np.abs(poiseuille_series(y, t) - u_exact)) / U_MAX)
    if mismatch > 1e-12:
        sys.exit("pysph_poiseuille: the script's series differs from rbc-study's by %g U_max" % mismatch)
    return {"program": "rbc-study poiseuille-convergence " + " ".join(extra), "wall_time_s": wall,
            "stepping_wall_time_s": run["wall_time_s"], "time": t, "steps": run["steps"],
            "time_step_s": run["time_step_s"], "fluid_particles": run["fluid_particles"],
            "L2": l2_error(u_sph, u_exact), "L2_reported": run["errors"][-1]["L2"], "series_check": mismatch}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rbc-study", default="build/bin/rbc-study")
    parser.add_argument("--output", default="results/pysph-poiseuille")
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--time-step-factor", type=float, default=0.1,
                        help="Crank-Nicolson run: the time step as a fraction of the acoustic bound 0.25 h/c")
    args = parser.parse_args()
    if not os.access(args.rbc_study, os.X_OK):
        sys.exit("pysph_poiseuille: --rbc-study %s is not an executable (build first)" % args.rbc_study)
    if not args.threads or args.threads < 1:
        sys.exit("pysph_poiseuille: --threads must be >= 1")
    if not (0.0 < args.time_step_factor <= 10.0):
        sys.exit("pysph_poiseuille: --time-step-factor must be in (0, 10]")
    os.makedirs(args.output, exist_ok=True)

    pysph = run_pysph(args.output, args.threads)
    explicit = run_rbc_study(args.rbc_study, args.output, args.threads, "rbc-explicit", [])
    # Dual time stepping (as SPHinXsys): the advection step 0.25 h^2/nu is shorter than the acoustic
    # bound 0.25 h/c here, so every step is one advection step of twice the explicit bound.
    dual = run_rbc_study(args.rbc_study, args.output, args.threads, "rbc-dual", ["--set", "time_stepping=dual"])
    implicit = run_rbc_study(args.rbc_study, args.output, args.threads, "rbc-crank-nicolson",
                             ["--set", "viscous_integration=crank_nicolson",
                              "--set", "time_step_factor=%g" % args.time_step_factor])
    result = {"case": {"gap": GAP, "period": PERIOD, "nu": NU, "rho": RHO, "body_force": BODY_FORCE,
                       "sound_speed": SOUND_SPEED, "U_max": U_MAX, "particles_across": ACROSS, "end_time": END_TIME},
              "threads": args.threads, "pysph": pysph, "rbc_explicit": explicit,
              "rbc_dual": dual, "rbc_crank_nicolson": implicit,
              "ratio_pysph_over_rbc_explicit": pysph["wall_time_s"] / explicit["wall_time_s"],
              "ratio_pysph_over_rbc_dual": pysph["wall_time_s"] / dual["wall_time_s"],
              "ratio_pysph_over_rbc_crank_nicolson": pysph["wall_time_s"] / implicit["wall_time_s"]}
    with open(os.path.join(args.output, "comparison.json"), "w") as f:
        json.dump(result, f, indent=2)

    print("Poiseuille startup, 60 across, Re 0.0125, t = %g, %d threads (whole commands' wall time)" % (END_TIME, args.threads))
    for key in ("pysph", "rbc_explicit", "rbc_dual", "rbc_crank_nicolson"):
        r = result[key]
        print("  %-62s %8.1f s   L2 %.3e at t = %g" % (r["program"][:62], r["wall_time_s"], r["L2"], r["time"]))
    print("  PySPH / rbc-study: %.1fx (explicit), %.1fx (dual time stepping), %.1fx (Crank-Nicolson)" % (
        result["ratio_pysph_over_rbc_explicit"], result["ratio_pysph_over_rbc_dual"],
        result["ratio_pysph_over_rbc_crank_nicolson"]))
    print("results in %s: comparison.json, pysph/, rbc-*/" % args.output)


if __name__ == "__main__":
    main()
