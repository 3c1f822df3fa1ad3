#!/usr/bin/python3
"""doc/swimming_sweeps_3d.md and its figures: the 3D plate's active-length sweep
(the seed paper's Fig. 11) and the jellyfish bell's (alpha, Re) phase diagram
(Fig. 14a) against the paper, from the CSVs of benchmarks/fig11_fig14_sweeps.sh
(doc/swimming_sweep_3d_plate_delta.csv, doc/swimming_sweep_3d_bell_Re*.csv).

  benchmarks/swimming_sweeps_3d_doc.py [--workdir DIR]

With --workdir (the sweeps' WORKDIR) it first collects the instantaneous velocity
swim_U(t) of every point from its run/statistics.txt into
doc/swimming_sweep_3d_timeseries.csv (every 0.01 in time), so that the page can be
rebuilt without the runs. Each of the paper's findings
(shared/reference/seed_results.md, Sect. 3.2.2 and 3.2.3) gets a row with what these
runs give; the hand-written reading, benchmarks/swimming_sweeps_3d_discussion.md, is
appended.
"""
import argparse
import csv
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "doc")
RES = (1000.0, 100.0, 10.0)
SERIES = "swimming_sweep_3d_timeseries.csv"
PERIODS = "swimming_sweep_3d_periods.csv"
PERIOD_RE = re.compile(r"^swimming: period (\d+): <U> = ([^,\s]+), <E> = ([^,\s]+), "
                       r"E_f = ([^,\s]+), eta = ([^,\s]+)")
STEP_RE = re.compile(r"^step +(\d+) ")


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return v


def read(name):
    """(rows with period values, rows that stopped, the CSV's header line)."""
    path = os.path.join(DOC, name)
    if not os.path.exists(path):
        return [], [], ""
    with open(path) as f:
        lines = f.readlines()
    header = lines[0][1:].strip() if lines[0].startswith("#") else ""
    rows = [{k: number(v) for k, v in r.items()}
            for r in csv.DictReader(l for l in lines if not l.startswith("#"))]
    return ([r for r in rows if r.get("U", "") != ""],
            [r for r in rows if r.get("U", "") == ""], header)


def fmt(x, d=4):
    if x in ("", None):
        return "-"
    return "%.*g" % (d, x) if isinstance(x, float) else str(x)


def collect(workdir):
    """swim_U(t) of every point, sampled every 0.01, to doc/SERIES; the values
    of every period (not only the last, which the sweep CSVs hold) and the
    run's number of time steps to doc/PERIODS."""
    out, periods = [], []
    for sweep in ["plate_delta"] + ["bell_Re%g" % r for r in RES]:
        base = os.path.join(workdir, sweep)
        if not os.path.isdir(base):
            continue
        for value in sorted(os.listdir(base), key=float):
            stats = os.path.join(base, value, "run", "statistics.txt")
            if not os.path.exists(os.path.join(base, value, "result.json")) or \
                    not os.path.exists(stats):
                continue
            with open(os.path.join(base, value, "log.txt")) as f:
                log = f.read().splitlines()
            steps = [int(m.group(1)) for m in map(STEP_RE.match, log) if m]
            for m in map(PERIOD_RE.match, log):
                if m:
                    periods.append((sweep, value) + m.groups() +
                                   (steps[-1] if steps else "",))
            with open(stats) as f:
                lines = [l.split() for l in f if not l.startswith("#")]
            names = lines[0]
            it, iu = names.index("time"), names.index("swim_U")
            next_t = 0.0
            for r in lines[1:]:
                t = float(r[it])
                if t >= next_t - 1e-9:
                    out.append((sweep, value, "%.4f" % t, r[iu]))
                    next_t += 0.01
    with open(os.path.join(DOC, SERIES), "w", newline="") as f:
        f.write("# swim_U(t) of benchmarks/fig11_fig14_sweeps.sh's points, from "
                "their run/statistics.txt, every 0.01 in time\n")
        w = csv.writer(f)
        w.writerow(["sweep", "value", "time", "swim_U"])
        w.writerows(out)
    with open(os.path.join(DOC, PERIODS), "w", newline="") as f:
        f.write("# every period of benchmarks/fig11_fig14_sweeps.sh's points, from "
                "their log.txt; steps: the run's time steps\n")
        w = csv.writer(f)
        w.writerow(["sweep", "value", "period", "U", "E", "E_f", "eta", "steps"])
        w.writerows(periods)


