#!/usr/bin/python3
"""Plot columns of an fdas statistics.txt against time into a PNG."""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_statistics(filename):
    """Return {column name: list of floats} from an fdas statistics file."""
    with open(filename) as f:
        lines = [l for l in f if not l.startswith("#")]
    names = lines[0].split()
    data = {n: [] for n in names}
    for line in lines[1:]:
        for n, v in zip(names, line.split()):
            data[n].append(float(v))
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("statistics")
    parser.add_argument("--columns", required=True,
                        help="comma-separated column names, one panel each")
    parser.add_argument("--output", required=True, help="PNG file to write")
    args = parser.parse_args()
    data = read_statistics(args.statistics)
    columns = args.columns.split(",")
    missing = [c for c in columns if c not in data]
    if missing:
        raise SystemExit("plot_statistics: no column(s) %s; available: %s"
                         % (", ".join(missing), ", ".join(data)))
    fig, axes = plt.subplots(len(columns), 1, sharex=True,
                             figsize=(7, 2.6 * len(columns)), squeeze=False)
    for ax, c in zip(axes[:, 0], columns):
        ax.plot(data["time"], data[c])
        ax.set_ylabel(c)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)


if __name__ == "__main__":
    main()
