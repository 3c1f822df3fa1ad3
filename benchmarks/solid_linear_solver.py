#!/usr/bin/python3
"""The solid's linear solvers on the paper's 3D swimmers. Writes doc/solid_linear_solver.md.

The plate of Fig. 10 (prm/paper/fig10_plate_undulation.prm: grid 256 x 256 x 64, plate
84 x 3 x 21, 22440 dofs, positive definite tangents: Cholesky) and the jellyfish bell
of Figs. 12-13 (prm/paper/fig12_jellyfish_bell.prm at its file resolution: 3840
cells, 15756 dofs, indefinite tangents: LU), each for the first --steps x 0.005 time
units from rest (the scene's first step; the CFL limit shortens the bell's later
steps), on one MPI rank, one fluid thread and one assembly thread, with each linear
solver of 'Solid/Solver/Linear solver' that the tangent admits ('cg-amg' and
'cg-jacobi' need a positive definite tangent: plate only):
- direct: a factorization per tangent;
- lagged-direct at 'Linear solver tolerance' 1e-2 and 1e-6: the factor of an earlier
  tangent as the preconditioner of CG (plate) / GMRES (bell);
- cg-amg / gmres-amg and gmres-ilu at the default tolerance 1e-12.
From each run: Newton iterations, tangents, factorizations, Krylov iterations, the
solid sub-step and its parts per step (fdas's timers and solid summary line), and the
final centre-of-mass velocity and strain energy of the solid statistics (the solvers
must agree to the Newton tolerance). A run that fails is reported with its message.

Runs are kept in build/bench-scratch/solver_<case>.json; --render-only re-renders.
Usage: /usr/bin/python3 benchmarks/solid_linear_solver.py [--binary build/fdas]
       [--steps 10] [--only plate|bell] [--render-only]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from coupled_step_cost import parse  # noqa: E402
from fdas_bench_common import ROOT, SCRATCH, git_commit, machine, set_entry, write_doc  # noqa: E402
from swimming_3d_performance import prm_text  # noqa: E402
from swimming_sweep import override_block  # noqa: E402

DOC = os.path.join(ROOT, "doc", "solid_linear_solver.md")
SOLVERS = {
    # name: (Linear solver, tolerance or None for the default, scenes)
    "direct": ("direct", None, ("plate", "bell")),
    "lagged-1e-2": ("lagged-direct", "1e-2", ("plate", "bell")),
    "lagged-1e-6": ("lagged-direct", "1e-6", ("plate", "bell")),
    "cg-amg": ("cg-amg", None, ("plate",)),
    "gmres-amg": ("gmres-amg", None, ("bell",)),
    "gmres-ilu": ("gmres-ilu", None, ("plate", "bell")),
}


def scene_text(scene, solver, steps):
    method, tol, _ = SOLVERS[solver]
    text = prm_text(scene, steps, 1)
    text = set_entry(text, "List of postprocessors", "solid statistics")
    text += override_block("Solid/Solver/Linear solver", method)
    if tol:
        text += override_block("Solid/Solver/Linear solver tolerance", tol)
    text += override_block("Output/Statistics interval", 1)
    return text


def last_statistics(outdir):
    """Last row of statistics.txt as a dict (column names from its header)."""
    path = os.path.join(outdir, "statistics.txt")
    if not os.path.exists(path):
        return {}
    names, last = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                m = re.match(r"#\s*(\d+):\s*(\S+)", line)
                if m:
                    names.append(m.group(2))
            elif line.strip():
                last = line.split()
    return dict(zip(names, (float(v) for v in last))) if last and names else {}


def run(scene, solver, binary, steps):
    os.makedirs(SCRATCH, exist_ok=True)
    tag = "solver_%s_%s" % (scene, solver)
    outdir = os.path.join(SCRATCH, tag + "-out")
    text = set_entry(scene_text(scene, solver, steps), "Directory", outdir)
    prm = os.path.join(SCRATCH, tag + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    env = dict(os.environ, OMP_NUM_THREADS="1",
               LD_LIBRARY_PATH=os.path.dirname(os.path.abspath(binary)))
    load = os.getloadavg()[0]
    print("%s ..." % tag, flush=True)
    t0 = time.perf_counter()
    p = subprocess.run([binary, prm], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, env=env, cwd=SCRATCH)
    wall = time.perf_counter() - t0
    out = p.stdout
    row = dict(scene=scene, variant=solver, binary=binary, code=p.returncode, wall=wall,
               load=load, commit=git_commit(), machine=machine(), **parse(out))
    m = re.search(r"; factorizations (\d+) Cholesky, (\d+) LU", out)
    row["factorizations"] = int(m.group(1)) + int(m.group(2)) if m else 0
    m = re.search(r"; solves (\d+) with the tangent's factor, (\d+) preconditioned", out)
    row["exact_solves"], row["lagged_solves"] = (int(m.group(1)), int(m.group(2))) if m else (None, None)
    m = re.search(r"; tangent assembly (\S+) s", out)
    row["tangent_assembly"] = float(m.group(1)) if m else None
    row["n_steps"] = len(re.findall(r"^step\s+\d+ ", out, re.M))
    row["message"] = row.get("failure") or ""
    row["final"] = last_statistics(outdir)
    with open(os.path.join(SCRATCH, tag + ".json"), "w") as f:
        json.dump(row, f, indent=1)
    print("%s: exit %d, wall %.0f s, %d steps %s" % (tag, p.returncode, wall, row["n_steps"],
                                                     row["message"][:200]), flush=True)
    return row


def fmt(x, d=0):
    return "-" if x is None else ("%%.%df" % d) % x


def render():
    rows = []
    for name in sorted(os.listdir(SCRATCH)) if os.path.isdir(SCRATCH) else []:
        if re.match(r"^solver_\w+_[\w.-]+\.json$", name):
            with open(os.path.join(SCRATCH, name)) as f:
                rows.append(json.load(f))
    if not rows:
        raise SystemExit("solid_linear_solver: no runs in %s" % SCRATCH)
    scenes = ["plate", "bell"]
    rows.sort(key=lambda r: (scenes.index(r["scene"]), list(SOLVERS).index(r["variant"])))
    first = rows[0]
    L = ["# The solid's linear solvers on the paper's 3D swimmers", "",
         "Generated by `benchmarks/solid_linear_solver.py`. Machine: %s. Binary %s "
         "(commit %s). One MPI rank, `Fluid/Threads = 1`, `Solid/Solver/Assembly "
         "threads = 1`, only the solid statistics postprocessor; all runs of a table "
         "back to back (load average at the start of each run in the last column)." % (
             first["machine"], first["binary"], first["commit"]), "",
         "*steps* taken (from rest, the same end time for every solver); per step in "
         "milliseconds: *solid* the whole solid sub-step, *assembly* (residuals and "
         "tangents), *lin. setup* (factorizations, preconditioner set-up) and *lin. "
         "solves* (back-substitutions and Krylov iterations). *Krylov / solve* = Krylov "
         "iterations per linear solve (for lagged-direct: per solve preconditioned by an "
         "earlier factor). *U_x*, *E* the last row of the solid statistics (centre-of-mass "
         "velocity along x for the plate, along the axis (y) for the bell, strain energy): "
         "the solvers must agree to the Newton tolerance.", ""]
    for scene in scenes:
        rs = [r for r in rows if r["scene"] == scene]
        if not rs:
            continue
        ucol = "com_velocity_x" if scene == "plate" else "com_velocity_y"
        L += ["## %s" % {"plate": "Plate (Fig. 10), 256 x 256 x 64, 22440 solid dofs",
                         "bell": "Bell (Figs. 12-13), file resolution, 15756 solid dofs"}[scene], "",
              "| solver | tolerance | steps | Newton | tangents | factorizations | Krylov / "
              "solve | **solid** | assembly | lin. setup | lin. solves | U | E | load | "
              "result |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rs:
            method, tol, _ = SOLVERS[r["variant"]]
            n = r.get("steps") or r["n_steps"] or 1
            ms = lambda v: None if v is None else 1e3 * v / n  # noqa: E731
            solves = None if r.get("linear") is None else r["linear"] - r["setup"]
            krylov = r.get("krylov") or 0
            n_solves = r["lagged_solves"] if r["lagged_solves"] is not None else r.get("newton")
            kps = (krylov / n_solves) if (krylov and n_solves) else None
            f = r.get("final", {})
            ok = r["code"] == 0
            L.append("| %s | %s | %d | %s | %s | %s | %s | **%s** | %s | %s | %s | %s | %s | "
                     "%.1f | %s |" % (
                         method, tol or "1e-12 (default)" if method != "direct" else "-",
                         r["n_steps"], fmt(r.get("newton")), fmt(r.get("tangents")),
                         r["factorizations"] or "-", fmt(kps, 1),
                         fmt(ms(r["timers"].get("solid"))), fmt(ms(r.get("assembly"))),
                         fmt(ms(r.get("setup"))), fmt(ms(solves)),
                         "%.6g" % f[ucol] if ok and ucol in f else "-",
                         "%.6g" % f["strain_energy"] if ok and "strain_energy" in f else "-",
                         r["load"], "ok" if ok else "failed: " + (r.get("failure") or "exit %d" % r["code"])[:200]))
        L.append("")
    write_doc(L, DOC, "solid_linear_solver_discussion.md")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "fdas"))
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--only", choices=("plate", "bell"))
    ap.add_argument("--render-only", action="store_true")
    a = ap.parse_args()
    if not a.render_only:
        for solver, (_, _, scenes) in SOLVERS.items():
            for scene in scenes:
                if a.only in (None, scene):
                    run(scene, solver, os.path.abspath(a.binary), a.steps)
    render()


if __name__ == "__main__":
    main()
