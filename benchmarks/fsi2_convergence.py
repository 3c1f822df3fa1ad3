#!/usr/bin/python3
"""Turek-Hron FSI2 (prm/benchmarks/turek_hron_fsi2.prm): error against the benchmark and
run time over a sequence of resolutions. Writes doc/fsi2_error_vs_time.md and
doc/fsi2_error_vs_time.png.

A level is D/h: 'Cells along x' = 11 D/h, the bar's cells about h ('Cells along length'
= round(3.5101 D/h), 'Cells across thickness' = round(0.2 D/h)), everything else from the
shipped scene (kernel, CFL number, tangent policy, references of its 'reference
comparison'). To reach the periodic state sooner every level starts the bar with a tip
velocity of 0.5 (a parabola along it, the kick of tests/coupled_fsi2_coarse.prm) and runs
to t = 100 with the analysis over t = 80 ... 100 (four periods); from rest the bar
saturates near t = 150 at D/h = 20, to the same state (doc/validation_fsi.md). Each level
is saved to build/bench-scratch/fsi2_<level>.json with the commit it ran on, so levels can
be run separately (also in parallel) and the doc re-rendered.

Usage: /usr/bin/python3 benchmarks/fsi2_convergence.py [--levels 20,30,40]
           [--render-only] [--end 100] [--start 80]
Needs ./build/fdas (make fdas)."""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdas_bench_common import (ROOT, SCRATCH, run_fdas_timed, parse_results, set_entry,  # noqa
                               machine, git_commit, failure_line)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa

SCENE = os.path.join(ROOT, "prm", "benchmarks", "turek_hron_fsi2.prm")
KICK = "0; 0.5*((x-2.4899)/3.5101)^2; 0"
# result-line names to table labels
# u_x(A) and the drag (twice the frequency, two unequal humps per period) by their max
# and min, from which mean and amplitude are formed as (max +- min)/2.
LABELS = [("u_y(A) amplitude", "u_y(A) amp"), ("u_y(A) frequency", "St"),
          ("u_x(A) mean", "u_x(A) mean"), ("u_x(A) amplitude", "u_x(A) amp"),
          ("drag(total) mean", "drag mean"), ("drag(total) amplitude", "drag amp"),
          ("lift(total) amplitude", "lift amp"), ("c_D(total) average", "C_d (seed)")]
# (max, min) result lines -> (mean, amplitude) quantities and their references
DERIVED = [("u_x(A)", -0.1485, 0.1270), ("drag(total)", 215.06, 77.65)]


def derive(res):
    """Adds mean and amplitude of the signals compared by max and min."""
    for col, ref_mean, ref_amp in DERIVED:
        mx, mn = res.get(col + " max"), res.get(col + " min")
        if mx and mn:
            mean, amp = 0.5 * (mx[0] + mn[0]), 0.5 * (mx[0] - mn[0])
            res[col + " mean"] = (mean, ref_mean, abs(mean / ref_mean - 1))
            res[col + " amplitude"] = (amp, ref_amp, abs(amp / ref_amp - 1))
    return res


def scene_text(level, t_end, t_start):
    txt = open(SCENE).read()
    n = 11 * level
    txt = set_entry(txt, "Cells along x", n)
    txt = set_entry(txt, "Cells along length", int(round(3.5101 * level)))
    txt = set_entry(txt, "Cells across thickness", int(round(0.2 * level)))
    txt = set_entry(txt, "End time", t_end)
    txt = set_entry(txt, "Analysis start time", t_start)
    txt = set_entry(txt, "Terminal interval", 100000)
    txt += "\nsubsection Solid\n  set Initial velocity = %s\nend\n" % KICK
    return txt


def run_level(level, t_end, t_start, ranks=1):
    txt = scene_text(level, t_end, t_start)
    tag = "fsi2_%d" % level
    commit = git_commit()
    print("FSI2 D/h = %d ..." % level, flush=True)
    wall, cpu, out, code = run_fdas_timed(txt, tag, ranks=ranks, ok_codes=(0, 2, 4))
    res = derive(parse_results(out))
    m = re.search(r"grid (\d+) x (\d+) = (\d+) cells, h = (\S+),", out)
    s = re.search(r"solid: (\d+) cells, (\d+) dofs", out)
    st = re.search(r"fluid: (\d+) steps to t = (\S+)", out)
    newton = re.search(r"^solid: (\d+) Newton iterations in (\d+) steps \((\d+) tangents\)",
                       out, re.M)
    timers = dict((k, float(v)) for k, v in
                  re.findall(r"^\| (\w+)\s+\|\s+\d+ \|\s+(\S+)s \|", out, re.M))
    failure = failure_line(out)
    row = dict(level=level, ranks=ranks, wall=wall, cpu=cpu, commit=commit, t_end=t_end,
               t_start=t_start, grid="%s x %s" % (m.group(1), m.group(2)),
               h=float(m.group(4)), solid_cells=int(s.group(1)),
               steps=int(st.group(1)) if st else None,
               newton=int(newton.group(1)) if newton else None,
               tangents=int(newton.group(3)) if newton else None,
               timers=timers, results=res, failure=failure)
    os.makedirs(SCRATCH, exist_ok=True)
    with open(os.path.join(SCRATCH, tag + ".json"), "w") as f:
        json.dump(row, f, indent=1)
    print("FSI2 D/h = %d: wall %.0f s, CPU %.0f s; %s" % (
        level, wall, cpu, "; ".join("%s %.4g (%+.2f %%)" % (k, v[0], 100 * v[2])
                                    for k, v in res.items() if v[2] is not None)),
          flush=True)
    return row


