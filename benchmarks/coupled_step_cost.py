#!/usr/bin/python3
"""Cost of a coupled step and of its parts, and the solid sub-problem's linear solver.
Writes doc/coupled_performance.md.

Part 1, step cost: a scene runs N steps; from fdas's summary (TimerOutput sections and
the solid / coupling lines) each step's wall time splits into the fluid sub-problem, the
solid sub-problem (residual and tangent assembly, linear solver setup and solves, the
coupling terms of Eq. 13, the rest of Newton), and the coupling layer (marker exchange
and weights, interpolation, spreading; the multiplier update is the rest of the
'coupling' section). Cases: FSI2 at the paper's resolution (D/h = 100: 1100 x 410 cells,
the bar 350 x 20 (cells of h: the paper's 210 x 12 would be 1.67 h, marker density
2.8, which the direct forcing cannot take), started with the tip kick so that the bar
moves from the first step),
the 3D flag at a coarse resolution (128 x 128 x 32, 80 x 2 x 10; the shipped scene is
192 x 192 x 48, 160 x 2 x 16) and at
the paper's (512 x 512 x 128, 80 x 4 x 80; a few steps only).

Part 2, linear solver: the solid sub-problem alone per step for each linear solver and
tangent policy, on the FSI2 bar (350 x 20, the D/h = 100 coupled run), the flag plate
(80 x 4 x 80) and the undulating plate of the paper's Fig. 10 (84 x 3 x 21, G = 1000,
actuated), each immersed in a coarse fluid (the solid's cost does not depend on the
grid but for the step size).

Every run is saved to build/bench-scratch/cost_<case>.json; --render-only rewrites the
doc from them (and appends benchmarks/coupled_performance_discussion.md). Usage:
  /usr/bin/python3 benchmarks/coupled_step_cost.py [--only case1,case2] [--render-only]
Cases: fsi2_paper, flag_coarse, flag_paper, and solver_<mesh>_<variant> with mesh in
fsi2bar, flag, plate and variant in direct-newton, direct-whenslow, direct-everystep,
cgamg-everystep, gmresamg-everystep, cgjacobi-newton, gmresilu-everystep."""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdas_bench_common import (ROOT, SCRATCH, run_fdas_timed, set_entry,  # noqa
                               machine, git_commit, failure_line)

FSI2 = os.path.join(ROOT, "prm", "benchmarks", "turek_hron_fsi2.prm")
FLAG = os.path.join(ROOT, "prm", "benchmarks", "flag_3d.prm")
KICK = "0; 0.5*((x-2.4899)/3.5101)^2; 0"
FSI2_PAPER_END = 0.3
# Hand-written reading of the tables, appended to the doc.
DISCUSSION = os.path.join(ROOT, "benchmarks", "coupled_performance_discussion.md")

VARIANTS = {
    "direct-newton": ("direct", "every iteration", "1e-12"),
    "direct-whenslow": ("direct", "when slow", "1e-12"),
    "direct-everystep": ("direct", "every step", "1e-12"),
    "cgamg-everystep": ("cg-amg", "every step", "1e-8"),
    "gmresamg-everystep": ("gmres-amg", "every step", "1e-8"),
    "cgjacobi-newton": ("cg-jacobi", "every iteration", "1e-8"),
    "gmresilu-everystep": ("gmres-ilu", "every step", "1e-8"),
}


def solver_block(variant):
    method, tangent, tol = VARIANTS[variant]
    return ("\nsubsection Solid\n  subsection Solver\n    set Linear solver = %s\n"
            "    set Linear solver tolerance = %s\n    set Tangent update = %s\n"
            "  end\nend\n" % (method, tol, tangent))


def fsi2(cells_x, length, thickness, steps_time, dt):
    txt = open(FSI2).read()
    txt = set_entry(txt, "Cells along x", cells_x)
    txt = set_entry(txt, "Cells along length", length)
    txt = set_entry(txt, "Cells across thickness", thickness)
    txt = set_entry(txt, "End time", steps_time)
    txt = set_entry(txt, "Time step", dt)
    txt = set_entry(txt, "Terminal interval", 100000)
    txt = set_entry(txt, "Statistics interval", 100000)
    txt = set_entry(txt, "List of postprocessors", "fluid statistics")
    return txt + "\nsubsection Solid\n  set Initial velocity = %s\nend\n" % KICK


def flag(cells_x, nl, nt, nw, end):
    txt = open(FLAG).read()
    txt = set_entry(txt, "Cells along x", cells_x)
    txt = set_entry(txt, "Cells along length", nl)
    txt = set_entry(txt, "Cells across thickness", nt)
    txt = set_entry(txt, "Cells across width", nw)
    txt = set_entry(txt, "End time", end)
    txt = set_entry(txt, "Terminal interval", 100000)
    txt = set_entry(txt, "Statistics interval", 100000)
    txt = set_entry(txt, "List of postprocessors", "fluid statistics")
    return txt + "\nsubsection Fluid\n  set FFTW planning = estimate\nend\n"


