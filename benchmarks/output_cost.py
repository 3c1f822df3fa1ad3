#!/usr/bin/python3
"""Size and write time of the ParaView snapshots of the paper's scenes, and output's
share of a run at the paper's snapshot interval. Writes doc/output_cost.md.

Scenes, each from rest for a short stretch with the scene file's grid:
- beam2d: prm/paper/fig4_beam_sinusoidal.prm (4096 x 512 cells, beam 160 x 8; the
  file's output: omega_z ('Fields = vorticity'), no markers, fluid and solid every
  0.5);
- fsi2_40: prm/benchmarks/turek_hron_fsi2.prm as shipped (D/h = 40, 440 x 164);
- fsi2_100: the same at the paper's grid density along x (D/h = 100, 1100 x 410, bar
  351 x 20 as benchmarks/fsi2_convergence.py makes it); the FSI2 file writes no
  pictures, so both use 'fluid visualization' with its defaults (velocity, pressure,
  vorticity, the cylinder's markers) and 'visualization', every 0.1 (about 50 frames
  in the tip's period of 5.2);
- plate3d: prm/paper/fig10_plate_undulation.prm (256 x 256 x 64; the file's |omega|
  and lambda_ci on the grid, omega, |omega|, lambda_ci on the z slice, every 0.125).

Three runs per scene and binary, with the scene's statistics postprocessors (the
'reference comparison' of FSI2 left out: it needs t = 170): 'off' (no pictures),
'solid' (+ 'visualization' at every statistics step) and 'fluid' (+ 'fluid
visualization' at every statistics step, 5 steps). Write time per snapshot =
(the run's 'postprocess' timer - that of 'off') / the snapshots written inside the
timer (all but the one at t = 0); bytes per snapshot = all files of one snapshot
index (pieces, .pvtr/.pvtu records; the markers with the fluid), mean over the
snapshots after t = 0. Share at the paper's interval = (fluid + solid snapshot
cost) / (steps per snapshot x the step of 'off' (fluid + solid + coupling +
statistics postprocess) + that cost), with the steps per time unit the CFL limit
gives once the flow has developed (STEPS_PER_UNIT, from the docs named there).

--before runs a copy of an older binary (zlib level 6, Z_DEFAULT_COMPRESSION),
--after build/fdas ('Compression level' 1 by default), --single adds a fluid run of
--after with 'Output precision = single'. --zlib-sample FILE.vtr times
zlib levels 1 and 6 on the fields of a snapshot of a developed flow (the short
runs start from rest, whose fields compress better).

Runs are kept in build/bench-scratch/outcost_<case>.json; --render-only re-renders.
Usage: /usr/bin/python3 benchmarks/output_cost.py [--before OLD/fdas]
       [--after build/fdas] [--single] [--only beam2d|fsi2_40|fsi2_100|plate3d]
       [--zlib-sample FILE.vtr] [--render-only]
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "scripts"))
from coupled_step_cost import parse  # noqa: E402
from fdas_bench_common import ROOT, SCRATCH, git_commit, machine, set_entry, write_doc  # noqa: E402
from swimming_sweep import override_block  # noqa: E402

DOC = os.path.join(ROOT, "doc", "output_cost.md")
TARGET = 0.05  # output's share of a run at the paper's intervals (issue 10, section 3)
STATISTICS_INTERVAL = 5
SCENES = {
    # name: (file, steps of the run, first dt, snapshot interval, steps per time unit
    #        once the flow has developed and where that comes from, overrides)
    "beam2d": ("prm/paper/fig4_beam_sinusoidal.prm", 60, 0.004, 0.5, 810,
               "doc/swimming_performance.md (dt about 0.0012 at CFL 0.4)", {}),
    "fsi2_40": ("prm/benchmarks/turek_hron_fsi2.prm", 100, 0.005, 0.1, 301,
                "752 of D/h = 100 scaled by h (CFL-limited dt is proportional to h)", {}),
    "fsi2_100": ("prm/benchmarks/turek_hron_fsi2.prm", 60, 0.005, 0.1, 752,
                 "doc/validation_fsi.md (75238 steps to t = 100)",
                 {"Cells along x": 1100, "Cells along length": 351,
                  "Cells across thickness": 20}),
    "plate3d": ("prm/paper/fig10_plate_undulation.prm", 10, 0.005, 0.125, 500,
                "doc/swimming_3d_performance.md (dt about 0.002)", {}),
}
STATISTICS = ["fluid statistics", "solid statistics", "swimming", "point values"]


def prm_text(scene, mode):
    path, steps, dt, _, _, _, overrides = SCENES[scene]
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()
    for k, v in overrides.items():
        text = set_entry(text, k, v)
    text = set_entry(text, "End time", "%g" % (steps * dt))
    text = set_entry(text, "Statistics interval", STATISTICS_INTERVAL)
    listed = [p.strip() for p in re.search(r"^\s*set List of postprocessors\s*=(.*)$",
                                           text, re.M).group(1).split(",")]
    post = [p for p in listed if p in STATISTICS]
    if mode == "solid":
        post.append("visualization")
        text += "\n" + override_block("Postprocess/visualization/Interval", 0)
    if mode == "fluid":
        post.append("fluid visualization")
        text += "\n" + override_block("Postprocess/fluid visualization/Output interval", 0)
    text = set_entry(text, "List of postprocessors", ", ".join(post))
    return text


def snapshots(outdir):
    """{kind: [bytes of each snapshot index after t = 0]} and the count of indices."""
    names = os.listdir(outdir) if os.path.isdir(outdir) else []
    sizes = {}
    for kind, pattern in (("fluid", r"^fluid-(\d+)\."), ("slice", r"^fluid-slice-(\d+)\."),
                          ("markers", r"^markers-(\d+)\."), ("solid", r"^solid_(\d+)\.")):
        idx = {}
        for n in names:
            m = re.match(pattern, n)
            if m:
                idx[int(m.group(1))] = idx.get(int(m.group(1)), 0) + os.path.getsize(
                    os.path.join(outdir, n))
        if idx:
            sizes[kind] = [idx[i] for i in sorted(idx) if i > 0]
            sizes[kind + "_count"] = len(idx)
    return sizes


def run(case, scene, mode, binary, extra=""):
    os.makedirs(SCRATCH, exist_ok=True)
    tag = "outcost_" + case
    outdir = os.path.join(SCRATCH, tag + "-out")
    subprocess.call(["rm", "-rf", outdir])
    text = set_entry(prm_text(scene, mode) + extra, "Directory", outdir)
    prm = os.path.join(SCRATCH, tag + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    env = dict(os.environ)
    env.update({"OMP_NUM_THREADS": "1",
                "LD_LIBRARY_PATH": os.path.dirname(os.path.abspath(binary))})
    log = os.path.join(SCRATCH, tag + ".log")
    load = os.getloadavg()[0]
    print("%s: %s, %s, %s ..." % (case, scene, mode, binary), flush=True)
    t0 = time.perf_counter()
    with open(log, "w") as f:
        code = subprocess.call([binary, prm], stdout=f, stderr=subprocess.STDOUT, env=env,
                               cwd=SCRATCH)
    wall = time.perf_counter() - t0
    with open(log) as f:
        out = f.read()
    if code != 0:
        raise RuntimeError("fdas failed (%d) for %s:\n%s" % (code, case, out[-3000:]))
    row = dict(case=case, scene=scene, mode=mode, binary=binary, wall=wall, load=load,
               commit=git_commit(), machine=machine(), when=time.strftime(
                   "%Y-%m-%d %H:%M UTC", time.gmtime()), **parse(out))
    m = re.search(r"fluid: Re = \S+, grid (.+?) = ", out)
    row["grid"] = m.group(1) if m else "?"
    row.update(snapshots(outdir))
    with open(os.path.join(SCRATCH, tag + ".json"), "w") as f:
        json.dump(row, f, indent=1)
    print("%s: wall %.0f s, %s steps, postprocess %.2f s, load %.1f" % (
        case, wall, row.get("steps"), row["timers"].get("postprocess", 0), load), flush=True)
    return row


def zlib_sample(path):
    """[(field and precision, MB raw, {level: (MB compressed, s)})] of the fields of a
    .vtr, as Float64 and as Float32."""
    from fdas_output import read_rectilinear
    import xml.etree.ElementTree as ET
    names = [a.get("Name") for a in ET.parse(path).getroot().iter("DataArray")
             if a.get("Name") and a.get("Name") != "TIME"]
    rows = []
    for name in names:
        values = read_rectilinear(path, name)[3]
        for dtype in ("<f8", "<f4"):
            raw = values.astype(dtype).tobytes()
            res = {}
            for level in (0, 1, 6):
                t = time.perf_counter()
                n = sum(len(zlib.compress(raw[i:i + (1 << 20)], level))
                        for i in range(0, len(raw), 1 << 20))
                res[level] = (n / 1e6, time.perf_counter() - t)
            rows.append(("%s (%s)" % (name, "Float64" if dtype == "<f8" else "Float32"),
                         len(raw) / 1e6, res))
    return rows


def load_rows():
    rows = {}
    for p in sorted(glob.glob(os.path.join(SCRATCH, "outcost_*.json"))):
        with open(p) as f:
            r = json.load(f)
        if "case" in r:  # not outcost_zlib.json
            rows[r["case"]] = r
    return rows


def step_cost(r):
    t = r["timers"]
    return sum(t.get(k, 0) for k in ("fluid", "solid", "coupling", "postprocess")) / r["steps"]


def mean(v):
    return sum(v) / len(v) if v else 0.0


def analyse(rows, scene, label):
    # 'single' has a fluid run only; the others are those of 'after'.
    off, solid, fluid = (rows.get("%s_%s_%s" % (scene, "after" if label == "single" and
                                                 m != "fluid" else label, m))
                         for m in ("off", "solid", "fluid"))
    if not (off and solid and fluid):
        return None
    _, _, _, interval, per_unit, source, _ = SCENES[scene]
    pp0 = off["timers"].get("postprocess", 0)
    a = dict(scene=scene, label=label, grid=off["grid"], steps=off["steps"], interval=interval,
             per_unit=per_unit, source=source, step=step_cost(off),
             stats_step=pp0 / off["steps"], load=max(r["load"] for r in (off, solid, fluid)),
             when=fluid["when"], commit=fluid["commit"], machine=fluid["machine"])
    nf = fluid.get("fluid_count", fluid.get("slice_count", 1)) - 1
    ns = solid.get("solid_count", 1) - 1
    a["n_fluid"], a["n_solid"] = nf, ns
    a["fluid_s"] = (fluid["timers"].get("postprocess", 0) - pp0) / max(nf, 1)
    a["solid_s"] = (solid["timers"].get("postprocess", 0) - pp0) / max(ns, 1)
    a["fluid_mb"] = mean(fluid.get("fluid", [])) / 1e6
    a["slice_mb"] = mean(fluid.get("slice", [])) / 1e6
    a["markers_mb"] = mean(fluid.get("markers", [])) / 1e6
    a["solid_mb"] = mean(solid.get("solid", [])) / 1e6
    k = interval * per_unit
    a["steps_per_snapshot"] = k
    c = a["fluid_s"] + a["solid_s"]
    a["share"] = c / (k * a["step"] + c)
    # The shortest interval with a share under TARGET: c / (k s + c) = TARGET.
    a["min_interval"] = c * (1 - TARGET) / TARGET / (a["step"] * per_unit)
    a["stats_share"] = a["stats_step"] / a["step"]
    return a


def fmt(x, d=2):
    return ("%." + str(d) + "f") % x


def render(zrows=None):
    rows = load_rows()
    res = [a for a in (analyse(rows, s, l) for s in SCENES
                       for l in ("before", "after", "single")) if a]
    L = ["# Output: size and write time per snapshot, share of a run", "",
         "Produced by `benchmarks/output_cost.py` (method in its docstring). Per scene and "
         "binary three short runs from rest (the scene's grid, one MPI rank, one thread): "
         "no pictures, + solid pictures ('visualization'), + fluid pictures ('fluid "
         "visualization'), each at every statistics step (every %d steps). *write [s]* is "
         "the growth of the run's 'postprocess' timer per snapshot (fields computed, "
         "compressed, encoded, written, the .pvd rewritten), *MB* the files of one snapshot "
         "(mean over those after t = 0). *step [s]*: fluid + solid + coupling + the "
         "statistics postprocessors per step without pictures. *share*: (fluid + solid "
         "write) / (steps per snapshot x step + that), at the paper's snapshot interval "
         "and the developed flow's steps per time unit (last columns). *before*: the binary "
         "of the parent commit (zlib level 6 fixed); *after*: this branch ('Compression "
         "level' = 1, the default; |omega| and lambda_ci from one gradient per cell); "
         "*single*: *after* with 'Output precision = single' (Float32 fields; its "
         "no-picture and solid runs are those of *after*)." % STATISTICS_INTERVAL, ""]
    if res:
        L.append("Machine: %s (KVM guest, Debian 12, shared with other jobs); runs of %s, "
                 "largest load average at a run's start %.1f. Ratios are from one series "
                 "of back-to-back runs." % (res[0]["machine"], res[-1]["when"],
                                            max(a["load"] for a in res)))
        L.append("")
        L += ["| scene | grid | binary | steps | fluid snapshot [MB] | of it markers [MB] | "
              "slice [MB] | fluid write [s] | solid snapshot [MB] | solid write [s] | "
              "step [s] | interval | steps per time unit | steps per snapshot | "
              "**share** | shortest interval under %d %% |" % (100 * TARGET),
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for a in res:
            L.append("| %s | %s | %s | %d | %s | %s | %s | %s (%d) | %s | %s (%d) | %s | %g | "
                     "%d | %.0f | **%.1f %%** | %.2g |" % (
                         a["scene"], a["grid"], a["label"], a["steps"], fmt(a["fluid_mb"]),
                         fmt(a["markers_mb"], 3) if a["markers_mb"] else "-",
                         fmt(a["slice_mb"]) if a["slice_mb"] else "-", fmt(a["fluid_s"], 3),
                         a["n_fluid"], fmt(a["solid_mb"], 3), fmt(a["solid_s"], 3),
                         a["n_solid"], fmt(a["step"], 3), a["interval"], a["per_unit"],
                         a["steps_per_snapshot"], 100 * a["share"], a["min_interval"]))
        L.append("")
        L.append("The count in brackets is the number of snapshots the write time is the "
                 "mean of. Steps per time unit: " + "; ".join(
                     "%s %d from %s" % (s, SCENES[s][4], SCENES[s][5]) for s in SCENES) + ".")
        L.append("")
        after = [a for a in res if a["label"] == "after"]
        # The target is the pictures of the paper's scenes (prm/paper, which
        # set a picture interval); FSI2 writes none, its interval is chosen here.
        paper = [a for a in after if SCENES[a["scene"]][0].startswith("prm/paper/")]
        other = [a for a in after if a not in paper]
        if paper:
            worst = max(paper, key=lambda a: a["share"])
            L.append("**Target: output at the intervals of the paper's scenes under %d %% of "
                     "a run: %s** (after the change, default precision: %s; largest %.1f %%, "
                     "%s)." % (
                         100 * TARGET, "met" if worst["share"] < TARGET else "missed",
                         ", ".join("%s %.1f %% at %g%s" % (
                             a["scene"], 100 * a["share"], a["interval"],
                             "" if a["share"] < TARGET else " (missed)") for a in paper),
                         100 * worst["share"], worst["scene"]))
        if other:
            L.append("Not counted (no picture interval in the scene file or the paper; the "
                     "interval is this benchmark's choice): %s." % ", ".join(
                         "%s %.1f %% at %g, under %d %% from an interval of %.2g" % (
                             a["scene"], 100 * a["share"], a["interval"], 100 * TARGET,
                             a["min_interval"]) for a in other))
        if after:
            L.append("")
        L += ["Statistics postprocessors (not pictures; every %d steps, in *step*):" %
              STATISTICS_INTERVAL, "",
              "| scene | binary | statistics postprocess per step [s] | of the step |",
              "|---|---|---|---|"]
        for a in res:
            L.append("| %s | %s | %s | %.1f %% |" % (a["scene"], a["label"],
                                                     fmt(a["stats_step"], 4),
                                                     100 * a["stats_share"]))
        L.append("")
    if zrows is not None:
        with open(os.path.join(SCRATCH, "outcost_zlib.json"), "w") as f:
            json.dump(zrows, f)
    zp = os.path.join(SCRATCH, "outcost_zlib.json")
    if os.path.exists(zp):
        with open(zp) as f:
            zs = json.load(f)
        L += ["zlib on a developed flow (`--zlib-sample`: %s), 1 MiB blocks, this "
              "machine's libz from Python:" % zs["file"], "",
              "| field | raw [MB] | level 0 [MB] | level 0 [s] | level 1 [MB] | level 1 [s] | "
              "level 6 [MB] | level 6 [s] |",
              "|---|---|---|---|---|---|---|---|"]
        for name, raw, lv in zs["rows"]:
            L.append("| %s | %.1f | %.2f | %.3f | %.2f | %.3f | %.2f | %.3f |" % (
                name, raw, lv["0"][0], lv["0"][1], lv["1"][0], lv["1"][1], lv["6"][0],
                lv["6"][1]))
        L.append("")
    write_doc(L, DOC, "output_cost_discussion.md")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--before", default="")
    p.add_argument("--after", default=os.path.join(ROOT, "build", "fdas"))
    p.add_argument("--only", default="")
    p.add_argument("--zlib-sample", default="")
    p.add_argument("--single", action="store_true",
                   help="also a fluid run of --after with 'Output precision = single'")
    p.add_argument("--render-only", action="store_true")
    args = p.parse_args()
    zrows = None
    if args.zlib_sample:
        zrows = dict(file=os.path.basename(args.zlib_sample),
                     rows=[(n, raw, {str(k): v for k, v in lv.items()})
                           for n, raw, lv in zlib_sample(args.zlib_sample)])
    if not args.render_only:
        for scene in SCENES:
            if args.only and scene not in args.only.split(","):
                continue
            for label, binary in (("before", args.before), ("after", args.after)):
                if not binary:
                    continue
                for mode in ("off", "solid", "fluid"):
                    run("%s_%s_%s" % (scene, label, mode), scene, mode, binary)
            if args.single and args.after:
                run("%s_single_fluid" % scene, scene, "fluid", args.after, "\n" +
                    override_block("Postprocess/fluid visualization/Output precision",
                                   "single"))
    render(zrows)


if __name__ == "__main__":
    main()
