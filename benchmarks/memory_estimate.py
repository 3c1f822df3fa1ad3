#!/usr/bin/python3
"""The memory estimate that every run prints in its header and checks before it
allocates (MemoryBudget: fluid, solids, coupling) against the peak resident memory
the run then reaches. Writes doc/memory_estimate.md.

Each case runs one time step. 'measured' is the peak resident set of the largest
process (os.wait4's ru_maxrss; one rank under mpirun) less that of a run with a
solid of a few cells on as many ranks (fdas, deal.II, Trilinos, MPI and their
libraries: what no estimate counts). The estimate is the header's total.

  /usr/bin/python3 benchmarks/memory_estimate.py [--quick]
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdas_bench_common import (ROOT, git_commit, machine, run_fdas_usage,  # noqa: E402
                               set_entry, write_doc)

SOLID_2D = """set Dimension = 2
set End time = 0.01
set Time step = 0.01
set Enable fluid = false
subsection Output
  set Directory = x
end
subsection Solid
  set Time integrator = implicit
  set Clamped boundary ids = 0
  subsection Solver
    set Linear solver = direct
  end
  subsection Geometry
    set Model name = box
    subsection box
      set Origin = 0, 0
      set Length = 1
      set Thickness = 0.1
      set Cells along length = 4
      set Cells across thickness = 1
    end
  end
  subsection Actuation
    set Stretch field = alternating surfaces
  end
end
subsection Postprocess
  set List of postprocessors =