def period_rows(sweep, k):
    """[{value, U, E, E_f, eta, steps}] of period K of SWEEP's points."""
    path = os.path.join(DOC, PERIODS)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = [{c: number(v) for c, v in r.items()}
                for r in csv.DictReader(l for l in f if not l.startswith("#"))]
    return sorted((r for r in rows if r["sweep"] == sweep and r["period"] == k),
                  key=lambda r: r["value"])


def series():
    path = os.path.join(DOC, SERIES)
    data = {}
    if os.path.exists(path):
        with open(path) as f:
            for r in csv.DictReader(l for l in f if not l.startswith("#")):
                key = (r["sweep"], float(r["value"]))
                data.setdefault(key, ([], []))
                data[key][0].append(float(r["time"]))
                data[key][1].append(float(r["swim_U"]))
    return data


def bracket(rows, key, paper):
    """Whether the sampled maximum of KEY brackets the paper's value."""
    i = max(range(len(rows)), key=lambda k: rows[k][key])
    lo = rows[i - 1]["value"] if i > 0 else None
    hi = rows[i + 1]["value"] if i + 1 < len(rows) else None
    inside = (lo is None or lo < paper) and (hi is None or paper < hi) and \
        lo is not None and hi is not None
    where = "between %s and %s" % (fmt(lo) if lo is not None else "the smallest value",
                                   fmt(hi) if hi is not None else "the largest value")
    return rows[i], ("consistent (the maximum lies %s)" % where if inside else
                     "no (the maximum lies %s)" % where)


def table(rows, label):
    L = ["| %s | <U> | <E> | P = E_f/T | eta | C_d | C_w | backward | periods | "
         "periodic from |" % label, "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            fmt(r["value"]), fmt(r["U"]), fmt(r["E"]), fmt(r["P"]),
            fmt(r["eta"], 3), fmt(r["C_d"], 2), fmt(r["C_w"], 2),
            fmt(r.get("backward", "")), fmt(r.get("periods", "")),
            fmt(r.get("periodic_from", "")) if r.get("periodic_from", "") != ""
            else "not yet"))
    return L


def first_period(P1, key, paper):
    """' (period 1: ...)': where period 1's KEY is largest, if there is a
    period before the last."""
    if len(P1) < 3:
        return ""
    m, verdict = bracket(P1, key, paper)
    return "; period 1: largest at %s, %s" % (fmt(m["value"]), verdict)