PLATE = """set Dimension    = 3
set End time     = {end}
set Time step    = 0.005
set Enable solid = true
set Enable fluid = true
subsection Output
  set Directory           = plate-out
  set Terminal interval   = 100000
  set Statistics interval = 100000
end
subsection Fluid
  set Reynolds number = 1000
  set FFTW planning   = estimate
  subsection Grid
    set Lower corner  = 0, 0, 0
    set Box size      = 2.8, 2.8, 0.7
    set Cells along x = 64
  end
end
subsection Coupling
  set Delta kernel = linear hat
end
subsection Solid
  set Density ratio = 1
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = 0.9, 1.385, 0.225
      set Length                 = 1
      set Thickness              = 0.03
      set Width                  = 0.25
      set Cells along length     = 84
      set Cells across thickness = 3
      set Cells across width     = 21
    end
  end
  subsection Material model
    subsection neo-Hookean
      set Shear modulus      = 1000
      set Volumetric penalty = 1e4
    end
  end
  subsection Actuation
    set Stretch field = alternating surfaces
    subsection Stretch fields
      subsection alternating surfaces
        set Profile               = sinusoidal
        set Amplitude             = 0.2
        set Period                = 1
        set Passive head fraction = 0.1
        set Active length         = 0.5
      end
    end
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics
end
"""


def scenes():
    """case -> (prm text, description)."""
    s = {
        "fsi2_paper": (fsi2(1100, 350, 20, FSI2_PAPER_END, 0.002),
                       "FSI2, D/h = 100 (1100 x 410), bar 350 x 20, CFL 0.4 (dt <= 0.002)"),
        "flag_coarse": (flag(128, 80, 2, 10, 1.0),
                         "flag, 128 x 128 x 32, plate 80 x 2 x 10"),
        "flag_paper": (flag(512, 80, 4, 80, 0.02),
                       "flag, 512 x 512 x 128, plate 80 x 4 x 80 (dt <= 0.02 by CFL 0.4)"),
    }
    meshes = {
        "fsi2bar": (fsi2(1100, 350, 20, 0.1, 0.002), "FSI2 bar 350 x 20 (D/h = 100)"),
        "flag": (flag(64, 80, 4, 80, 0.1), "flag plate 80 x 4 x 80 (grid 64 x 64 x 16)"),
        "plate": (PLATE.format(end=0.1), "undulating plate 84 x 3 x 21 (grid 64 x 64 x 16)"),
    }
    for m, (txt, desc) in meshes.items():
        for v in VARIANTS:
            s["solver_%s_%s" % (m, v)] = (txt + solver_block(v), desc + ", " + v)
    return s


def parse(out):
    r = {}
    m = re.search(r"fluid: (\d+) steps to t = (\S+)", out)
    r["steps"] = int(m.group(1)) if m else None
    r["timers"] = dict((k, float(v)) for k, v in
                       re.findall(r"^\| (\w+)\s+\|\s+\d+ \|\s+(\S+)s \|", out, re.M))
    m = re.search(r"^solid: (\d+) Newton iterations in (\d+) steps \((\d+) tangents\); "
                  r"assembly (\S+) s, linear solver '(\S+)' (\S+) s \(setup (\S+) s"
                  r"(?:, (\d+) iterations)?\)(?:; coupling terms (\S+) s)?", out, re.M)
    if m:
        r.update(newton=int(m.group(1)), tangents=int(m.group(3)), assembly=float(m.group(4)),
                 solver=m.group(5), linear=float(m.group(6)), setup=float(m.group(7)),
                 krylov=int(m.group(8)) if m.group(8) else 0,
                 terms=float(m.group(9)) if m.group(9) else 0.0)
    m = re.search(r"^coupling: marker exchange \(search, weights\) (\S+) s, interpolation "
                  r"(\S+) s, spreading (\S+) s", out, re.M)
    if m:
        r.update(exchange=float(m.group(1)), interpolation=float(m.group(2)),
                 spreading=float(m.group(3)))
    m = re.search(r"grid (\d+) x (\d+)(?: x (\d+))? = (\d+) cells", out)
    r["grid_cells"] = int(m.group(4)) if m else None
    m = re.search(r"solid: (\d+) cells, (\d+) dofs", out)
    if m:
        r["solid_cells"], r["solid_dofs"] = int(m.group(1)), int(m.group(2))
    r["failure"] = failure_line(out)
    return r


