#!/usr/bin/python3
"""ctest swimmer_3d_bell (and swimmer_3d_bell.mpirun=2): the seed paper's
jellyfish bell (prm/paper/fig12_jellyfish_bell.prm, Sect. 3.2.3, Figs. 12-13)
swimming in fluid for one actuation period at a coarse resolution.

Changed from the paper file, to run in about 25 s on one core (202 steps):
- fluid grid h = 1/10 ('Cells along x = 25', file: 100, h = 1/40): the bell
  diameter is 10 h;
- bell mesh 2 refinements, 1 layer (file: 4, 3): 80 cells, longest edge
  0.195 = 1.95 h, within the coupling's 2 h;
- actuation period T = 0.5 (file: 2) and the swimming postprocessor's period
  with it; the power stroke T/2 = 0.25 still outlasts the contraction (COM
  velocity peak 1.5 at t = 0.07, down to a quarter of it by t = 0.21);
- End time = T (file: 10, five periods): one complete period;
- FFTW planning 'estimate', statistics every step, postprocessors solid
  statistics, swimming and the file's rim probes (point values); no
  visualization.
Kept: the bell (R1 = R3 = 0.5, R2 = 0.25, h 0.03, top thickening 0.1), G 100,
lambda_0 1e4, rho_r 1, Re 500, the constant azimuthal contraction alpha 0.8 on
the outer third of the inner surface in the first half period, the box, the
boundaries, the frame following the bell along y, CFL 0.4, dt <= 0.005.

Asserted, on 1 rank and (argument RANKS = 2) on 2 ranks alike:
- pinned: <U> of period 1 against the value this scene gave when the test was
  written (1 rank), to 1e-3 relative. Measured: 2 ranks give the same 6
  digits (the statistics within 6.6e-11 of their largest values), and so does a
  Newton tolerance of 1e-8 instead of 1e-10; Re 505 instead of 500 moves <U>
  by +0.03 %, a CFL number of 0.3 instead of 0.4 by +1.1 %, alpha 0.792
  instead of 0.8 by -3.9 %. So the tolerance passes round-off, the rank count
  and the solver tolerances, and fails a change of the time discretization
  or the actuation;
- independent of the pinned number: the bell swims apex first (+y), net
  distance in the period above a tenth of the radius R1 and <U> above a tenth
  of the peak COM velocity (not a mere oscillation); forward throughout the
  power stroke, and backward for a while after the switch-off (the rebound
  of the relaxing bell; the h = 1/20 run of doc/paper_scenes_3d.md, T = 2,
  dips to -0.19);
- axisymmetry, over the whole run: the COM stays on the axis, its distance
  from it below 1e-9 R1, and the lateral COM velocity below 1e-9 of the peak
  axial one. Mesh (the 5-cell disk: the symmetries of the square) and grid
  (faces symmetric about the axis in x and z) make the discrete problem
  mirror-symmetric in x and in z, so this is round-off (measured 2e-13 R1 and
  2e-12 on 1 and on 2 ranks). Moving the axis of the azimuthal contraction
  by 0.005 (1 % of R1) off the bell's gives 5.8e-3 R1 and 2.2 %, and fails
  every symmetry check below as well;
- mirror symmetry of the shape: the rim probes of the file (at 0, 90, 180 and
  270 degrees about the axis) at x+ and x-, and at z+ and z-, move alike (the
  inward radial and the axial displacement) and not azimuthally, to 1e-9 of
  the rim's largest inward motion, which must exceed 0.05 (measured 0.355;
  differences 1e-11, azimuthal 2e-13);
- four-fold symmetry: the x and the z probes agree to 1e-3 of the rim's
  inward motion (measured 1.2e-4), not to round-off: with velocity faces on
  both tangential axes the viscous solve gives a component the quadratic wall
  closure on its first tangential axis and the linear one on the second
  (doc/fluid.md), so u_x and u_z see different side walls. With periodic side
  faces the x and z probes agree to all 10 written digits (checked by hand
  for 10 steps; not the paper's boundaries, so not run here);
- 2 ranks against 1 (the mpirun=2 variant, given the 1-rank test's WORKDIR,
  which ctest runs first as a fixture): every step's time, axial COM position
  and velocity, strain and kinetic energy and rim and apex displacements
  equal to 1e-8 of each quantity's largest value (measured: 6.6e-11, the
  10 written digits). Independent of the pinned <U>: a parallel defect that
  moves <U> by less than the pin's 1e-3 fails here.
Usage: swimmer_3d_bell.py FDAS_BINARY WORKDIR [RANKS [ONE_RANK_WORKDIR]]
"""
import math
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from swimming_sweep import override_block  # noqa: E402

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
RANKS = int(sys.argv[3]) if len(sys.argv) > 3 else 1
ONE_RANK = os.path.abspath(sys.argv[4]) if len(sys.argv) > 4 else None
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
# <U> of period 1 on 1 rank when the test was written.
U_PINNED, U_TOLERANCE = 0.453185, 1e-3
T = 0.5
R1 = 0.5  # the bell radius (Semi-axis R1 = R3)
RANKS_TOLERANCE = 1e-8  # 2 ranks against 1, of each quantity's largest value
SYMMETRY = 1e-9  # round-off bound of the mirror symmetries x -> -x, z -> -z
QUARTER = 1e-3  # bound of the x <-> z asymmetry of the side walls' closure
failed = []


