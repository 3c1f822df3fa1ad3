#!/usr/bin/python3
"""Parameter sweep of a swimmer scene: run, collect period averages, CSV, plot.

Takes a scene (.prm with the `swimming` postprocessor), one parameter and a list
of values, and runs one fdas per value: a queue of --jobs runs at a time (default:
the machine's cores / --ranks), started in the order given (list the longest
first). Each point lives in WORKDIR/NAME/<value>/ (its scene.prm, log.txt, the
run's output in run/ and, once finished, result.json); a rerun skips the points
whose result.json matches their scene's entries (comments do not count), so an
interrupted sweep resumes where it stopped and a finished one only re-collects. The results (per point: <U>, <E>,
E_f, the mean power P = E_f / T, eta, C_d, C_w of the last period, the spread of
<U> over the last three periods, the fraction of the last period spent moving
backwards, the period from which the motion was periodic, wall time) go to a CSV and a plot of <U>, P and eta against the parameter.

Parameters are given by their path in the .prm ('Solid/Material model/
neo-Hookean/Shear modulus'); the value is written as an override block at the end
of the scene (ParameterHandler keeps the last 'set'). --set PATH=EXPR sets
further entries from the swept value v (a Python expression), e.g. the period of
the `swimming` postprocessor and the end time when the actuation period is swept:

  benchmarks/swimming_sweep.py prm/paper/fig4_beam_sinusoidal.prm --name T \\
    --parameter "Solid/Actuation/Stretch fields/alternating surfaces/Period" \\
    --values 0.5,1,1.3,2 --set "Postprocess/swimming/Period=v" \\
    --set "End time=10*v" --override "Fluid/Grid/Cells along x=2048" \\
    --csv doc/swimming_sweep_T.csv --plot doc/swimming_sweep_T.png

--override PATH=VALUE applies to every point (the sweep's resolution). A point
that stops (input error, numerical failure) is recorded with its diagnosis.
"""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdas_bench_common import (FDAS, ROOT, failure_line, git_commit,  # noqa: E402
                               machine, parse_results)

PERIOD_RE = re.compile(r"^swimming: period (\d+): <U> = (\S+), <E> = (\S+), "
                       r"E_f = (\S+), eta = (\S+), C_d = (\S+), C_w = (\S+)")
PERIOD_T_RE = re.compile(r"complete period\(s\) of T = (\S+)")
COLUMNS = ["value", "U", "E", "E_f", "P", "eta", "C_d", "C_w", "U_spread",
           "backward", "periods", "periodic_from", "wall_s", "status"]


def override_block(path, value):
    """The .prm text that sets PATH (a/b/entry) to VALUE."""
    parts = [p.strip() for p in path.split("/")]
    text = ""
    for i, s in enumerate(parts[:-1]):
        text += "  " * i + "subsection %s\n" % s
    text += "  " * (len(parts) - 1) + "set %s = %s\n" % (parts[-1], value)
    for i in reversed(range(len(parts) - 1)):
        text += "  " * i + "end\n"
    return text


def prm_values(text):
    """{path: value} of every 'set' in a .prm text (the last one wins)."""
    stack, values = [], {}
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("subsection "):
            stack.append(line[len("subsection "):].strip())
        elif line == "end" and stack:
            stack.pop()
        elif line.startswith("set ") and "=" in line:
            name, value = line[4:].split("=", 1)
            values["/".join(stack + [name.strip()])] = value.strip()
    return values


def fmt(v):
    return ("%.10g" % v) if isinstance(v, float) else str(v)


def point_scene(base, args, value, directory):
    text = base + "\n# ---- swimming_sweep.py overrides ----\n"
    for o in args.override:
        path, val = o.split("=", 1)
        text += override_block(path, val.strip())
    text += override_block(args.parameter, fmt(value))
    for s in args.set:
        path, expr = s.split("=", 1)
        text += override_block(path, fmt(eval(expr, {"math": math},
                                              {"v": value})))
    text += override_block("Output/Directory", os.path.join(directory,
                                                            "run"))
    return text


