#!/usr/bin/python3
"""ctest checkpoint_restart: a run stopped and resumed is the run that was not stopped.

For a solid-only scene (CSM3's bar, Newmark, the tangent reused across steps), a
fluid-only scene (the DFG cylinder, a rigid body) and a coupled one (the Turek-Hron
FSI2 beam behind its cylinder, the swimming postprocessor's running sums), on RANKS
ranks:
- the uninterrupted run writes checkpoints every 7 steps and one at the end;
- the same scene stopped by SIGTERM at step 10 (delivered by fdas itself through
  FDAS_TEST_SIGNAL_AT_STEP, so the step is exact) exits with 143, says where it stopped
  and how to resume, and leaves a complete checkpoint of step 10 and no partial one;
- `fdas --resume DIR` then ends with bit-identical state (the final checkpoint's
  state.bin, every field and history at full precision), the same statistics.txt
  byte for byte, the same ParaView series (.pvd) and last snapshot files.
On one rank also the coarse jellyfish bell (18 steps), whose indefinite tangents
take the 'direct' solver's LU path (resumed with LU from the start), and the same
bell with 'lagged-direct' (the factor of an earlier tangent restored) and a threaded
assembly; and the bell assembled on two threads is the bell on one, byte for byte. On
several ranks a coupled run with 'lagged-direct' (a MUMPS factor) resumes and ends
where the uninterrupted one does, to 1e-6.
For the coupled scene also:
- a run killed with SIGKILL in the middle of its second checkpoint (after the data,
  before the swap: FDAS_TEST_KILL_IN_CHECKPOINT=2) resumes from the first one, and ends
  bit-identical too;
and on one rank (the rest does not depend on the rank count):
- resuming with a .prm that changes the discretization is refused (exit 1) naming the
  entry; one that changes only End time (and the solid's assembly threads) is accepted
  and continues;
- resuming on another number of ranks is refused naming the count; a directory without
  a checkpoint is refused, and so is a truncated state.bin (before its header's sizes
  are allocated).

On several ranks the solids use the deterministic cg-amg solver: MUMPS (the 'direct'
solver there) is not reproducible from run to run.

Usage: checkpoint_restart.py FDAS_BINARY WORKDIR RANKS
"""
import filecmp
import glob
import os
import re
import shutil
import subprocess
import sys

FDAS, WORK, RANKS = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), int(sys.argv[3])
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "benchmarks"))
from swimming_sweep import override_block  # noqa: E402

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
for k in ("FDAS_TEST_SIGNAL_AT_STEP", "FDAS_TEST_KILL_IN_CHECKPOINT"):
    ENV.pop(k, None)
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
failed = []


def check(ok, what):
    print("%s %s" % ("OK" if ok else "FAILED", what))
    if not ok:
        failed.append(what)


def set_entry(text, name, value):
    """Sets the first 'set NAME = ...' line."""
    new, n = re.subn(r"(?m)^(\s*set %s\s*=).*$" % re.escape(name), r"\g<1> %s" % value, text, count=1)
    assert n == 1, name
    return new


def from_test_prm(name, end_time, postprocessors, extra=""):
    with open(os.path.join(SOURCE, "tests", name)) as f:
        text = f.read()
    text = set_entry(text, "End time", end_time)
    text = set_entry(text, "List of postprocessors", postprocessors)
    text = set_entry(text, "Verbosity", "normal")
    return text + """
subsection Checkpoint
  set Interval = 7
  set At end   = true
end
""" + extra


SCENES = {
    # 60 steps of dt 0.005; the tangent of a step is reused by the next ones.
    "solid": from_test_prm("csm3.prm", 0.1, "solid statistics, point values, visualization", """
subsection Solid
  subsection Solver
    set Tangent update = when slow
  end
end
subsection Postprocess
  subsection visualization
    set Interval = 0.02
  end
end
"""),
    # 16 steps of dt 0.05 past the cylinder (a rigid body with its force history).
    "fluid": from_test_prm("fluid_scene_cylinder_short.prm", 0.8, "fluid statistics, fluid visualization", """
subsection Postprocess
  subsection fluid visualization
    set Output interval = 0.2
  end
end
"""),
    # 16 steps of dt 0.01: the beam in the flow (Newton reusing its tangent), the
    # cylinder, the swimming postprocessor's period sums.
    "coupled": from_test_prm("coupled_fsi2_coarse.prm", 0.16,
                             "fluid statistics, solid statistics, swimming, visualization, fluid visualization", """
subsection Postprocess
  subsection swimming
    set Period = 0.05
  end
  subsection visualization
    set Interval = 0.04
  end
  subsection fluid visualization
    set Output interval = 0.04
  end
end
"""),
}