def plate_findings(D, P1):
    R = []
    if not D:
        return R
    m, verdict = bracket(D, "U", 0.5)
    R.append("| Fig. 11b: <U> grows with delta, maximal near delta = 0.5 | <U> = %s "
             "at delta = %s; fastest at %s | last period: %s%s |" % (
                 ", ".join("%.3f" % r["U"] for r in D),
                 ", ".join(fmt(r["value"]) for r in D), fmt(m["value"]), verdict,
                 first_period(P1, "U", 0.5)))
    r3 = next((r for r in D if r["value"] == 0.3), None)
    r4 = next((r for r in D if r["value"] == 0.4), None)
    if r3 and r4:
        R.append("| Fig. 11a: speed rises markedly once delta goes beyond 0.3 | "
                 "<U>(0.4) / <U>(0.3) = %.2f | %s |" % (
                     r4["U"] / r3["U"], "yes" if r4["U"] > 1.3 * r3["U"] else "no"))
    E = [r["E"] for r in D]
    R.append("| Fig. 11b: <E> grows monotonically with delta | <E> = %s | %s |" % (
        ", ".join("%.4g" % e for e in E),
        "yes" if all(b > a for a, b in zip(E, E[1:])) else "no"))
    P = {r["value"]: r["P"] for r in D}
    if all(v in P for v in (0.4, 0.5, 0.6, 0.7)):
        g = [100 * (P[b] / P[a] - 1) for a, b in ((0.4, 0.5), (0.5, 0.6), (0.6, 0.7))]
        R.append("| Fig. 11c: P saturates near delta = 0.6 | P = %s; change 0.4 -> "
                 "0.5: %+.0f %%, 0.5 -> 0.6: %+.0f %%, 0.6 -> 0.7: %+.0f %% | %s |" % (
                     ", ".join("%.4g" % r["P"] for r in D), g[0], g[1], g[2],
                     "yes (flat within 5 %% from delta = %s on)" % (
                         "0.5" if abs(g[1]) < 5 else "0.6") if abs(g[2]) < 5 and
                     g[0] > 10 else "no (P still grows beyond 0.6)" if g[2] >= 5
                     else "no"))
    m, verdict = bracket(D, "eta", 0.5)
    R.append("| Fig. 11c: eta maximal near delta = 0.5 | eta = %s; largest at %s | "
             "last period: %s%s |" % (", ".join("%.3g" % r["eta"] for r in D),
                                      fmt(m["value"]), verdict,
                                      first_period(P1, "eta", 0.5)))
    n = int(max(r["periods"] for r in D))
    a, b = period_rows("plate_delta", n - 1.0), period_rows("plate_delta", float(n))
    if a and len(a) == len(b):
        ch = [100 * abs(q["U"] / p["U"] - 1) for p, q in zip(a, b)]
        R.append("| Fig. 11a: steady after 5-6 strokes | %d periods run; <U> changes "
                 "by %s %% from period %d to %d (delta %s) | not testable in %d "
                 "periods |" % (n, ", ".join("%.0f" % c for c in ch), n - 1, n,
                                ", ".join(fmt(p["value"]) for p in a), n))
    return R


def bell_findings(B):
    R = []
    pts = [(a, re, r) for re, rows in B.items() for r in rows for a in [r["value"]]]
    if not pts:
        return R
    fast = max(pts, key=lambda p: p[2]["U"])
    amax, remax = max(p[0] for p in pts), max(p[1] for p in pts)
    amin, remin = min(p[0] for p in pts), min(p[1] for p in pts)
    R.append("| Fig. 14a: fast forward swimming at large alpha and Re | fastest "
             "<U> = %.3f at alpha %g, Re %g | %s |" % (
                 fast[2]["U"], fast[0], fast[1],
                 "yes" if (fast[0], fast[1]) == (amax, remax) else
                 "partly (the largest alpha and Re of the grid is alpha %g, Re %g)"
                 % (amax, remax)))
    low = next((p for p in pts if p[0] == amin and p[1] == remin), None)
    if low:
        R.append("| Fig. 14a: weak or backward motion at small alpha and low Re | "
                 "alpha %g, Re %g: <U> = %.4f (%.0f %% of the fastest) | %s |" % (
                     amin, remin, low[2]["U"], 100 * low[2]["U"] / fast[2]["U"],
                     "yes" if low[2]["U"] < 0.2 * fast[2]["U"] else "no"))
    back = [p for p in pts if p[2]["U"] < 0]
    R.append("| Fig. 14a, b: slow bells move forward or backward (both occur) | "
             "backward in the mean (<U> < 0): %s; within the period backward "
             "during %.0f %% (alpha %g, Re %g) to %.0f %% (alpha %g, Re %g) of it "
             "| %s |" % ((
                 ", ".join("alpha %g, Re %g (%.4f)" % (p[0], p[1], p[2]["U"])
                           for p in back) or "none",) + tuple(
                 x for q in (min(pts, key=lambda p: p[2]["backward"]),
                             max(pts, key=lambda p: p[2]["backward"]))
                 for x in (100 * q[2]["backward"], q[0], q[1])) + (
                 "yes" if back and len(back) < len(pts) else
                 "no (no backward point on this grid)" if not back else "no",)))
    for re in sorted(B):
        rows = sorted(B[re], key=lambda r: r["value"])
        U = [r["U"] for r in rows]
        R.append("| (colour map) <U> grows with alpha at Re %g | <U> = %s at alpha "
                 "%s | %s |" % (re, ", ".join("%.4f" % u for u in U),
                                ", ".join(fmt(r["value"]) for r in rows),
                                "yes" if all(b > a for a, b in zip(U, U[1:]))
                                else "no"))
    alphas = sorted({p[0] for p in pts})
    for a in alphas:
        row = sorted((p for p in pts if p[0] == a), key=lambda p: p[1])
        U = [p[2]["U"] for p in row]
        R.append("| (colour map) <U> grows with Re at alpha %g | <U> = %s at Re %s "
                 "| %s |" % (a, ", ".join("%.4f" % u for u in U),
                            ", ".join("%g" % p[1] for p in row),
                            "yes" if all(b > c for c, b in zip(U, U[1:])) else "no"))
    return R