def periodic_from(U, tolerance=0.02):
    """The first period (1-based) from which the <U> of consecutive periods
    agree to TOLERANCE up to the last one (the rule of the swimming
    postprocessor), or '' if the last two differ."""
    first = len(U)
    while first >= 2 and abs(U[first - 1] - U[first - 2]) <= \
            tolerance * abs(U[first - 1]):
        first -= 1
    return first if first < len(U) else ""


def parse_point(out):
    """Per-point values from an fdas log (the swimming postprocessor's lines)."""
    periods = [tuple(float(x) for x in m.groups()[1:])
               for m in map(PERIOD_RE.match, out.splitlines()) if m]
    T = [float(m.group(1)) for m in map(PERIOD_T_RE.search,
                                        out.splitlines()) if m]
    row = {"periods": len(periods), "T": T[0] if T else "",
           "periodic_from": periodic_from([p[0] for p in periods])}
    if periods:
        U, E, Ef, eta, Cd, Cw = periods[-1]
        last = [p[0] for p in periods[-3:]]
        row.update(U=U, E=E, E_f=Ef, P=Ef / T[0] if T else "", eta=eta,
                   C_d=Cd, C_w=Cw, U_spread=max(last) - min(last))
    return row


def backward_fraction(statistics, T):
    """The fraction of the last full period [k T, (k + 1) T] in which the
    swimmer moves backwards (swim_U < 0: against its mean direction)."""
    if not os.path.exists(statistics):
        return ""
    with open(statistics) as f:
        lines = [l.split() for l in f if not l.startswith("#")]
    names, rows = lines[0], lines[1:]
    if "swim_U" not in names or not rows or not T:
        return ""
    t = [float(r[names.index("time")]) for r in rows]
    u = [float(r[names.index("swim_U")]) for r in rows]
    k = int(t[-1] / T + 1e-9) - 1
    if k < 0:
        return ""
    back = total = 0.0
    for i in range(1, len(t)):
        if k * T <= t[i - 1] and t[i] <= (k + 1) * T + 1e-9:
            dt = t[i] - t[i - 1]
            total += dt
            back += dt * (0.5 * ((u[i] < 0) + (u[i - 1] < 0)))
    return round(back / total, 3) if total > 0 else ""