# On one rank: 18 steps of the coarse jellyfish bell of swimmer_3d_bell.py, whose
# contraction makes its tangents indefinite from the second on: the 'direct'
# solver falls back from Cholesky to LU (SparseLU, its analysis kept) and the
# resumed run, LU from the start, must factorize exactly as the uninterrupted one.
if RANKS == 1:
    with open(os.path.join(SOURCE, "prm", "paper", "fig12_jellyfish_bell.prm")) as f:
        bell = f.read() + "\n"
    for path, value in {
            "End time": 0.06,
            "Solid/Actuation/Stretch fields/alternating surfaces/Period": 0.5,
            "Fluid/Grid/Cells along x": 25,
            "Solid/Geometry/bell/Global refinements": 2,
            "Solid/Geometry/bell/Cells across thickness": 1,
            "Fluid/FFTW planning": "estimate",
            "Output/Statistics interval": 1,
            "Postprocess/List of postprocessors": "solid statistics, point values"}.items():
        bell += override_block(path, value)
    SCENES["bell"] = bell + """
subsection Checkpoint
  set Interval = 7
  set At end   = true
end
"""
    # The same with 'lagged-direct' (GMRES preconditioned by the LU factor of an
    # earlier tangent: the checkpoint holds that tangent's values, and the resumed
    # run factorizes them) and a threaded assembly.
    SCENES["bell-lagged"] = SCENES["bell"] + """
subsection Solid
  subsection Solver
    set Linear solver = lagged-direct
    set Linear solver tolerance = 1e-6
    set Assembly threads = 2
  end
end
"""

# On several ranks 'direct' is MUMPS, whose parallel factorization schedules its work
# dynamically: two uninterrupted runs already differ in the last digits (from the first
# step). Bit-identity is then checked with a deterministic solver (doc/restart.md).
if RANKS > 1:
    for name in ("solid", "coupled"):
        SCENES[name] += """
subsection Solid
  subsection Solver
    set Linear solver = cg-amg
  end
end
"""


def command(args, ranks=RANKS):
    cmd = [FDAS] + args
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    return cmd


def run(args, env_extra=None, ranks=RANKS):
    env = dict(ENV, **(env_extra or {}))
    p = subprocess.run(command(args, ranks), capture_output=True, text=True, env=env, cwd=WORK)
    return p


def write_scene(name, text, out):
    prm = os.path.join(WORK, name + ".prm")
    with open(prm, "w") as f:
        f.write(set_entry(text, "Directory", out))
    return prm


def same_content(fa, fb):
    """Equal bytes, apart from the date line deal.II writes into .pvd and .vtu files."""
    if not (os.path.exists(fa) and os.path.exists(fb)):
        return False
    if filecmp.cmp(fa, fb, shallow=False):
        return True
    # Only VTK files carry the date line (the regular expression on a binary
    # file that differs, e.g. state.bin, would take minutes).
    if not fa.endswith((".pvd", ".vtu", ".pvtu", ".vtr", ".pvtr", ".vtk")):
        return False
    strip = lambda f: re.sub(rb"[^\n]*(generated|produced) by the deal.II library on[^\n]*", b"",
                             open(f, "rb").read())
    return strip(fa) == strip(fb)


def fdas_lines(text):
    return " / ".join(l for l in text.strip().splitlines() if l.startswith("fdas:")).replace(WORK, "WORK")


