#!/usr/bin/python3
"""CSM1 (Turek & Hron 2006, static bar under gravity): error of u_x(A), u_y(A)
against wall time over a sequence of meshes. Writes doc/csm1_convergence.md/.png.

Usage: /usr/bin/python3 benchmarks/csm1_convergence.py [--levels 35x2,70x4,...] [--repeat N]
Run from anywhere; needs ./build/fdas (make fdas)."""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fdas_bench_common import ROOT, run_fdas, parse_results, set_entry, machine  # noqa

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--levels", default="35x2,70x4,140x8,280x16,560x32")
    ap.add_argument("--repeat", type=int, default=3, help="best-of-N wall time")
    ap.add_argument("--prm", default=os.path.join(ROOT, "prm", "benchmarks", "csm1.prm"))
    ap.add_argument("--name", default="csm1")
    ap.add_argument("--render-only", action="store_true",
                    help="rewrite the doc from the last run's saved results")
    ap.add_argument("--clamp-check-levels", default="140x8,280x16,560x32",
                    help="levels also run with the clamped end at x = 0.25 (empty: skip)")
    args = ap.parse_args()
    saved = os.path.join(ROOT, "build", "bench-scratch", args.name + "_convergence.json")
    if args.render_only:
        with open(saved) as f:
            d = json.load(f)
        args.repeat = d["repeat"]
        write_doc(d["rows"], d["short"], args)
        return
    base = open(args.prm).read()
    rows = run_levels(base, args.levels, args.repeat, args.name)
    short = []
    if args.clamp_check_levels:
        # the same bar clamped at x = 0.25 (the cylinder's arc at y = 0.2) instead of
        # x = 0.24899 (the arc's ends at y = 0.19, 0.21): the benchmark's true clamped
        # boundary, the arc, lies between the two straight ends.
        sb = set_entry(set_entry(base, "Origin", "0.25, 0.19"), "Length", "0.35")
        short = run_levels(sb, args.clamp_check_levels, 1, args.name + "_x025")
    with open(saved, "w") as f:
        json.dump(dict(rows=rows, short=short, repeat=args.repeat), f)
    write_doc(rows, short, args)


def run_levels(base, levels, repeat, name):
    rows = []
    for lev in levels.split(","):
        nx, ny = (int(v) for v in lev.split("x"))
        txt = set_entry(base, "Cells along length", nx)
        txt = set_entry(txt, "Cells across thickness", ny)
        walls = []
        for r in range(repeat):
            wall, out = run_fdas(txt, "%s_%s" % (name, lev))
            walls.append(wall)
        res = parse_results(out)
        m = re.search(r"solid: (\d+) cells, (\d+) dofs", out)
        newton = re.search(r"solid: (\d+) Newton iterations in (\d+) steps", out)
        row = dict(level=lev, nx=nx, ny=ny, cells=int(m.group(1)), dofs=int(m.group(2)),
                   wall=min(walls), walls=walls, newton=int(newton.group(1)),
                   ux=res["u_x(A) final"], uy=res["u_y(A) final"])
        rows.append(row)
        print("%-8s cells %6d dofs %7d wall %.2f s (runs %s)  u_x %.6e (err %.3e)  "
              "u_y %.6e (err %.3e)  Newton %d" %
              (lev, row["cells"], row["dofs"], row["wall"],
               ", ".join("%.2f" % w for w in walls), row["ux"][0], row["ux"][2],
               row["uy"][0], row["uy"][2], row["newton"]), flush=True)
    return rows


def order(rows, i, key):
    """Observed order from the relative errors of levels i-1 and i (h halves)."""
    e0, e1 = abs(rows[i - 1][key][2]), abs(rows[i][key][2])
    return math.log(e0 / e1, 2) if e0 > 0 and e1 > 0 else float("nan")


def self_order(rows, i, key):
    """Order from successive differences of the computed values (needs 3 levels)."""
    if i < 2:
        return float("nan")
    a, b, c = rows[i - 2][key][0], rows[i - 1][key][0], rows[i][key][0]
    return math.log(abs((a - b) / (b - c)), 2) if b != c and a != b else float("nan")


