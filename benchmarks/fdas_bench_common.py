"""Helpers shared by the benchmark drivers in this folder (run with /usr/bin/python3)."""
import os
import re
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# FDAS_BINARY runs a copy of fdas (with its libfdas.so beside it), so that a long
# run survives rebuilding build/ while it goes on.
FDAS = os.environ.get("FDAS_BINARY", os.path.join(ROOT, "build", "fdas"))
SCRATCH = os.path.join(ROOT, "build", "bench-scratch")

RESULT_RE = re.compile(
    r"^result:\s*(.+?)\s*=\s*(\S+)\s+reference\s*=\s*(\S+)\s+relative_error\s*=\s*(\S+)")


def set_entry(text, name, value):
    """Replaces the first 'set <name> = ...' line (keeping its indentation)."""
    pattern = re.compile(r"^(\s*set\s+" + re.escape(name) + r"\s*=).*$", re.M)
    new, n = pattern.subn(lambda m: m.group(1) + " " + str(value), text, count=1)
    if n != 1:
        raise RuntimeError("entry '%s' not found" % name)
    return new


def run_fdas(prm_text, tag, ranks=1, extra_env=None):
    """Writes prm_text to SCRATCH/tag.prm with Output/Directory SCRATCH/tag-out,
    runs fdas, returns (wall seconds, stdout text)."""
    wall, _, out, _ = run_fdas_timed(prm_text, tag, ranks, extra_env)
    return wall, out


def run_fdas_timed(prm_text, tag, ranks=1, extra_env=None, ok_codes=(0,)):
    """As run_fdas, but returns (wall seconds, CPU seconds (user + system of the child
    process tree), stdout text, exit code); raises unless the exit code is in ok_codes
    (fdas: 1 input error, 2 numerical failure, 4 a 'check:' tolerance of the scene's
    reference comparison failed, with the result lines complete)."""
    wall, usage, out, code = run_fdas_usage(prm_text, tag, ranks, extra_env, ok_codes)
    return wall, usage.ru_utime + usage.ru_stime, out, code


def run_fdas_usage(prm_text, tag, ranks=1, extra_env=None, ok_codes=(0,)):
    """As run_fdas_timed, but returns the child's resource usage (os.wait4) in place of
    the CPU seconds: ru_maxrss is the peak resident set (kB) of the largest process
    (one rank under mpirun)."""
    os.makedirs(SCRATCH, exist_ok=True)
    outdir = os.path.join(SCRATCH, tag + "-out")
    prm_text = set_entry(prm_text, "Directory", outdir)
    prm = os.path.join(SCRATCH, tag + ".prm")
    with open(prm, "w") as f:
        f.write(prm_text)
    cmd = [FDAS, prm]
    env = dict(os.environ)
    env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
                "OMP_NUM_THREADS": "1"})
    if "FDAS_BINARY" in os.environ:
        env["LD_LIBRARY_PATH"] = os.path.dirname(os.path.abspath(FDAS))
    if extra_env:
        env.update(extra_env)
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
    log = os.path.join(SCRATCH, tag + ".log")
    t0 = time.perf_counter()
    with open(log, "w") as f:
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, cwd=SCRATCH)
        _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    with open(log) as f:
        out = f.read()
    if p.returncode not in ok_codes:
        raise RuntimeError("fdas failed (%d) for %s:\n%s" % (p.returncode, tag, out[-3000:]))
    return wall, usage, out, p.returncode


def git_commit():
    """The short commit of the tree, marked if source, include or prm/benchmarks differ."""
    try:
        c = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                           stdout=subprocess.PIPE, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "diff", "--quiet", "HEAD", "--",
                                "source", "include", "prm/benchmarks"]).returncode != 0
        return c + ("+local changes" if dirty else "")
    except Exception:
        return "unknown"


def failure_line(out):
    """fdas's one-line diagnosis of a stopped run (input error, numerical failure, failed
    check), None if it completed."""
    lines = [l for l in out.splitlines() if re.match(
        r"fdas: (Input error|Numerical failure|input error|error|benchmark check failed)", l)]
    return lines[-1] if lines else None


def parse_results(out):
    res = {}
    for line in out.splitlines():
        m = RESULT_RE.match(line.strip())
        if m:
            name, val, ref, err = m.groups()
            res[name] = (float(val), None if ref == "none" else float(ref),
                         None if err == "none" else float(err))
    return res


def machine():
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, text=True).stdout
        model = [l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("Model name")]
        cpus = [l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("CPU(s)")]
        return "%s, %s vCPU" % (model[0] if model else "?", cpus[0] if cpus else "?")
    except Exception:
        return "unknown"


def write_doc(lines, doc, discussion):
    """Writes the generated lines to doc/..., followed by the hand-written reading
    benchmarks/DISCUSSION (if it exists)."""
    disc = os.path.join(ROOT, "benchmarks", discussion)
    if os.path.exists(disc):
        with open(disc) as f:
            lines = lines + [f.read().rstrip(), ""]
    with open(doc, "w") as f:
        f.write("\n".join(lines))
    print("%s: wrote %s" % (os.path.basename(discussion).replace("_discussion.md", ""), doc))
