#!/usr/bin/python3
"""Report on a generated wind field: DIR as written by `windloads-gust --csv DIR`.

Writes DIR/wind_psd.png (Welch PSD of u and w of the first and last sections against the target
spectra), DIR/wind_coherence.png (co-coherence of the first section with the others against
Davenport's) and DIR/wind_statistics.csv, and prints the statistics table (std against the
target resolved by the time step, skewness, kurtosis, mean).  Needs Debian's python3-numpy,
python3-scipy and python3-matplotlib.
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import signal, stats  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(directory):
    files = sorted(glob.glob(os.path.join(directory, "gust_section_*.csv")), key=lambda p: int(p.rsplit("_", 1)[1][:-4]))
    ids = [int(p.rsplit("_", 1)[1][:-4]) for p in files]
    data = {i: np.loadtxt(p, delimiter=",", comments="#", skiprows=3) for i, p in zip(ids, files)}
    t = data[ids[0]][:, 0]
    dt = t[1] - t[0]
    fs = 1.0 / dt
    nper = min(4096, len(t) // 8)
    sigma = {int(r["section"]): r for r in read_rows(os.path.join(directory, "targets_sigma.csv"))}
    psd_t = read_rows(os.path.join(directory, "targets_psd.csv"))
    coh_t = read_rows(os.path.join(directory, "targets_coherence.csv"))

    rows = []
    for i in ids:
        for c, col in (("u", 1), ("w", 2)):
            x = data[i][:, col]
            rows.append({"section": i, "component": c, "std": x.std(), "target_resolved": float(sigma[i]["resolved_sigma_" + c]),
                         "target": float(sigma[i]["sigma_" + c]), "skewness": stats.skew(x),
                         "kurtosis": stats.kurtosis(x, fisher=False), "mean": x.mean()})
    with open(os.path.join(directory, "wind_statistics.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(f"{'section':>7} {'comp':>4} {'std':>8} {'target*':>8} {'ratio':>6} {'skew':>7} {'kurt':>6} {'mean':>8}")
    for r in rows:
        print(f"{r['section']:>7} {r['component']:>4} {r['std']:8.4f} {r['target_resolved']:8.4f} "
              f"{r['std'] / r['target_resolved']:6.3f} {r['skewness']:7.3f} {r['kurtosis']:6.3f} {r['mean']:8.4f}")
    print("target*: the target std resolved by the time step (variance above 1/(2 dt) cannot be sampled)")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, (c, col) in zip(axes, (("u", 1), ("w", 2))):
        for i in (ids[0], ids[-1]):
            f, p = signal.welch(data[i][:, col], fs=fs, nperseg=nper)
            ax.loglog(f[1:], p[1:], lw=0.8, label=f"section {i}, Welch")
            tr = [r for r in psd_t if int(r["section"]) == i]
            ax.loglog([float(r["f"]) for r in tr], [float(r["psd_" + c]) for r in tr], "k--", lw=0.8)
        ax.set_xlim(fs / nper, fs / 2)
        ax.set_xlabel("f [Hz]")
        ax.set_ylabel(f"S_{c} [m²/s² per Hz]")
        ax.set_title(f"{c}: generated (Welch) and target (dashed)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "wind_psd.png"), dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, (c, col) in zip(axes, (("u", 1), ("w", 2))):
        for j in ids[1:4]:
            f, pxy = signal.csd(data[ids[0]][:, col], data[j][:, col], fs=fs, nperseg=nper)
            _, pxx = signal.welch(data[ids[0]][:, col], fs=fs, nperseg=nper)
            _, pyy = signal.welch(data[j][:, col], fs=fs, nperseg=nper)
            line, = ax.plot(f[1:], (pxy.real / np.sqrt(pxx * pyy))[1:], lw=0.8, label=f"sections {ids[0]}-{j}")
            tr = [r for r in coh_t if int(r["section_b"]) == j]
            ax.plot([float(r["f"]) for r in tr], [float(r["coherence_" + c]) for r in tr], "--", color=line.get_color(), lw=1)
        ax.set_xscale("log")
        ax.set_xlim(fs / nper, fs / 2)
        ax.set_ylim(-0.2, 1.05)
        ax.set_xlabel("f [Hz]")
        ax.set_ylabel("co-coherence")
        ax.set_title(f"{c}: generated and Davenport target (dashed)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "wind_coherence.png"), dpi=100)
    print("plots: wind_psd.png wind_coherence.png")


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        print("usage: plot_wind.py DIR")
        sys.exit(0 if len(sys.argv) == 2 else 2)
    main(sys.argv[1])