def run(case, txt, desc):
    print("%s: %s ..." % (case, desc), flush=True)
    wall, cpu, out, code = run_fdas_timed(txt, "cost_" + case, ok_codes=(0, 2))
    row = dict(case=case, description=desc, wall=wall, cpu=cpu, commit=git_commit(),
               **parse(out))
    with open(os.path.join(SCRATCH, "cost_%s.json" % case), "w") as f:
        json.dump(row, f, indent=1)
    print("%s: wall %.0f s, CPU %.0f s, %s steps%s" % (
        case, wall, cpu, row.get("steps"),
        ("; FAILED: " + row["failure"]) if row.get("failure") else ""), flush=True)
    return row


def per_step(r, key):
    v = r.get(key) if key in r else r.get("timers", {}).get(key)
    return None if v is None or not r.get("steps") else 1e3 * v / r["steps"]


def fmt(x, digits=1):
    return "-" if x is None else ("%%.%df" % digits) % x


def step_parts(r):
    """(wall s per step of fluid + solid + coupling, fluid, solid, coupling share)."""
    n = r.get("steps") or 0
    if not n:
        return None
    t = r["timers"]
    total = sum(t.get(k, 0) for k in ("fluid", "solid", "coupling"))
    couple = r.get("exchange", 0) + r.get("interpolation", 0) + r.get("spreading", 0)
    return total / n, t.get("fluid", 0) / n, t.get("solid", 0) / n, couple / total


def targets(rows):
    """The issue's targets against the measured rows, each stated as met or missed."""
    L = ["## Targets", ""]
    r = rows.get("fsi2_paper")
    if r and step_parts(r):
        step, fluid, solid, share = step_parts(r)
        t_run = FSI2_PAPER_END
        steps_needed = 150.0 / t_run * r["steps"]
        hours = steps_needed * step / 3600
        L.append("- FSI2 at the paper's resolution (D/h = 100) to the periodic state, t = 150 "
                 "(15 s), in under 30 minutes: **missed**. %d steps of %.3g s wall each "
                 "(mean dt %.3g over the first %.2g time units) project to %.0f steps, %.1f "
                 "hours on one rank (%.0fx the target)." % (
                     r["steps"], step, t_run / r["steps"], t_run, steps_needed, hours,
                     hours * 60 / 30) if hours > 0.5 else
                 "- FSI2 at the paper's resolution to t = 150 in under 30 minutes: met "
                 "(%.1f hours projected)." % hours)
    # The full run of the error table at D/h = 100 (benchmarks/fsi2_convergence.py),
    # if it was made: its measured wall time to its end.
    full = os.path.join(SCRATCH, "fsi2_100.json")
    if os.path.exists(full):
        with open(full) as fh:
            f = json.load(fh)
        L.append("- Measured: the D/h = 100 run of `fsi2_convergence.py` (doc/"
                 "fsi2_error_vs_time.md) reached t = %g in %d steps, %.2f hours wall "
                 "on %d MPI rank(s) (CPU %.2f hours); to t = 150 that is %.1f hours, "
                 "%.1fx the 30-minute target." % (
                     f["t_end"], f.get("steps") or 0, f["wall"] / 3600, f.get("ranks", 1),
                     f["cpu"] / 3600, f["wall"] / 3600 * 150.0 / f["t_end"],
                     f["wall"] / 1800 * 150.0 / f["t_end"]))
    for case in ("fsi2_paper", "flag_coarse", "flag_paper"):
        r = rows.get(case)
        if not r or not step_parts(r):
            continue
        step, fluid, solid, share = step_parts(r)
        L.append("- %s: coupling (exchange + interpolation + spreading) %.1f %% of a step, "
                 "target at most 10 %%: **%s**; solid %.3g s against fluid %.3g s per step, "
                 "target solid <= fluid: **%s** (%.2fx)." % (
                     r["description"], 100 * share, "met" if share <= 0.1 else "missed",
                     solid, fluid, "met" if solid <= fluid else "missed", solid / fluid))
    best = {}
    for mesh in ("fsi2bar", "flag", "plate"):
        done = [(per_step(rows[k], "solid"), v) for v in VARIANTS
                for k in ["solver_%s_%s" % (mesh, v)]
                if k in rows and not rows[k].get("failure") and rows[k].get("steps")]
        if done:
            t, v = min(done)
            ref = [x for x, w in done if w == "direct-newton"]
            best[mesh] = v
            L.append("- Solid linear solver on the %s mesh: fastest %s / '%s' (%.1f ms per "
                     "step)%s." % (mesh, VARIANTS[v][0], VARIANTS[v][1], t,
                                   ", %.2fx faster than direct / every iteration" %
                                   (ref[0] / t) if ref else ""))
    L.append("")
    return L