end
"""

SOLID_3D = SOLID_2D.replace("set Dimension = 2", "set Dimension = 3").replace(
    "set Origin = 0, 0\n", "set Origin = 0, 0, 0\n      set Width = 1\n"
    "      set Cells across width = 1\n")

MEMORY_RE = re.compile(r"memory per rank, estimated before allocating: (.*); total "
                       r"([0-9.]+) (MB|GB); ([0-9.]+) (MB|GB) available")


def megabytes(value, unit):
    return float(value) * (1000.0 if unit == "GB" else 1.0)


def box(dim, cells, solver):
    text = SOLID_2D if dim == 2 else SOLID_3D
    length = cells[0]
    text = set_entry(text, "Cells along length", cells[0])
    text = set_entry(text, "Cells across thickness", cells[1])
    text = set_entry(text, "Thickness", cells[1] / length)
    if dim == 3:
        text = set_entry(text, "Cells across width", cells[2])
        text = set_entry(text, "Width", cells[2] / length)
    return set_entry(text, "Linear solver", solver)


def paper_scene(name, **entries):
    """The paper scene prm/paper/NAME for one step (End time = its Time step), no
    postprocessors, with ENTRIES ('Cells_along_x' for 'Cells along x') set."""
    with open(os.path.join(ROOT, "prm", "paper", name)) as f:
        text = f.read()
    step = re.search(r"^\s*set\s+Time step\s*=\s*(\S+)", text, re.M).group(1)
    text = set_entry(text, "End time", step)
    text = set_entry(text, "List of postprocessors", "")
    for key, value in entries.items():
        text = set_entry(text, key.replace("_", " "), value)
    return text


def measure(text, tag, ranks):
    _, usage, out, _ = run_fdas_usage(text, "memory-" + tag, ranks)
    m = MEMORY_RE.search(out)
    if not m:
        raise RuntimeError("no memory line in the header of " + tag)
    return usage.ru_maxrss / 1024.0, megabytes(m.group(2), m.group(3)), m.group(1)


def main():
    quick = "--quick" in sys.argv
    cases = []  # (label, dim, ranks, scene text)
    for solver in ("direct", "cg-amg"):
        for cells in ([(400, 40), (1000, 100)] if quick else
                      [(400, 40), (1000, 100), (2000, 200)]):
            cases.append(("2D box %d x %d, %s" % (cells + (solver,)), 2, 1,
                          box(2, cells, solver)))
        for cells in ([(40, 4, 40), (40, 20, 40)] if quick else
                      [(84, 3, 21), (40, 4, 40), (80, 4, 80), (40, 20, 40),
                       (160, 4, 160)]):
            cases.append(("3D box %d x %d x %d, %s" % (cells + (solver,)), 3, 1,
                          box(3, cells, solver)))
        cases.append(("2D box 1000 x 100, %s" % solver, 2, 2,
                      box(2, (1000, 100), solver)))
        cases.append(("3D box 80 x 4 x 80, %s" % solver, 3, 2,
                      box(3, (80, 4, 80), solver)))
    cases.append(("bell in vacuum (Fig. 9 radial)", 3, 1,
                  paper_scene("fig9_bell_radial.prm")))
    cases.append(("plate in fluid, grid 128 x 128 x 32", 3, 1,
                  paper_scene("fig10_plate_undulation.prm", Cells_along_x=128)))
    if not quick:
        cases.append(("plate in fluid, grid 128 x 128 x 32, solid 168 x 6 x 42", 3, 1,
                      set_entry(set_entry(set_entry(
                          paper_scene("fig10_plate_undulation.prm", Cells_along_x=128),
                          "Cells along length", 168), "Cells across thickness", 6),
                          "Cells across width", 42)))
        cases.append(("plate in fluid, paper grid 256 x 256 x 64", 3, 1,
                      paper_scene("fig10_plate_undulation.prm")))
        cases.append(("bell in fluid, paper scene", 3, 1,
                      paper_scene("fig12_jellyfish_bell.prm")))
        cases.append(("beam in fluid (Fig. 5, Re 100)", 2, 1,
                      paper_scene("fig5_beam_re100.prm")))

    baseline = {}
    for dim in (2, 3):
        for ranks in (1, 2):
            tiny = box(dim, (2, 1) if dim == 2 else (2, 1, 2), "direct")
            baseline[(dim, ranks)] = measure(tiny, "baseline-%dd-%d" % (dim, ranks),
                                             ranks)[0]
    rows = []
    for label, dim, ranks, text in cases:
        tag = re.sub(r"[^a-z0-9]+", "-", label.lower()).strip("-") + "-%d" % ranks
        rss, estimate, items = measure(text, tag, ranks)
        measured = rss - baseline[(dim, ranks)]
        rows.append((label, ranks, items, estimate, measured, estimate / measured))
        print("%-60s %d  estimate %8.1f MB  measured %8.1f MB  ratio %.2f" %
              (label, ranks, estimate, measured, estimate / measured), flush=True)

    lines = ["# Memory estimate before allocating, against the measured peak", "",
             "Generated by `benchmarks/memory_estimate.py`%s on %s (commit %s)." %
             (" --quick" if quick else "", machine(), git_commit()), "",
             "Every run prints `memory per rank, estimated before allocating: ...` in its "
             "header and stops at once (input error naming the parameters) when the total "
             "exceeds the memory available per rank (MemAvailable shared by the ranks of "
             "the machine). Each case runs one step. *measured* is the peak resident set "
             "of the largest process less that of the same command with a solid of a few "
             "cells (%s); *ratio* is estimate / measured." %
             ", ".join("%dD %d rank(s) %.0f MB" % (d, r, baseline[(d, r)])
                       for d, r in sorted(baseline)), "",
             "| case | ranks | items of the estimate (per rank) | estimate [MB] | "
             "measured [MB] | ratio |", "|---|---|---|---|---|---|"]
    for label, ranks, items, estimate, measured, ratio in rows:
        lines.append("| %s | %d | %s | %.1f | %.1f | %.2f |" %
                     (label, ranks, items, estimate, measured, ratio))
    ratios = [r[5] for r in rows]
    lines += ["", "Ratios from %.2f to %.2f over %d cases." %
              (min(ratios), max(ratios), len(rows)), ""]
    write_doc(lines, os.path.join(ROOT, "doc", "memory_estimate.md"),
              "memory_estimate_discussion.md")


if __name__ == "__main__":
    main()
