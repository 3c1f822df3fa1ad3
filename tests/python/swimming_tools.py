#!/usr/bin/python3
"""ctest swimming_tools: the Python tools of the swimmer scenes on a tiny run.

- scripts/fdas_output.py reads fdas's own files without VTK: the solid of a
  1-rank run is the beam box it started as (to its small motion), the
  vorticity grid has the scene's 512 x 128 cells at the grid's coordinates, and
  the grid of a 2-rank run, assembled from its two pieces, equals the 1-rank one
  (a piece put at the wrong offset differs at O(1));
- scripts/render_vorticity.py writes a PNG of it;
- benchmarks/swimming_sweep.py runs two points, writes their rows, skips them
  on a rerun (their logs untouched), and reruns a point whose scene changed;
- the periodic state is the last run of periods whose <U> agree (a pause of
  the transient is not it);
- the paper's swimmer scenes (prm/paper/fig4_*, fig5_*) are valid input: two
  steps of each at a coarse resolution set up the paper's box, Reynolds number,
  actuation profile and period, and a frame that follows the swimmer.
Usage: swimming_tools.py FDAS_BINARY WORKDIR
"""
import csv
import os
import shutil
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from fdas_output import pick, read_pvd, read_rectilinear, read_unstructured  # noqa

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failed = []


def check(ok, what):
    print(("ok:     " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failed.append(what)


def scene(directory, end="0.04"):
    with open(os.path.join(ROOT, "prm", "quickstart.prm")) as f:
        text = f.read()
    return text + ("set End time = %s\nsubsection Output\n  set Directory = %s\n"
                   "  set Statistics interval = 1\nend\nsubsection Postprocess\n"
                   "  subsection visualization\n    set Interval = 0\n  end\n"
                   "  subsection fluid visualization\n    set Output interval = 0\n"
                   "  end\nend\n" % (end, directory))


def run(directory, ranks):
    prm = directory + ".prm"
    with open(prm, "w") as f:
        f.write(scene(directory))
    cmd = [FDAS, prm] if ranks == 1 else ["mpirun", "-np", str(ranks),
                                          "--oversubscribe", FDAS, prm]
    subprocess.run(cmd, check=True, env=ENV, stdout=subprocess.DEVNULL)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
one, two = os.path.join(WORK, "one"), os.path.join(WORK, "two")
run(one, 1)
run(two, 2)

t, solid = pick(read_pvd(one, "solid.pvd"), "last")
points, cells = read_unstructured(solid)
lo, hi = points.min(axis=0), points.max(axis=0)
check(len(cells) == 128 and all(len(c) == 4 for c in cells),
      "solid: 64 x 2 quadrilaterals")
check(abs(lo[0] - 2) < 0.01 and abs(hi[0] - 3) < 0.01 and
      abs(lo[1] - 0.985) < 0.005 and abs(hi[1] - 1.015) < 0.005,
      "solid: the beam box [2, 3] x [0.985, 1.015] (moved %s, %s)" % (lo[:2], hi[:2]))

t1, f1 = pick(read_pvd(one, "fluid.pvd"), "last")
t2, f2 = pick(read_pvd(two, "fluid.pvd"), "last")
x1, y1, _, w1 = read_rectilinear(f1, "vorticity")
x2, y2, _, w2 = read_rectilinear(f2, "vorticity")
check(w1.shape == (1, 128, 512) and len(x1) == 513 and len(y1) == 129,
      "fluid: 512 x 128 cells of vorticity (%s)" % (w1.shape,))
check(abs(x1[1] - x1[0] - 1 / 64) < 1e-7 and abs(y1[-1] - 2) < 1e-7,
      "fluid: grid coordinates at h = 1/64 up to y = 2 (8 digits written)")
scale = np.abs(w1).max()
check(scale > 0.1 and np.all(np.isfinite(w1)), "fluid: vorticity near the beam")
check(t1 == t2 and w2.shape == w1.shape and np.allclose(x1, x2, atol=1e-12) and
      np.abs(w2 - w1).max() < 1e-6 * scale,
      "fluid: the 2-rank pieces assemble to the 1-rank grid (%.2g)" %
      (np.abs(w2 - w1).max() / scale if w2.shape == w1.shape else np.inf))

png = os.path.join(WORK, "vorticity.png")
subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "render_vorticity.py"),
                two, "--output", png], check=True)