def render():
    rows = {}
    if os.path.isdir(SCRATCH):
        for f in os.listdir(SCRATCH):
            if f.startswith("cost_") and f.endswith(".json"):
                with open(os.path.join(SCRATCH, f)) as fh:
                    r = json.load(fh)
                    rows[r["case"]] = r
    L = ["# Coupled step: cost of its parts, and the solid's linear solver", "",
         "Generated by `benchmarks/coupled_step_cost.py`. Machine: %s. Single rank, one "
         "thread; wall times of a shared machine (the CPU time of the same run beside "
         "them). Milliseconds per time step." % machine(), "",
         "## The parts of a step", "",
         "| case | grid cells | solid cells | steps | step (wall) | fluid | solid | of it: "
         "assembly | linear setup | linear solves | coupling terms | Newton iter / step | "
         "coupling layer | of it: exchange + weights | interpolation | spreading | "
         "coupling share | total CPU (s) |",
         "|" + "---|" * 18]
    for case in ("fsi2_paper", "flag_coarse", "flag_paper"):
        r = rows.get(case)
        if not r:
            L.append("| %s | not run |" % case)
            continue
        n = r.get("steps") or 0
        total = (sum(r["timers"].get(k, 0) for k in ("fluid", "solid", "coupling")))
        couple = (r.get("exchange", 0) + r.get("interpolation", 0) + r.get("spreading", 0))
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | "
                 "%s | %s | %.0f |" % (
                     r["description"], r.get("grid_cells"), r.get("solid_cells"), n,
                     fmt(1e3 * total / n if n else None), fmt(per_step(r, "fluid")),
                     fmt(per_step(r, "solid")), fmt(per_step(r, "assembly")),
                     fmt(per_step(r, "setup")),
                     fmt(1e3 * (r.get("linear", 0) - r.get("setup", 0)) / n if n else None),
                     fmt(per_step(r, "terms")),
                     fmt(r["newton"] / n if n and r.get("newton") else None, 2),
                     fmt(per_step(r, "coupling")), fmt(per_step(r, "exchange")),
                     fmt(per_step(r, "interpolation")), fmt(per_step(r, "spreading")),
                     ("%.1f %%" % (100 * couple / total)) if total else "-", r["cpu"]) +
                 (" FAILED: %s" % r["failure"] if r.get("failure") else ""))
    L += ["", "'coupling share' is marker exchange + weights + interpolation + spreading "
          "(of every body, the Gauss-point interpolation of the fluid stress included) "
          "over the whole step. 'coupling layer' is the spreading of lambda^n and the "
          "direct-forcing correction (Simulator section 'coupling'); the coupling terms of "
          "Eq. 13 are inside 'solid'.", "",
          "## The solid sub-problem's linear solver", "",
          "| mesh | linear solver | tangent update | steps | solid / step | assembly | "
          "linear setup | linear solves | Newton iter / step | tangents | Krylov iter / "
          "solve | outcome |", "|" + "---|" * 12]
    for mesh in ("fsi2bar", "flag", "plate"):
        for v in VARIANTS:
            r = rows.get("solver_%s_%s" % (mesh, v))
            method, tangent, _ = VARIANTS[v]
            if not r:
                L.append("| %s | %s | %s | not run |" % (mesh, method, tangent))
                continue
            n = r.get("steps") or 0
            L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["description"].split(",")[0], method, tangent, n,
                fmt(per_step(r, "solid")), fmt(per_step(r, "assembly")),
                fmt(per_step(r, "setup")),
                fmt(1e3 * (r.get("linear", 0) - r.get("setup", 0)) / n if n else None),
                fmt(r["newton"] / n if n and r.get("newton") else None, 2),
                r.get("tangents", "-"),
                fmt(r["krylov"] / r["newton"] if r.get("krylov") and r.get("newton")
                    else None, 1),
                "stopped: " + r["failure"] if r.get("failure") else "completed"))
    L += [""] + targets(rows)
    if os.path.exists(DISCUSSION):
        L.append(open(DISCUSSION).read().rstrip())
    L.append("")
    with open(os.path.join(ROOT, "doc", "coupled_performance.md"), "w") as f:
        f.write("\n".join(L))
    print("wrote doc/coupled_performance.md")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--only", default="")
    p.add_argument("--render-only", action="store_true")
    a = p.parse_args()
    if not a.render_only:
        s = scenes()
        cases = a.only.split(",") if a.only else list(s)
        for c in cases:
            if c not in s:
                raise SystemExit("unknown case %s; cases: %s" % (c, ", ".join(s)))
            run(c, *s[c])
    render()


if __name__ == "__main__":
    main()
