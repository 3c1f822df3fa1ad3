#!/usr/bin/python3
"""ctest output_directory_policy: a run in a used output directory removes the files
the earlier run wrote (listed in fdas-files.txt) and only those.

- run 1 (1 rank, 8 fluid snapshots) lists every file it wrote, and only those;
- a user's file put beside them survives run 2; run 2 (3 snapshots) removes run 1's
  snapshots 3..8, so the directory holds run 2's files, the user's file and the list;
  the header names what was removed and what was kept;
- run 3 on 2 ranks: the pieces of every rank are listed;
- run 4 killed with SIGKILL mid-run leaves a list of what it had written, which run 5
  removes;
- a list that names a path outside the directory ('../x', '/abs') removes nothing.

Usage: output_directory_policy.py FDAS_BINARY WORKDIR
"""
import os
import shutil
import signal
import subprocess
import sys
import time

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
OUT = os.path.join(WORK, "out")
failed = []


def check(ok, what):
    print("%s %s" % ("OK" if ok else "FAILED", what))
    if not ok:
        failed.append(what)


def scene(end_time, steps_between=1):
    return """set Dimension = 2
set End time = %g
set Time step = 0.05
set Enable solid = false
set Enable fluid = true
subsection Output
  set Directory = %s
  set Statistics interval = %d
end
subsection Fluid
  set Reynolds number = 10
  set FFTW planning = estimate
  set Initial velocity = -cos(x)*sin(y); sin(x)*cos(y)
  subsection Grid
    set Box size = 6.283185307179586, 6.283185307179586
    set Cells along x = 16
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics, fluid visualization
end
""" % (end_time, OUT, steps_between)


def run(end_time, ranks=1, name="scene.prm"):
    prm = os.path.join(WORK, name)
    with open(prm, "w") as f:
        f.write(scene(end_time))
    cmd = [FDAS, prm]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=WORK)
    if p.returncode != 0:
        print(p.stdout[-2000:], p.stderr[-2000:])
    return p


def listed():
    with open(os.path.join(OUT, "fdas-files.txt")) as f:
        return set(line.strip() for line in f if line.strip())


def present():
    return set(os.listdir(OUT)) - {"fdas-files.txt"}


def snapshots(names):
    return sorted(n for n in names if n.startswith("fluid-") and n.endswith(".pvtr"))


# Run 1: 8 steps, a snapshot each.
p = run(0.4)
check(p.returncode == 0, "run 1 succeeds")
first = present()
check(listed() == first, "run 1 lists exactly the files it wrote (%d)" % len(first))
check(len(snapshots(first)) == 9, "run 1 wrote 9 snapshots (t = 0 .. 0.4)")
check("new list fdas-files.txt" in p.stdout, "run 1's header: a new list")

# Run 2 in the same directory, a user's file beside: 3 steps.
with open(os.path.join(OUT, "notes.txt"), "w") as f:
    f.write("mine\n")
p = run(0.15)
check(p.returncode == 0, "run 2 succeeds")
now = present()
check("notes.txt" in now, "the user's file is kept")
check(snapshots(now) == ["fluid-%05d.pvtr" % i for i in range(4)],
      "run 1's snapshots 4..8 are gone, run 2's 0..3 are there")
check(listed() == now - {"notes.txt"}, "run 2 lists exactly its own files")
check("removed %d file(s) of the earlier run" % len(first) in p.stdout and
      "1 other file(s) in the directory are kept" in p.stdout,
      "run 2's header: what was removed and what was kept")

# Run 3 on two ranks: every rank's pieces are listed.
p = run(0.1, ranks=2)
check(p.returncode == 0, "run 3 (2 ranks) succeeds")
now = present()
pieces = set(n for n in now if n.endswith(".vtr"))
check(pieces == set("fluid-%05d.%d.vtr" % (i, r) for i in range(3) for r in range(2)),
      "run 3 left both ranks' pieces of its 3 snapshots only")
check(listed() == now - {"notes.txt"}, "run 3 lists both ranks' files")

# Run 4 killed with SIGKILL: what it wrote so far is listed.
prm = os.path.join(WORK, "long.prm")
with open(prm, "w") as f:
    f.write(scene(1000.0))
proc = subprocess.Popen([FDAS, prm], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                        env=ENV, cwd=WORK)
deadline = time.time() + 60
while time.time() < deadline and len(snapshots(present())) < 12:
    time.sleep(0.05)
time.sleep(0.2)
proc.send_signal(signal.SIGKILL)
proc.wait()
killed = present()
check(len(snapshots(killed)) >= 12, "run 4 wrote snapshots before it was killed")
# The list lags by at most the step being written when the kill came.
missing = killed - {"notes.txt"} - listed()
check(len(missing) <= 3, "run 4's list names what it wrote (%d not yet)" % len(missing))
p = run(0.05)
now = present()
check(p.returncode == 0 and
      snapshots(now - missing) == ["fluid-00000.pvtr", "fluid-00001.pvtr"],
      "run 5 removed the killed run's listed snapshots")
leftover = set(n for n in now - listed() - {"notes.txt"})
check(leftover == missing - listed(), "only files the killed run had not listed remain")

# A list naming paths outside the directory removes nothing there.
outside = os.path.join(WORK, "outside.txt")
with open(outside, "w") as f:
    f.write("x\n")
with open(os.path.join(OUT, "fdas-files.txt"), "a") as f:
    f.write("../outside.txt\n%s\n" % outside)
p = run(0.05)
check(p.returncode == 0 and os.path.exists(outside),
      "a list naming '../outside.txt' or an absolute path removes nothing outside")

print("output_directory_policy: %s" % ("all checks passed" if not failed else
                                       "%d FAILED" % len(failed)))
sys.exit(1 if failed else 0)