check(os.path.getsize(png) > 10000, "render_vorticity: wrote a PNG")

base = os.path.join(WORK, "base.prm")
with open(base, "w") as f:
    f.write(scene(os.path.join(WORK, "unused"), "0.02"))
csv_file = os.path.join(WORK, "sweep.csv")


def sweep(extra=()):
    out = subprocess.run(
        ["/usr/bin/python3", os.path.join(ROOT, "benchmarks", "swimming_sweep.py"), base,
         "--name", "G", "--parameter", "Solid/Material model/neo-Hookean/Shear modulus",
         "--values", "500,1000", "--workdir", os.path.join(WORK, "sweeps"),
         "--override", "Postprocess/List of postprocessors=swimming",
         "--csv", csv_file] + list(extra), check=True, env=dict(
             ENV, FDAS_BINARY=FDAS), stdout=subprocess.PIPE, text=True).stdout
    with open(csv_file) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    return out, rows


out, rows = sweep()
check([r["value"] for r in rows] == ["500", "1000"] and
      all(r["status"] == "ok" for r in rows), "sweep: two rows, both ok")
log = os.path.join(WORK, "sweeps", "G", "500", "log.txt")
mtime = os.path.getmtime(log)
out, rows = sweep()
check(out.count("finished earlier") == 2 and os.path.getmtime(log) == mtime,
      "sweep: a rerun skips the finished points")
out, rows = sweep(["--override", "Time step=0.002"])
check(out.count("finished earlier") == 0, "sweep: a changed scene reruns")

sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from swimming_sweep import override_block, periodic_from, prm_values  # noqa: E402

# The periodic state: a pause of the transient (periods 2 and 3 agree, then
# <U> grows again) is not it; the last run of agreeing periods is.
U = [0.0644, 0.0869, 0.0858, 0.1031, 0.1168, 0.1250, 0.1286, 0.1307, 0.1317,
     0.1319]
check(periodic_from(U) == 7 and periodic_from(U[:5]) == "" and
      periodic_from([0.1, 0.1]) == 1,
      "periodic state: from the last run of periods agreeing to 2 %")

for name, Re, profile, T in (("fig4_beam_sinusoidal", 500, "sinusoidal", 2),
                             ("fig4_beam_constant", 500, "constant", 2),
                             ("fig5_beam_re100", 100, "sinusoidal", 1),
                             ("fig5_beam_re500", 500, "sinusoidal", 1)):
    with open(os.path.join(ROOT, "prm", "paper", name + ".prm")) as f:
        text = f.read()
    checked = ("Solid/Actuation/Stretch fields/alternating surfaces/Profile",
               "Solid/Actuation/Stretch fields/alternating surfaces/Period",
               "Postprocess/swimming/Period")
    for path, value in (("Fluid/Grid/Cells along x", 1024),
                        ("Solid/Geometry/box/Cells along length", 64),
                        ("Solid/Geometry/box/Cells across thickness", 2),
                        ("End time", 0.008),
                        ("Postprocess/List of postprocessors", "swimming"),
                        ("Output/Directory", os.path.join(WORK, name))):
        text += override_block(path, value)
    prm = os.path.join(WORK, name + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    p = subprocess.run([FDAS, prm], env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    values = prm_values(text)  # the scene's own values, overrides applied
    check(p.returncode == 0 and "Re = %d," % Re in p.stdout and
          "box [0, 0] + [16, 2]" in p.stdout and
          "frame: follows body 'swimmer'" in p.stdout and
          values.get(checked[0]) == profile and
          float(values.get(checked[1], 0)) == T == float(values.get(checked[2], 0)),
          "%s: runs, 16 x 2 box, Re %d, %s actuation of period %g = the swimming "
          "period, frame follows the swimmer" % (name, Re, profile, T))

print("swimming_tools: %s" % ("all checks passed" if not failed else
                              "%d check(s) failed" % len(failed)))
sys.exit(1 if failed else 0)