def load_rows():
    rows = []
    if os.path.isdir(SCRATCH):
        for f in sorted(os.listdir(SCRATCH)):
            if re.match(r"fsi2_\d+\.json$", f):
                with open(os.path.join(SCRATCH, f)) as fh:
                    rows.append(json.load(fh))
    return sorted(rows, key=lambda r: r["level"])


def signed(v):
    """Signed relative error value/reference - 1."""
    val, ref, _ = v
    return val / ref - 1 if ref else None


def render(rows):
    doc = os.path.join(ROOT, "doc", "fsi2_error_vs_time.md")
    lines = ["# Turek-Hron FSI2: error against run time", "",
             "Generated by `benchmarks/fsi2_convergence.py` (re-run it to regenerate). "
             "Machine: %s. One thread per MPI rank (the column 'ranks'; CPU time is "
             "summed over the ranks); the machine is shared, so wall times are quoted "
             "with the CPU time of the same run." % machine(), "",
             "Scene: prm/benchmarks/turek_hron_fsi2.prm at D/h = level (bar cells about "
             "h; linear hat kernel, CFL 0.4, 'Tangent update = when slow'), started with "
             "the tip kick of tests/coupled_fsi2_coarse.prm, to t = %s, periodic analysis "
             "over t >= %s. Errors (signed, value / reference - 1) against the benchmark's "
             "finest published level (shared/reference/turek_hron.md: u_y(A) 0.816 D, "
             "1.93 Hz, u_x(A) -0.1485 +- 0.1270 D, drag 215.06 +- 77.65 N/m, lift +- 237.8 "
             "N/m) and the seed paper's C_d 4.10." % (
                 rows[0]["t_end"] if rows else "-", rows[0]["t_start"] if rows else "-"),
             ""]
    head = "| D/h | grid | solid cells | steps | Newton / step | ranks | wall (s) | " \
        "CPU (s) | " + " | ".join(l for _, l in LABELS) + " |"
    lines += [head, "|" + "---|" * (8 + len(LABELS))]
    for r in rows:
        cells = []
        for k, _ in LABELS:
            v = r["results"].get(k)
            cells.append("-" if not v or v[1] is None else "%.4g (%+.1f %%)" %
                         (v[0], 100 * signed(v)))
        nps = "%.1f" % (r["newton"] / r["steps"]) if r.get("newton") and r.get("steps") \
            else "-"
        lines.append("| %d | %s | %d | %s | %s | %d | %.0f | %.0f | %s |" % (
            r["level"], r["grid"], r["solid_cells"], r.get("steps") or "-", nps,
            r.get("ranks", 1), r["wall"],
            r["cpu"], " | ".join(cells)) + (" FAILED: %s" % r["failure"]
                                           if failure_line(r.get("failure") or "")
                                           else ""))
    # observed orders of |error| between consecutive levels
    if len(rows) > 1:
        lines += ["", "Observed order of |error| between consecutive levels "
                  "(log(e_coarse/e_fine)/log(h_coarse/h_fine)):", "",
                  "| levels | " + " | ".join(l for _, l in LABELS) + " |",
                  "|---|" + "---|" * len(LABELS)]
        for a, b in zip(rows[:-1], rows[1:]):
            cells = []
            for k, _ in LABELS:
                va, vb = a["results"].get(k), b["results"].get(k)
                if not va or not vb or va[1] is None or not signed(va) or not signed(vb):
                    cells.append("-")
                    continue
                cells.append("%.2f" % (math.log(abs(signed(va)) / abs(signed(vb))) /
                                       math.log(a["h"] / b["h"])))
            lines.append("| %d -> %d | %s |" % (a["level"], b["level"], " | ".join(cells)))
    lines += ["", "Time per part of the run (TimerOutput sections, wall s):", "",
              "| D/h | fluid | solid | coupling | postprocess |", "|---|---|---|---|---|"]
    for r in rows:
        t = r.get("timers", {})
        lines.append("| %d | %s | %s | %s | %s |" % (
            r["level"], *["%.0f" % t[k] if k in t else "-"
                          for k in ("fluid", "solid", "coupling", "postprocess")]))
    lines += ["", "![FSI2 error against CPU time](fsi2_error_vs_time.png)", ""]
    with open(doc, "w") as f:
        f.write("\n".join(lines))
    if rows:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for k, label in LABELS[:6]:
            xs = [r["cpu"] for r in rows if k in r["results"]]
            ys = [abs(signed(r["results"][k])) for r in rows if k in r["results"]]
            if xs:
                ax.loglog(xs, ys, "o-", label=label)
        for r in rows:
            ax.annotate("D/h=%d" % r["level"], (r["cpu"], ax.get_ylim()[0]),
                        fontsize=7, rotation=90, va="bottom")
        ax.set_xlabel("CPU time (s)")
        ax.set_ylabel("|relative error| against Turek-Hron")
        ax.set_title("Turek-Hron FSI2")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "doc", "fsi2_error_vs_time.png"), dpi=120)
    print("wrote", doc)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--levels", default="20,30,40")
    p.add_argument("--end", type=float, default=100)
    p.add_argument("--start", type=float, default=80)
    p.add_argument("--ranks", type=int, default=1,
                   help="MPI ranks per run (the table gives each row's count; CPU "
                   "time is summed over the ranks)")
    p.add_argument("--render-only", action="store_true")
    a = p.parse_args()
    if not a.render_only:
        for lev in [int(x) for x in a.levels.split(",")]:
            run_level(lev, a.end, a.start, a.ranks)
    render(load_rows())


if __name__ == "__main__":
    main()