def same_files(a, b, what):
    """statistics, series and the final checkpoint's state identical."""
    ok = True
    for rel in ["statistics.txt", "checkpoint/state.bin"] + \
            sorted(os.path.basename(p) for p in glob.glob(os.path.join(a, "*.pvd"))):
        fa, fb = os.path.join(a, rel), os.path.join(b, rel)
        if not same_content(fa, fb):
            print("  differs: " + rel)
            ok = False
    # The last snapshot of every series (binary VTK pieces).
    for pvd in glob.glob(os.path.join(a, "*.pvd")):
        last = re.findall(r'file="([^"]+)"', open(pvd).read())[-1]
        stem = os.path.splitext(last)[0]
        for f in glob.glob(os.path.join(a, stem + "*")):
            g = os.path.join(b, os.path.basename(f))
            if not same_content(f, g):
                print("  differs: " + os.path.basename(f))
                ok = False
    check(ok, what)


def info_step(out):
    with open(os.path.join(out, "checkpoint", "info.txt")) as f:
        return int(re.search(r"step (\d+)", f.read()).group(1))


for name, text in SCENES.items():
    full = os.path.join(WORK, name + "-full")
    cut = os.path.join(WORK, name + "-cut")
    p = run([write_scene(name + "-full", text, full)])
    check(p.returncode == 0, "%s: the uninterrupted run ends normally (exit %d)" % (name, p.returncode))
    if p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
        continue
    prm = write_scene(name + "-cut", text, cut)
    p = run([prm], {"FDAS_TEST_SIGNAL_AT_STEP": "10"})
    message = fdas_lines(p.stderr)
    check(p.returncode == 143, "%s: SIGTERM at step 10 exits with 143 (got %d)" % (name, p.returncode))
    check("stopped by SIGTERM after step 10" in message and "fdas --resume WORK/%s-cut" % name in message,
          "%s: the last line says where it stopped and how to resume: %s" % (name, message))
    check(info_step(cut) == 10 and not os.path.exists(os.path.join(cut, "checkpoint.new"))
          and not os.path.exists(os.path.join(cut, "checkpoint.old")),
          "%s: a complete checkpoint of step 10, no partial one" % name)
    p = run(["--resume", cut])
    check(p.returncode == 0 and "resumed from" in p.stdout,
          "%s: --resume continues (exit %d)" % (name, p.returncode))
    if p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
    same_files(full, cut, "%s: resumed run bit-identical to the uninterrupted one "
               "(state, statistics.txt, series, last snapshot)" % name)

# The threaded assembly adds the cells in one order: the bell assembled on two
# threads is the bell assembled on one, bit for bit.
if RANKS == 1:
    threads = os.path.join(WORK, "bell-threads")
    p = run([write_scene("bell-threads", SCENES["bell"] + override_block(
        "Solid/Solver/Assembly threads", 2), threads)])
    check(p.returncode == 0 and all(
        same_content(os.path.join(WORK, "bell-full", f), os.path.join(threads, f))
        for f in ("statistics.txt", os.path.join("checkpoint", "state.bin"))),
          "bell: 'Assembly threads = 2' ends in the state (checkpoint state.bin) and "
          "statistics.txt of one thread, byte for byte")

# On several ranks 'lagged-direct' preconditions with a MUMPS factor (not
# reproducible bit for bit): a resumed coupled run restores the factor's matrix and
# ends where the uninterrupted one does, to 1e-6.
if RANKS > 1:
    lagged_text = SCENES["coupled"] + override_block("Solid/Solver/Linear solver",
                                                     "lagged-direct") + override_block(
        "Solid/Solver/Linear solver tolerance", "1e-10")
    full_l, cut_l = os.path.join(WORK, "lagged-full"), os.path.join(WORK, "lagged-cut")
    p1 = run([write_scene("lagged-full", lagged_text, full_l)])
    p2 = run([write_scene("lagged-cut", lagged_text, cut_l)], {"FDAS_TEST_SIGNAL_AT_STEP": "10"})
    p3 = run(["--resume", cut_l])

    def last_row(d):
        rows = [l.split() for l in open(os.path.join(d, "statistics.txt"))
                if l.strip() and not l.startswith("#")]
        return [float(v) for v in rows[-1]] if rows else []

    a, b = (last_row(full_l), last_row(cut_l)) if p1.returncode == p3.returncode == 0 else ([], [1])
    check(p2.returncode == 143 and len(a) == len(b) and all(
        abs(x - y) <= 1e-6 * max(abs(x), abs(y)) + 1e-12 for x, y in zip(a, b)),
          "coupled, 'lagged-direct' with MUMPS: the resumed run ends where the uninterrupted "
          "one does (last statistics row to 1e-6)")