def run_point(args, base, value):
    directory = os.path.join(args.workdir, args.name, fmt(value))
    os.makedirs(directory, exist_ok=True)
    text = point_scene(base, args, value, directory)
    # A point is finished if its result.json belongs to the scene.prm beside it
    # (the digest stored with it) and that scene sets the same entries to the
    # same values as this one: editing the scene's comments keeps its points.
    def values_digest(t):
        return hashlib.sha1(json.dumps(sorted(prm_values(t).items()))
                            .encode()).hexdigest()
    digest = values_digest(text)
    result = os.path.join(directory, "result.json")
    prm = os.path.join(directory, "scene.prm")
    if os.path.exists(result) and os.path.exists(prm):
        with open(result) as f:
            done = json.load(f)
        with open(prm) as f:
            stored = f.read()
        if (done.get("scene_sha1") in (hashlib.sha1(stored.encode()).hexdigest(),
                                       values_digest(stored)) and
                prm_values(stored) == prm_values(text)):
            row = done["row"]
            log = os.path.join(directory, "log.txt")
            if os.path.exists(log):  # re-read: the analysis may have changed
                with open(log) as f:
                    row.update(parse_point(f.read()))
                row["backward"] = backward_fraction(
                    os.path.join(directory, "run", "statistics.txt"),
                    row.get("T"))
            return row, True
    prm = os.path.join(directory, "scene.prm")
    with open(prm, "w") as f:
        f.write(text)
    cmd = [FDAS, prm]
    if args.ranks > 1:
        cmd = ["mpirun", "-np", str(args.ranks), "--oversubscribe"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    if "FDAS_BINARY" in os.environ:
        env["LD_LIBRARY_PATH"] = os.path.dirname(os.path.abspath(FDAS))
    t0 = time.perf_counter()
    with open(os.path.join(directory, "log.txt"), "w") as log:
        code = subprocess.run(["nice", "-n", str(args.nice)] + cmd,
                              stdout=log, stderr=subprocess.STDOUT, env=env,
                              cwd=directory).returncode
    wall = time.perf_counter() - t0
    with open(os.path.join(directory, "log.txt")) as f:
        out = f.read()
    row = {"value": value, "wall_s": round(wall, 1)}
    row.update(parse_point(out))
    row["backward"] = backward_fraction(
        os.path.join(directory, "run", "statistics.txt"), row.get("T"))
    row["status"] = "ok" if code == 0 else (failure_line(out) or
                                            "exit code %d" % code)
    if code in (0, 2):  # finished, or a numerical failure: both are results
        with open(result, "w") as f:
            json.dump({"scene_sha1": digest, "row": row,
                       "results": parse_results(out)}, f, indent=1)
    return row, False


def plot(rows, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if r.get("U", "") != ""]
    x = [r["value"] for r in ok]
    label = args.label or args.parameter.split("/")[-1]
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2))
    for ax, key, name in zip(axes, ["U", "P", "eta"],
                             ["<U>", "mean power P = E_f / T", "efficiency eta"]):
        y = [abs(r[key]) if key == "U" else r[key] for r in ok]
        ax.plot(x, y, "o-")
        if key == "U":
            ax.errorbar(x, y, yerr=[r["U_spread"] for r in ok], fmt="none",
                        ecolor="0.5", capsize=2)
            name = "|<U>| (bars: spread over the last 3 periods)"
        ax.set_xlabel(label)
        ax.set_title(name, fontsize=9)
        ax.grid(True, alpha=0.3)
    fig.suptitle(args.title or "sweep of %s" % label, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.
                                RawDescriptionHelpFormatter)
    p.add_argument("scene")
    p.add_argument("--name", required=True, help="sweep name (its folder)")
    p.add_argument("--parameter", required=True, help="path of the entry")
    p.add_argument("--values", required=True,
                   help="comma-separated values (numbers, or names)")
    p.add_argument("--set", action="append", default=[],
                   help="PATH=EXPR, EXPR a Python expression in v (the value)")
    p.add_argument("--override", action="append", default=[],
                   help="PATH=VALUE for every point")
    p.add_argument("--jobs", type=int, default=0,
                   help="runs at a time (default cores / ranks)")
    p.add_argument("--ranks", type=int, default=1, help="MPI ranks per run")
    p.add_argument("--nice", type=int, default=10)
    p.add_argument("--workdir", default=os.path.join(ROOT, "build", "sweeps"))
    p.add_argument("--csv", required=True)
    p.add_argument("--plot", default=None)
    p.add_argument("--label", default=None)
    p.add_argument("--title", default=None)
    args = p.parse_args()

    with open(args.scene) as f:
        base = f.read()
    def value(v):
        try:
            return float(v)
        except ValueError:  # a name, e.g. a Profile
            return v.strip()
    values = [value(v) for v in args.values.split(",")]
    jobs = args.jobs or max(1, (os.cpu_count() or 1) // args.ranks)
    rows = {}
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        futures = {pool.submit(run_point, args, base, v): v for v in values}
        for fut in concurrent.futures.as_completed(futures):
            row, cached = fut.result()
            rows[futures[fut]] = row
            print("swimming_sweep %s: %s = %s: <U> = %s, eta = %s, %s%s" % (
                args.name, args.parameter.split("/")[-1], fmt(futures[fut]),
                row.get("U", "-"), row.get("eta", "-"), row["status"],
                " (finished earlier)" if cached else
                " (%.0f s)" % row["wall_s"]), flush=True)
    numeric = all(isinstance(v, float) for v in values)
    rows = [rows[v] for v in (sorted(values) if numeric else values)]
    os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        f.write("# swimming_sweep.py %s: %s; scene %s; overrides %s; sets %s; "
                "commit %s; %s, %d run(s) at a time, %d rank(s) each\n" % (
                    args.name, args.parameter, os.path.relpath(args.scene, ROOT),
                    "; ".join(args.override) or "none",
                    "; ".join(args.set) or "none", git_commit(), machine(),
                    jobs, args.ranks))
        w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r.get(k, "")) for k in COLUMNS})
    if args.plot:
        plot(rows, args)
    print("swimming_sweep %s: wrote %s%s" % (
        args.name, args.csv, " and " + args.plot if args.plot else ""))


if __name__ == "__main__":
    main()