def check(ok, what):
    print(("ok:     " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failed.append(what)


def read_statistics(path):
    with open(path) as f:
        lines = [l.split() for l in f if not l.startswith("#")]
    return {name: [float(r[i]) for r in lines[1:]] for i, name in enumerate(lines[0])}


PERIOD = "Solid/Actuation/Stretch fields/alternating surfaces/Period"
OVERRIDES = {
    "End time": T,
    PERIOD: T,
    "Postprocess/swimming/Period": T,
    "Fluid/Grid/Cells along x": 25,
    "Solid/Geometry/bell/Global refinements": 2,
    "Solid/Geometry/bell/Cells across thickness": 1,
    "Fluid/FFTW planning": "estimate",
    "Output/Statistics interval": 1,
    "Output/Terminal interval": 1000,
    "Postprocess/List of postprocessors": "solid statistics, swimming, point values",
}

shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
with open(os.path.join(ROOT, "prm", "paper", "fig12_jellyfish_bell.prm")) as f:
    text = f.read()
directory = os.path.join(WORK, "bell-output")
text += "\n# ---- swimmer_3d_bell.py ----\n"
for path, value in dict(OVERRIDES, **{"Output/Directory": directory}).items():
    text += override_block(path, value)
prm = os.path.join(WORK, "bell.prm")
with open(prm, "w") as f:
    f.write(text)
cmd = [FDAS, prm]
if RANKS > 1:
    cmd = ["mpirun", "-np", str(RANKS), "--oversubscribe"] + cmd
start = time.time()
p = subprocess.run(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   text=True)
wall = time.time() - start
with open(os.path.join(WORK, "log.txt"), "w") as f:
    f.write(p.stdout)
m = re.search(r"^swimming: (\d+) complete period\(s\) of T = (\S+)$", p.stdout, re.M)
check(p.returncode == 0 and m is not None and int(m.group(1)) == 1 and
      float(m.group(2)) == T and ("%d MPI rank(s)" % RANKS) in p.stdout,
      "the coarse bell runs one complete period of T = %g on %d rank(s) "
      "(exit %d, %.0f s)" % (T, RANKS, p.returncode, wall))
if p.returncode != 0 or m is None:
    print(p.stdout[-3000:])
    sys.exit(1)

m = re.search(r"^swimming: period 1: <U> = (\S+),", p.stdout, re.M)
U = float(m.group(1)) if m else math.nan
m = re.search(r"^result: swimming <U> last_period = (\S+) ", p.stdout, re.M)
U = float(m.group(1)) if m else U  # six digits
check(abs(U / U_PINNED - 1) < U_TOLERANCE,
      "<U> of period 1 = %g (pinned %g, %g relative)" % (U, U_PINNED, U_TOLERANCE))

s = read_statistics(os.path.join(directory, "statistics.txt"))
t, y, vy = s["time"], s["com_y"], s["com_velocity_y"]
distance = y[-1] - y[0]
peak = max(abs(v) for v in vy)
check(U > 0 and distance > 0.1 * R1 and U > 0.1 * peak,
      "apex first (+y): <U> = %.3g > 0, net distance %.3g above R1/10, <U> above "
      "a tenth of the peak COM velocity %.3g" % (U, distance, peak))
power = [v for ti, v in zip(t, vy) if 0 < ti <= T / 2]
recovery = [v for ti, v in zip(t, vy) if T / 2 < ti]
check(min(power) > 0 and min(recovery) < 0,
      "forward throughout the power stroke (min COM velocity %.3g), a backward "
      "rebound after the switch-off (min %.3g)" % (min(power), min(recovery)))

offset = max(math.hypot(x, z) for x, z in zip(s["com_x"], s["com_z"]))
lateral = max(math.hypot(a, b) for a, b in zip(s["com_velocity_x"], s["com_velocity_z"]))
check(offset < SYMMETRY * R1,
      "the COM stays on the axis: largest distance %.2g = %.2g R1 (bound %g R1)"
      % (offset, offset / R1, SYMMETRY))
check(lateral < SYMMETRY * peak,
      "lateral COM velocity: largest %.2g = %.2g of the peak axial one (bound %g)"
      % (lateral, lateral / peak, SYMMETRY))

# The rim probes at angle phi about the y axis: inward radial, axial and
# azimuthal displacement. The mirror pairs (x+, x-) and (z+, z-) agree to
# round-off, the two pairs only to the side walls' closure (see above).
probes = {"rim_x+": 0, "rim_z+": 90, "rim_x-": 180, "rim_z-": 270}
mirror, azimuthal, quarter, inward = 0, 0, 0, 0
for k in range(len(t)):
    v = []
    for name, phi in probes.items():
        c, sn = math.cos(math.radians(phi)), math.sin(math.radians(phi))
        ux, uy, uz = (s["u_%s(%s)" % (a, name)][k] for a in "xyz")
        v.append((-(c * ux + sn * uz), uy, -sn * ux + c * uz))
    inward = max(inward, v[0][0])
    for a, b in ((0, 2), (1, 3)):
        mirror = max(mirror, abs(v[a][0] - v[b][0]), abs(v[a][1] - v[b][1]))
    azimuthal = max([azimuthal] + [abs(w[2]) for w in v])
    quarter = max(quarter, abs(v[0][0] - v[1][0]), abs(v[0][1] - v[1][1]))
check(inward > 0.05 and max(mirror, azimuthal) < SYMMETRY * inward,
      "mirror symmetry: the rim moves in by up to %.3g; opposite rim probes "
      "differ by %.2g, azimuthal displacement %.2g at most (bound %g of the "
      "inward motion)" % (inward, mirror, azimuthal, SYMMETRY))
check(quarter < QUARTER * inward,
      "four-fold symmetry: rim probes 90 degrees apart differ by %.2g = %.2g of "
      "the inward motion (bound %g)" % (quarter, quarter / inward, QUARTER))

if ONE_RANK is not None:
    path = os.path.join(ONE_RANK, "bell-output", "statistics.txt")
    if not os.path.exists(path):
        check(False, "2 ranks against 1: no %s (run the test swimmer_3d_bell "
                     "first; ctest does, as a fixture)" % path)
    else:
        one = read_statistics(path)
        columns = ["time", "com_y", "com_velocity_y", "strain_energy", "kinetic_energy",
                   "u_x(rim_x+)", "u_y(rim_x+)", "u_z(rim_z+)", "u_y(apex)"]
        same = len(one["time"]) == len(t)
        worst = 0
        for c in columns if same else []:
            scale = max(abs(v) for v in one[c])
            worst = max(worst, max(abs(a - b) for a, b in zip(one[c], s[c])) / scale)
        check(same and worst < RANKS_TOLERANCE,
              "2 ranks against 1: %d and %d statistics rows; time, axial COM, energies "
              "and probes differ by %.2g of their largest values at most (bound %g)"
              % (len(one["time"]), len(t), worst, RANKS_TOLERANCE))

print("swimmer_3d_bell (%d rank(s), fdas %.0f s): %s" % (
    RANKS, wall, "all checks passed" if not failed else
    "%d check(s) failed" % len(failed)))
sys.exit(1 if failed else 0)