def plots(D, B, S):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import TwoSlopeNorm
    if D:
        fig, ax = plt.subplots(1, 3, figsize=(12, 3.4))
        for v in (0.3, 0.5, 0.7):
            if ("plate_delta", v) in S:
                t, u = S[("plate_delta", v)]
                ax[0].plot(t, u, label="delta %g" % v)
        ax[0].set_xlabel("t")
        ax[0].set_title("(a) instantaneous U (swim_U)", fontsize=9)
        ax[0].legend(fontsize=8)
        x = [r["value"] for r in D]
        P1 = period_rows("plate_delta", 1.0) if D[0]["periods"] > 1 else []
        ax[1].plot(x, [r["U"] for r in D], "o-", color="C0", label="<U>, last period")
        if P1:
            ax[1].plot([r["value"] for r in P1], [r["U"] for r in P1], "o:",
                       color="C0", mfc="none", label="<U>, period 1")
            ax[1].legend(fontsize=7, loc="upper left")
        ax[1].set_ylabel("<U>", color="C0")
        e = ax[1].twinx()
        e.plot(x, [r["E"] for r in D], "s--", color="C3")
        e.set_ylabel("<E>", color="C3")
        ax[1].set_title("(b) <U> and <E> (squares) of the last period", fontsize=9)
        ax[2].plot(x, [r["P"] for r in D], "o-", color="C0")
        ax[2].set_ylabel("P = E_f / T", color="C0")
        e = ax[2].twinx()
        e.plot(x, [r["eta"] for r in D], "s--", color="C3")
        if P1:
            e.plot([r["value"] for r in P1], [r["eta"] for r in P1], "s:",
                   color="C3", mfc="none")
        e.set_ylabel("eta (open: period 1)", color="C3")
        ax[2].set_title("(c) power and efficiency of the last period", fontsize=9)
        for a in ax[1:]:
            a.set_xlabel("active length delta")
        for a in ax:
            a.grid(True, alpha=0.3)
        fig.suptitle("3D plate (Fig. 11): alpha 0.2, T 1, G 1000, Re 1000; grid "
                     "96 x 96 x 24, solid 42 x 3 x 10, 2 periods", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(DOC, "swimming_sweeps_3d_plate.png"), dpi=110)
    pts = [(r["value"], re, r["U"]) for re, rows in B.items() for r in rows]
    if pts:
        alphas = sorted({p[0] for p in pts})
        res = sorted({p[1] for p in pts})
        grid = [[next((p[2] for p in pts if p[0] == a and p[1] == re), float("nan"))
                 for a in alphas] for re in res]
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        lim = max(abs(p[2]) for p in pts)
        im = ax[0].imshow(grid, origin="lower", cmap="coolwarm", aspect="auto",
                          norm=TwoSlopeNorm(0, -lim, lim),
                          extent=(-0.5, len(alphas) - 0.5, -0.5, len(res) - 0.5))
        for i, re in enumerate(res):
            for j, a in enumerate(alphas):
                u = grid[i][j]
                if u == u:
                    ax[0].plot(j, i, "s" if u > 0 else "^", ms=11,
                               color="white" if u > 0 else "black", mec="k")
                    ax[0].annotate("%.3f" % u, (j, i), xytext=(0, -17),
                                   textcoords="offset points", ha="center",
                                   fontsize=8)
        ax[0].set_xticks(range(len(alphas)), ["%g" % a for a in alphas])
        ax[0].set_yticks(range(len(res)), ["%g" % r for r in res])
        ax[0].set_xlabel("contraction amplitude alpha")
        ax[0].set_ylabel("Re")
        ax[0].set_title("(a) <U> of period 1 (white squares forward, black "
                        "triangles backward)", fontsize=9)
        fig.colorbar(im, ax=ax[0], label="<U> (+y: towards the apex)")
        re_b = 100.0 if any(k == ("bell_Re100", a) for a in alphas for k in S) \
            else res[-1]
        for a in alphas:
            key = ("bell_Re%g" % re_b, a)
            if key in S:
                ax[1].plot(*S[key], label="alpha %g" % a)
        ax[1].axhline(0, color="0.5", lw=0.8)
        ax[1].set_xlabel("t")
        ax[1].set_ylabel("COM velocity along +y")
        ax[1].set_title("(b) instantaneous COM velocity at Re %g (the paper's "
                        "Fig. 14b: Re 250)" % re_b, fontsize=9)
        ax[1].legend(fontsize=8)
        ax[1].grid(True, alpha=0.3)
        fig.suptitle("Jellyfish bell (Fig. 14): T 2, G 100, delta 0.21; h = 1/20, "
                     "bell 3 refinements x 2 layers, 1 period", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(DOC, "swimming_sweeps_3d_bell.png"), dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workdir", default=None,
                   help="the sweeps' WORKDIR: collect swim_U(t) from its runs")
    args = p.parse_args()
    if args.workdir:
        collect(args.workdir)
    D, Dfail, hD = read("swimming_sweep_3d_plate_delta.csv")
    B, Bfail, hB = {}, [], []
    for re in RES:
        rows, fail, h = read("swimming_sweep_3d_bell_Re%g.csv" % re)
        if rows:
            B[re] = sorted(rows, key=lambda r: r["value"])
        Bfail += [(re, r) for r in fail]
        if h:
            hB.append(h)
    S = series()

    L = ["# 3D swimmers: the plate's active-length sweep (Fig. 11) and the bell's "
         "phase diagram (Fig. 14a) against the paper", "",
         "Generated by `benchmarks/swimming_sweeps_3d_doc.py` from the CSVs of "
         "`benchmarks/fig11_fig14_sweeps.sh` (`benchmarks/swimming_sweep.py` queues, "
         "one run at a time, one thread; each CSV's first line records the scene, "
         "overrides, commit and machine). Values of the last complete period, as in "
         "doc/swimming_sweeps.md: <U> (displacement over the period / T: for the plate "
         "along the period's own direction, so never negative; for the bell along +y, "
         "its axis towards the apex, so negative for a bell moving backwards), "
         "<E> (mean strain energy), P = E_f / T (mean power into the fluid, Eq. 20), "
         "eta = E_k / (E_f + E_k) (Eq. 21), C_d, C_w (A = L W for the plate, pi R1 R3 "
         "for the bell); *backward* = fraction of that period with swim_U < 0.", "",
         "## Resolution of each sweep", "",
         "| sweep | scene | fluid grid | solid mesh | periods per point | the paper's |",
         "|---|---|---|---|---|---|",
         "| Fig. 11, plate, delta = 0.3, 0.4, 0.5, 0.6, 0.7 | "
         "prm/paper/fig10_plate_undulation.prm (alpha 0.2, T 1, G 1000, Re 1000) | "
         "96 x 96 x 24 (h = 0.0292) | 42 x 3 x 10 bricks | 2 (t = 2) | 256 x 256 x 64 "
         "(h = 0.0109), 84 x 3 x 21, 5-6 periods to the periodic state |",
         "| Fig. 14a, bell, alpha = 0.3, 0.5, 0.8 x Re = 10, 100, 1000 | "
         "prm/paper/fig12_jellyfish_bell.prm (T 2, G 100, delta 0.21) | 50 x 60 x 50 "
         "(h = 1/20) | 3 refinements x 2 layers (the scene's: 4 x 3 at h = 1/40) | "
         "1 (t = 2) | not given; \"time-averaged steady-state\" <U> |", "",
         "Both are coarser than the paper's. One plate point (delta = 0.5, 2 "
         "periods) ran at the paper's resolution: its speed is 2.3 to 4.6 times the "
         "coarse sweep's (the reading below); no bell point did (its cost is below).",
         ""]
    if D:
        L += ["![Fig. 11](swimming_sweeps_3d_plate.png)", ""]
    if B:
        L += ["![Fig. 14](swimming_sweeps_3d_bell.png)", ""]
    L += ["## The paper's findings and these runs", "",
          "| paper (Sect. 3.2.2, 3.2.3) | these runs | agreement |", "|---|---|---|"]
    P1 = period_rows("plate_delta", 1.0) if D and D[0]["periods"] > 1 else []
    L += plate_findings(D, P1) + bell_findings(B) + [""]
    if D or Dfail:
        L += ["## Plate, active-length sweep (Fig. 11)", "",
              "Last period (period %d):" % int(D[0]["periods"]) if D else "", ""] + \
            table(D, "delta") + [""]
        n = int(max(r["periods"] for r in D)) if D else 0
        per = [period_rows("plate_delta", float(k)) for k in range(1, n + 1)]
        if per and all(per):
            L += ["Every period (doc/%s), <U> / eta:" % PERIODS, "",
                  "| delta | " + " | ".join("period %d" % k for k in range(1, n + 1))
                  + " | time steps |", "|---" * (n + 2) + "|"]
            for i, r in enumerate(per[0]):
                L.append("| %s | %s | %d |" % (fmt(r["value"]), " | ".join(
                    "%.4f / %.3g" % (p[i]["U"], p[i]["eta"]) for p in per),
                    r["steps"]))
            L.append("")
        for r in Dfail:
            L += ["Stopped, delta = %s: %s" % (fmt(r["value"]), r["status"]), ""]
    if B or Bfail:
        L += ["## Bell, (alpha, Re) grid (Fig. 14a)", ""]
        for re in sorted(B):
            steps = {r["value"]: r["steps"] for r in
                     period_rows("bell_Re%g" % re, 1.0)}
            L += ["Re = %g (time steps: %s):" % (re, ", ".join(
                "alpha %g: %d" % (a, steps[a]) for a in sorted(steps))), ""] + \
                table(B[re], "alpha") + [""]
        for re, r in Bfail:
            L += ["Stopped, Re %g, alpha = %s: %s" % (re, fmt(r["value"]),
                                                      r["status"]), ""]
    disc = os.path.join(ROOT, "benchmarks", "swimming_sweeps_3d_discussion.md")
    if os.path.exists(disc):
        with open(disc) as f:
            L += [f.read().rstrip(), ""]
    with open(os.path.join(DOC, "swimming_sweeps_3d.md"), "w") as f:
        f.write("\n".join(L))
    plots(D, B, S)
    print("swimming_sweeps_3d_doc: wrote doc/swimming_sweeps_3d.md and its figures")


if __name__ == "__main__":
    main()
