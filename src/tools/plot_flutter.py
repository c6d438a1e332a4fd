#!/usr/bin/python3
"""Plots of launch_scripts/flutter.sh: DIR/U_*/response.csv, DIR/time_domain.csv and
DIR/frequency_domain.csv -> DIR/flutter_responses.png and DIR/flutter_damping.png; prints the
time-domain onset (zero crossing of the damping, linear interpolation) beside the
frequency-domain flutter speed given as the second argument.  The third, optional, names the
response column (default alpha_1; q_3 for a modal run's third mode).  Needs python3-matplotlib."""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(directory, uf, column="alpha_1"):
    runs = sorted(glob.glob(os.path.join(directory, "U_*", "response.csv")), key=lambda p: float(p.split("U_")[1].split("/")[0]))
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 1.6 * len(runs) + 0.8), sharex=True, squeeze=False)
    for ax, path in zip(axes[:, 0], runs):
        r = rows(path)
        ax.plot([float(x["time"]) for x in r], [float(x[column]) for x in r], lw=0.7)
        ax.set_ylabel(column, fontsize=8)
        ax.set_title(f"U = {path.split('U_')[1].split('/')[0]} m/s", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "flutter_responses.png"), dpi=100)
    plt.close(fig)

    td = rows(os.path.join(directory, "time_domain.csv"))
    fd = rows(os.path.join(directory, "frequency_domain.csv"))
    U = [float(x["speed"]) for x in td]
    z = [float(x["damping"]) for x in td]
    onset = None
    for i in range(len(U) - 1):
        if z[i] > 0 >= z[i + 1]:
            onset = U[i] + (U[i + 1] - U[i]) * z[i] / (z[i] - z[i + 1])
            break
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = ["k--", "k-", "k-.", "k:"]
    for k in range(1, 100):
        if f"damping_{k}" not in fd[0]:
            break
        ax.plot([float(x["speed"]) for x in fd], [float(x[f"damping_{k}"]) for x in fd], styles[(k - 1) % 4], lw=0.8,
                label=f"frequency domain, mode {k}")
    ax.plot(U, z, "o", color="tab:red", label="time domain over DDS (free decay)")
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.axvline(uf, color="grey", lw=0.5, ls=":")
    lo, hi = min(U) * 0.95, max(U) * 1.05
    ax.set_xlim(lo, hi)
    ax.set_ylim(min(z) * 1.5 if min(z) < 0 else -0.01, max(z) * 1.5 if max(z) > 0 else 0.01)
    ax.set_xlabel("mean wind speed U [m/s]")
    ax.set_ylabel("damping ratio")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "flutter_damping.png"), dpi=100)
    print(f"frequency-domain flutter speed {uf:.3f} m/s")
    if onset is None:
        print("time domain: no zero crossing of the damping in the sweep")
        return 1
    print(f"time-domain onset over DDS     {onset:.3f} m/s  (ratio {onset / uf:.4f})")
    print("plots: flutter_responses.png flutter_damping.png")
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4) or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        print("usage: plot_flutter.py DIR FLUTTER_SPEED [COLUMN]")
        sys.exit(0 if len(sys.argv) >= 2 and sys.argv[1] in ("-h", "--help") else 2)
    sys.exit(main(sys.argv[1], float(sys.argv[2]), *sys.argv[3:]))