def write_doc(rows, short, args):
    doc = os.path.join(ROOT, "doc")
    os.makedirs(doc, exist_ok=True)
    ref_x, ref_y = rows[0]["ux"][1], rows[0]["uy"][1]
    # Richardson extrapolation of the two finest levels with the self-convergence order
    rich = {}
    for key in ("ux", "uy"):
        if len(rows) >= 3:
            p = self_order(rows, len(rows) - 1, key)
            b, c = rows[-2][key][0], rows[-1][key][0]
            rich[key] = (c + (c - b) / (2 ** p - 1), p) if p == p and p > 0 else (float("nan"), p)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for key, lab, mk in (("ux", "u_x(A)", "o-"), ("uy", "u_y(A)", "s-")):
        ax.loglog([r["wall"] for r in rows], [abs(r[key][2]) for r in rows], mk, label=lab)
        for r in rows:
            ax.annotate(r["level"], (r["wall"], abs(r[key][2])), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
    for key, lab, mk in (("ux", "u_x(A), clamp at x = 0.25", "o--"),
                         ("uy", "u_y(A), clamp at x = 0.25", "s--")):
        if short:
            ax.loglog([r["wall"] for r in short], [abs(r[key][2]) for r in short], mk,
                      label=lab, alpha=0.6, mfc="none")
    ax.set_xlabel("wall time [s] (best of %d, 1 rank)" % args.repeat)
    ax.set_ylabel("relative error vs Turek-Hron reference")
    ax.set_title("CSM1: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(doc, "csm1_convergence.png"), dpi=120)

    L = []
    L.append("# CSM1 (Turek & Hron 2006): error against run time\n")
    L.append("Generated by `/usr/bin/python3 benchmarks/csm1_convergence.py` "
             "(prm/benchmarks/csm1.prm with the mesh changed; St Venant-Kirchhoff, "
             "quasi-static, one load step, Q1). Reference: u_x(A) = %.6g, u_y(A) = %.6g. "
             "Machine: %s (shared with other jobs, timings noisy); wall time of the "
             "whole `fdas` process, best of %d runs, 1 MPI rank.\n" %
             (ref_x, ref_y, machine(), args.repeat))
    L.append("| cells (nx x ny) | dofs | Newton its | wall [s] | u_x(A) | rel. err u_x | "
             "order u_x | u_y(A) | rel. err u_y | order u_y |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for i, r in enumerate(rows):
        ox = "%.2f" % order(rows, i, "ux") if i else "-"
        oy = "%.2f" % order(rows, i, "uy") if i else "-"
        L.append("| %d (%s) | %d | %d | %.2f | %.6e | %.3e | %s | %.6e | %.3e | %s |" %
                 (r["cells"], r["level"], r["dofs"], r["newton"], r["wall"], r["ux"][0],
                  r["ux"][2], ox, r["uy"][0], r["uy"][2], oy))
    L.append("")
    L.append("Order = log2(e_{h}/e_{h/2}) of the relative error against the published "
             "reference between successive levels (h halves in both directions).\n")
    L.append("Change of the computed value from the previous level, |v_h - v_2h| / |v_h| "
             "(self-convergence, independent of the reference):\n")
    L.append("| cells (nx x ny) | change u_x(A) | change u_y(A) |")
    L.append("|---|---|---|")
    for i in range(1, len(rows)):
        L.append("| %d (%s) | %.2e | %.2e |" % (
            rows[i]["cells"], rows[i]["level"],
            abs(rows[i]["ux"][0] - rows[i - 1]["ux"][0]) / abs(rows[i]["ux"][0]),
            abs(rows[i]["uy"][0] - rows[i - 1]["uy"][0]) / abs(rows[i]["uy"][0])))
    L.append("")
    if short:
        L.append("Clamp check: the same bar clamped straight at x = 0.25 (length 0.35) instead "
                 "of x = 0.24899 (length 0.35101). The benchmark's clamped boundary is the "
                 "cylinder arc, which runs from x = 0.24899 (y = 0.19, 0.21) to x = 0.25 "
                 "(y = 0.2), i.e. between these two straight ends:\n")
        L.append("| cells (nx x ny) | clamp at x | u_x(A) | (u_x - ref)/ref | u_y(A) | "
                 "(u_y - ref)/ref |")
        L.append("|---|---|---|---|---|---|")
        by = {r["level"]: r for r in rows}
        for r in short:
            if r["level"] in by:
                b = by[r["level"]]
                L.append("| %d (%s) | 0.24899 | %.6e | %+.3e | %.6e | %+.3e |" %
                         (b["cells"], b["level"], b["ux"][0], (b["ux"][0] - ref_x) / ref_x,
                          b["uy"][0], (b["uy"][0] - ref_y) / ref_y))
            L.append("| %d (%s) | 0.25 | %.6e | %+.3e | %.6e | %+.3e |" %
                     (r["cells"], r["level"], r["ux"][0], (r["ux"][0] - ref_x) / ref_x,
                      r["uy"][0], (r["uy"][0] - ref_y) / ref_y))
        L.append("")
        r = short[-1]
        if r["level"] in by:
            b = by[r["level"]]
            for key, lab, ref in (("ux", "u_x(A)", ref_x), ("uy", "u_y(A)", ref_y)):
                th = (b[key][0] - ref) / (b[key][0] - r[key][0])
                L.append("- %s: the reference lies at the fraction %.2f of the way from the "
                         "x = 0.24899 result to the x = 0.25 result (%s), i.e. it matches a "
                         "straight clamp at x = %.5f." % (lab, th, r["level"],
                                                           0.24899 + th * 0.00101))
            L.append("")
    L.append("![CSM1 error vs wall time](csm1_convergence.png)\n")
    L.append(DISCUSSION)
    with open(os.path.join(doc, "csm1_convergence.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print("wrote doc/csm1_convergence.md and .png")


DISCUSSION = open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                               "csm1_discussion.md")).read() \
    if os.path.exists(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                   "csm1_discussion.md")) else ""

if __name__ == "__main__":
    main()