# Killed inside its second checkpoint (step 14): the first one (step 7) remains.
text = SCENES["coupled"]
killed = os.path.join(WORK, "coupled-killed")
p = run([write_scene("coupled-killed", text, killed)], {"FDAS_TEST_KILL_IN_CHECKPOINT": "2"})
check(p.returncode != 0 and info_step(killed) == 7 and os.path.isdir(os.path.join(killed, "checkpoint.new")),
      "SIGKILL in the second checkpoint: the first (step 7) is intact beside the partial one")
p = run(["--resume", killed])
check(p.returncode == 0 and "at step 7," in p.stdout, "it resumes from step 7")
same_files(os.path.join(WORK, "coupled-full"), killed, "and ends bit-identical to the uninterrupted run")
check(not os.path.exists(os.path.join(killed, "checkpoint.new")), "the partial checkpoint is gone")

if RANKS > 1:
    # The checks below do not depend on the rank count (the 1-rank test runs them).
    print("%d check(s) failed" % len(failed) if failed else "all checks passed")
    sys.exit(1 if failed else 0)

# A changed discretization is refused, naming the entry; End time may change.
full = os.path.join(WORK, "coupled-full")
changed = write_scene("coupled-changed", set_entry(text, "Reynolds number", 200), full)
p = run(["--resume", full, changed])
check(p.returncode == 1 and "Fluid/Reynolds number" in p.stderr,
      "a changed Reynolds number is refused: " + fdas_lines(p.stderr))
changed = write_scene("coupled-refined", set_entry(text, "Cells along x", 110), full)
p = run(["--resume", full, changed])
check(p.returncode == 1 and "Fluid/Grid/Cells along x" in p.stderr,
      "a changed grid is refused: " + fdas_lines(p.stderr))
longer = write_scene("coupled-longer", set_entry(text, "End time", 0.2) + override_block(
    "Solid/Solver/Assembly threads", 2), full)
p = run(["--resume", full, longer])
rows = [l for l in open(os.path.join(full, "statistics.txt")) if l.strip() and not l.startswith("#")]
check(p.returncode == 0 and abs(float(rows[-1].split()[1]) - 0.2) < 1e-9 and info_step(full) == 20,
      "a larger End time (and other assembly threads) continues the finished run to "
      "t = 0.2 (step 20)")

# Another number of ranks, or no checkpoint: refused.
other = 1 if RANKS > 1 else 2
p = run(["--resume", full], ranks=other)
check(p.returncode == 1 and ("written by %d MPI rank" % RANKS) in p.stderr
      and ("mpirun -np %d" % RANKS) in p.stderr,
      "resuming on %d rank(s) is refused: %s" % (other, fdas_lines(p.stderr)))
empty = os.path.join(WORK, "empty")
os.makedirs(empty)
p = run(["--resume", empty])
check(p.returncode == 1 and "no checkpoint" in p.stderr,
      "a directory without a checkpoint is refused: " + fdas_lines(p.stderr))

# A truncated state.bin is refused before its header's sizes are allocated.
damaged = os.path.join(WORK, "damaged")
shutil.copytree(full, damaged)
state = os.path.join(damaged, "checkpoint", "state.bin")
with open(state, "r+b") as f:
    f.truncate(os.path.getsize(state) // 2)
p = run(["--resume", damaged])
check(p.returncode == 1 and "a truncated or damaged checkpoint" in p.stderr,
      "a truncated checkpoint is refused: " + fdas_lines(p.stderr))

print("%d check(s) failed" % len(failed) if failed else "all checks passed")
sys.exit(1 if failed else 0)
