#!/usr/bin/python3
"""Coupled steps per second, memory and output of the paper's 3D swimmers.
Writes doc/swimming_3d_performance.md.

The plate of Fig. 10 (prm/paper/fig10_plate_undulation.prm: grid 256 x 256 x 64,
plate 84 x 3 x 21, 22440 dofs) and the jellyfish bell of Figs. 12-13
(prm/paper/fig12_jellyfish_bell.prm at its file resolution: grid 100 x 120 x 100,
bell 3840 cells, 15756 dofs), each for --steps steps from rest with every
postprocessor and output setting of the file, on one MPI rank with 'Fluid/Threads'
1 and 2 (the *after* binary also with as many 'Solid/Solver/Assembly threads'; the
*before* binary with 'Linear solver = direct', since it may not know the file's
solver), for one or two fdas binaries (--before: e.g. a copy of an older build,
--after: build/fdas), run back to back. From each run: the parts of a step from
fdas's TimerOutput and its solid summary line (fluid, solid assembly with its
tangent part, the solid's linear setup and solves, the coupling terms of Eq. 13,
the coupling layer, postprocess), steps per second (1 / (fluid + solid +
coupling) per step; and from the terminal's wall clock between the second and the
last step), the maximum resident set size (/usr/bin/time -v), and the size of one
fluid snapshot (all pieces of the last full-grid and slice snapshot; the one at
t = 0 is all zeros and compresses to almost nothing). The postprocess fraction at
the paper's output interval is estimated from the cost of the final snapshot (the
run's 'postprocess' time, which is almost all of it) and the step cost, with the
time step the CFL limit gives once the swimmer moves (the scene file's comment:
about 0.002 for the plate, 0.001-0.002 for the bell).

Runs are kept in build/bench-scratch/swim3d_<case>.json; --render-only re-renders.
Usage: /usr/bin/python3 benchmarks/swimming_3d_performance.py
       [--before /path/to/old/fdas] [--after build/fdas] [--steps 10]
       [--only plate|bell] [--render-only]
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
from swimming_sweep import override_block  # noqa: E402

DOC = os.path.join(ROOT, "doc", "swimming_3d_performance.md")
TARGET = 2.5  # coupled steps per second, plate at 256 x 256 x 64 (issue 9, section 5)
SCENES = {
    # name: (file, first time step, output interval of the fluid snapshots, dt
    #        at that interval once the swimmer moves (the scene file's comment))
    "plate": ("prm/paper/fig10_plate_undulation.prm", 0.005, 0.125, 0.002),
    "bell": ("prm/paper/fig12_jellyfish_bell.prm", 0.005, 0.25, 0.0015),
}


def prm_text(scene, steps, threads, label="after"):
    """The scene file for 'steps' first steps with 'threads' fluid threads; for the
    *after* binary also 'threads' assembly threads, for the *before* binary (which
    knows neither 'Assembly threads' nor 'lagged-direct') the 'direct' solver."""
    path, dt, _, _ = SCENES[scene]
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()
    if label == "before":
        text = re.sub(r"^(\s*set Linear solver\s*=).*$", r"\1 direct", text, flags=re.M)
        text = re.sub(r"^\s*set Linear solver tolerance\s*=.*\n", "", text, flags=re.M)
    else:
        text += "\n" + override_block("Solid/Solver/Assembly threads", threads)
    # The bell's CFL limit shortens its steps after the first: its end time is
    # reached in more steps than 'steps' x dt; 'Maximum steps' is not a
    # parameter, so the end time is chosen for the first steps' dt and the
    # count of steps taken is read back.
    text = set_entry(text, "End time", "%g" % (steps * dt))
    text = set_entry(text, "Terminal interval", 1)
    text += "\n" + override_block("Fluid/Threads", threads)
    return text


def snapshot_bytes(outdir):
    """Bytes of the last full-grid and the last slice fluid snapshot (all pieces and
    the record), and of the last solid snapshot."""
    sizes = {}
    names = os.listdir(outdir) if os.path.isdir(outdir) else []
    for kind, pattern in (("fluid", r"^fluid-(\d+)\."), ("slice", r"^fluid-slice-(\d+)\."),
                          ("solid", r"^solid_(\d+)\.")):
        idx = {}
        for n in names:
            m = re.match(pattern, n)
            if m:
                idx.setdefault(int(m.group(1)), []).append(n)
        if idx:
            last = max(idx)
            sizes[kind] = sum(os.path.getsize(os.path.join(outdir, n)) for n in idx[last])
            sizes[kind + "_count"] = len(idx)
    return sizes


def run(case, scene, label, binary, threads, steps):
    os.makedirs(SCRATCH, exist_ok=True)
    tag = "swim3d_" + case
    outdir = os.path.join(SCRATCH, tag + "-out")
    text = set_entry(prm_text(scene, steps, threads, label), "Directory", outdir)
    prm = os.path.join(SCRATCH, tag + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    env = dict(os.environ)
    env.update({"OMP_NUM_THREADS": "1",
                "LD_LIBRARY_PATH": os.path.dirname(os.path.abspath(binary))})
    log, timelog = os.path.join(SCRATCH, tag + ".log"), os.path.join(SCRATCH, tag + ".time")
    load = os.getloadavg()[0]
    print("%s: %s, %d thread(s), %s ..." % (case, scene, threads, binary), flush=True)
    t0 = time.perf_counter()
    with open(log, "w") as f:
        code = subprocess.call(["/usr/bin/time", "-v", "-o", timelog, binary, prm],
                               stdout=f, stderr=subprocess.STDOUT, env=env, cwd=SCRATCH)
    wall = time.perf_counter() - t0
    with open(log) as f:
        out = f.read()
    if code != 0:
        raise RuntimeError("fdas failed (%d) for %s:\n%s" % (code, case, out[-3000:]))
    with open(timelog) as f:
        tv = f.read()
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1))
    cpu = sum(float(x) for x in re.findall(r"(?:User|System) time \(seconds\): (\S+)", tv))
    row = dict(case=case, scene=scene, binary=binary, threads=threads, wall=wall, cpu=cpu,
               max_rss_kb=rss, load=load, commit=git_commit(), machine=machine(),
               **parse(out))
    m = re.search(r"; tangent assembly (\S+) s", out)
    row["tangent_assembly"] = float(m.group(1)) if m else None
    m = re.search(r"; factorizations (\d+) Cholesky, (\d+) LU", out)
    row["factorizations"] = (int(m.group(1)), int(m.group(2))) if m else None
    walls = [float(w) for w in re.findall(r"^step\s+\d+ .* wall (\S+) s", out, re.M)]
    newton = [int(w) for w in re.findall(r"^step\s+\d+ .* Newton (\d+)", out, re.M)]
    dts = [float(w) for w in re.findall(r"^step\s+\d+ .* dt =\s+(\S+)", out, re.M)]
    # Steps 2 .. N-1: the first step builds the first tangent and plans, the last
    # writes the final snapshot.
    row["wall_rate"] = ((len(walls) - 2) / (walls[-2] - walls[0])
                        if len(walls) >= 4 else None)
    row["newton_steps"], row["dts"] = newton, dts
    row.update(snapshot_bytes(outdir))
    with open(os.path.join(SCRATCH, tag + ".json"), "w") as f:
        json.dump(row, f, indent=1)
    print("%s: wall %.0f s, %s steps, max RSS %.2f GB, load %.1f" % (
        case, wall, row.get("steps"), rss / 2**20, load), flush=True)
    return row


def cases(before, after):
    c = {}
    for scene in SCENES:
        for label, binary in (("before", before), ("after", after)):
            if binary:
                for threads in (1, 2):
                    c["%s_%s_t%d" % (scene, label, threads)] = (scene, label, binary, threads)
    return c


def step_parts(r):
    """ms per step of each part (None if not measured)."""
    n = r["steps"]
    t = r["timers"]
    ms = lambda v: None if v is None else 1e3 * v / n  # noqa: E731
    coupling_layer = t.get("coupling", 0)
    return dict(fluid=ms(t.get("fluid")), solid=ms(t.get("solid")),
                assembly=ms(r.get("assembly")), tangent=ms(r.get("tangent_assembly")),
                setup=ms(r.get("setup")),
                solves=ms(None if r.get("linear") is None else r["linear"] - r["setup"]),
                terms=ms(r.get("terms")), coupling=ms(coupling_layer),
                postprocess=ms(t.get("postprocess")),
                step=ms(t.get("fluid", 0) + t.get("solid", 0) + coupling_layer))


def fmt(x, d=0):
    return "-" if x is None else ("%%.%df" % d) % x


def render():
    rows = {}
    for c in sorted(os.listdir(SCRATCH)) if os.path.isdir(SCRATCH) else []:
        m = re.match(r"^swim3d_(\w+)\.json$", c)
        if m:
            with open(os.path.join(SCRATCH, c)) as f:
                rows[m.group(1)] = json.load(f)
    if not rows:
        raise SystemExit("swimming_3d_performance: no runs in %s" % SCRATCH)
    order = lambda k: (list(SCENES).index(rows[k]["scene"]),  # noqa: E731
                       0 if "_before_" in k else 1, rows[k]["threads"])
    keys = sorted(rows, key=order)
    first = rows[keys[0]]
    L = ["# The paper's 3D swimmers: steps per second, memory, output", "",
         "Generated by `benchmarks/swimming_3d_performance.py`. Machine: %s, shared with "
         "other agents' work (load average at the start of each run in the table; the "
         "session's conditions are in the reading below). One MPI rank; "
         "'threads' is `Fluid/Threads` and, for *after*, `Solid/Solver/Assembly threads` "
         "(*before*: the fluid step only, the 'direct' solid solver). Every variant of a "
         "table was run back to back in one session; *before* is the binary %s, "
         "*after* %s (commit %s)." % (
             first["machine"],
             next((r["binary"] for r in rows.values() if "_before_" in r["case"]), "-"),
             next((r["binary"] for r in rows.values() if "_after_" in r["case"]), "-"),
             first["commit"]), "",
         "Milliseconds per step over the run from fdas's timers. *solid* is the whole "
         "solid sub-step; inside it *assembly* (residuals and tangents; *of it tangents* "
         "the assemblies with a tangent), *lin. setup* (factorizations), *lin. solves* "
         "(back-substitutions) and *coupling terms* (the fluid terms of Eq. 13 at the "
         "solid's points). *coupling layer* is the spreading and direct forcing outside "
         "the solid. *steps/s* = 1000 / (fluid + solid + coupling layer); *wall steps/s* "
         "from the terminal's wall clock between the second and the next-to-last step. "
         "*RSS* is the maximum resident set size of the whole run. *snapshot* is one "
         "full-grid fluid snapshot with the file's fields, binary and zlib-compressed, "
         "and *slice* the file's slice.", "",
         "| scene | binary | threads | steps | Newton / step | tangents | fluid | solid | "
         "assembly | of it tangents | lin. setup | lin. solves | coupling terms | "
         "coupling layer | **steps/s** | wall steps/s | RSS [GB] | snapshot [MB] | "
         "slice [MB] | postprocess of the run [s] | CPU of the run [s] | load |",
         "|" + "---|" * 22]
    for k in keys:
        r = rows[k]
        p = step_parts(r)
        L.append("| %s | %s | %d | %d | %.1f | %s | %s | %s | %s | %s | %s | %s | %s | %s | "
                 "**%.2f** | %s | %.2f | %s | %s | %.1f | %.0f | %.1f |" % (
                     r["scene"], "before" if "_before_" in k else "after", r["threads"],
                     r["steps"], r["newton"] / r["steps"], r.get("tangents", "-"),
                     fmt(p["fluid"]), fmt(p["solid"]), fmt(p["assembly"]),
                     fmt(p["tangent"]), fmt(p["setup"]), fmt(p["solves"]),
                     fmt(p["terms"]), fmt(p["coupling"]), 1e3 / p["step"],
                     fmt(r.get("wall_rate"), 2), r["max_rss_kb"] / 2**20,
                     fmt(r.get("fluid", 0) / 1e6 if r.get("fluid") else None, 1),
                     fmt(r.get("slice", 0) / 1e6 if r.get("slice") else None, 2),
                     r["timers"].get("postprocess", 0), r["cpu"], r["load"]))
    L += ["", "## Output at the paper's interval", "",
          "| scene | binary | threads | snapshot interval | dt there | steps per snapshot | "
          "snapshot cost [s] | step [s] | postprocess share |", "|---|---|---|---|---|---|---|---|---|"]
    for k in keys:
        r = rows[k]
        _, _, interval, dt = SCENES[r["scene"]]
        p = step_parts(r)
        n_per = interval / dt
        snap = r["timers"].get("postprocess", 0)
        share = snap / (snap + n_per * p["step"] / 1e3)
        L.append("| %s | %s | %d | %g | %g | %.0f | %.2f | %.3f | %.1f %% |" % (
            r["scene"], "before" if "_before_" in k else "after", r["threads"], interval,
            dt, n_per, snap, p["step"] / 1e3, 100 * share))
    L.append("")
    plate = [(1e3 / step_parts(r)["step"], k) for k, r in rows.items()
             if r["scene"] == "plate" and "_after_" in k]
    if plate:
        best, k = max(plate)
        L.append("**Target: at least %g coupled steps per second for the plate at 256 x 256 "
                 "x 64: %s** (best after the changes: %.2f steps/s, %s, %d thread(s); %s)." % (
                     TARGET, "met" if best >= TARGET else "missed", best, k,
                     rows[k]["threads"], "%.1fx short" % (TARGET / best)
                     if best < TARGET else "%.2fx the target" % (best / TARGET)))
        rss = max(r["max_rss_kb"] for r in rows.values()) / 2**20
        L.append("")
        L.append("**Memory: under 4 GiB: %s** (largest maximum RSS of all runs %.2f GiB)." % (
            "met" if rss < 4 else "missed", rss))
        L.append("")
    write_doc(L, DOC, "swimming_3d_performance_discussion.md")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--before", default="")
    p.add_argument("--after", default=os.path.join(ROOT, "build", "fdas"))
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--only", default="")
    p.add_argument("--render-only", action="store_true")
    args = p.parse_args()
    if not args.render_only:
        for case, (scene, label, binary, threads) in cases(args.before, args.after).items():
            if args.only and not case.startswith(args.only):
                continue
            run(case, scene, label, binary, threads, args.steps)
    render()


if __name__ == "__main__":
    main()
