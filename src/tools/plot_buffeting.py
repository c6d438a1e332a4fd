#!/usr/bin/python3
"""Plots of windloads-buffeting --out DIR: DIR/psd.csv (frequency domain, total and background),
DIR/summary.csv and, when the time domain was compared (--records), DIR/time_psd.csv (Welch) and
DIR/comparison.csv -> DIR/buffeting_modes.png (each modal coordinate and the response points: PSDs
both ways), DIR/buffeting_sections.png (the sections' h, alpha, lift, moment PSDs) and, with a
comparison, DIR/buffeting_rms.png (RMS time / frequency with the 95% intervals).
Needs python3-matplotlib (Debian's /usr/bin/python3)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path, newline="") as f:
        reader = csv.reader(line for line in f if not line.startswith("#"))
        header = next(reader)
        data = {name: [] for name in header}
        for row in reader:
            for name, value in zip(header, row):
                data[name].append(float(value))
    return header, data


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def overlay(ax, name, fd, td):
    ax.loglog(fd["frequency_hz"], fd[name], lw=1.0, label="frequency domain")
    if "background_" + name in fd:
        ax.loglog(fd["frequency_hz"], fd["background_" + name], lw=0.7, ls=":", label="background")
    if td is not None and name in td:
        ax.loglog(td["frequency_hz"], td[name], lw=0.7, alpha=0.8, label="time domain (Welch)")
    ax.set_title(name, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, which="both", lw=0.2)


def main(directory):
    header, fd = columns(os.path.join(directory, "psd.csv"))
    names = [h for h in header[1:] if not h.startswith("background_")]
    td_path = os.path.join(directory, "time_psd.csv")
    td = columns(td_path)[1] if os.path.exists(td_path) else None
    low, high = fd["frequency_hz"][0], fd["frequency_hz"][-1]

    modal = [n for n in names if n.startswith("q_")] + [n for n in names if n.endswith("_mid") or "_y" in n]
    fig, axes = plt.subplots((len(modal) + 2) // 3, 3, figsize=(11, 2.6 * ((len(modal) + 2) // 3) + 0.6), squeeze=False)
    for ax, name in zip(axes.flat, modal):
        overlay(ax, name, fd, td)
        x0, x1 = max(low, 0.01), min(high, 1.0)
        ax.set_xlim(x0, x1)
        shown = [v for f, v in zip(fd["frequency_hz"], fd[name]) if x0 <= f <= x1 and v > 0]
        if shown:
            ax.set_ylim(min(shown) / 10, max(shown) * 10)
    for ax in list(axes.flat)[len(modal):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7)
    fig.supxlabel("frequency [Hz]", fontsize=8)
    fig.suptitle("Buffeting response: PSDs of the modal coordinates and response points", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "buffeting_modes.png"), dpi=110)
    plt.close(fig)

    sections = sorted({n.split("_", 1)[1] for n in names if n.startswith("lift_")}, key=lambda s: (len(s), s))
    shown = [sections[len(sections) // 2]] if sections else []
    quantities = ["h", "alpha", "lift", "moment", "drag"]
    fig, axes = plt.subplots(1, len(quantities), figsize=(14, 2.8), squeeze=False)
    for ax, q in zip(axes[0], quantities):
        for s in shown:
            overlay(ax, f"{q}_{s}", fd, td)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"Section {shown[0] if shown else ''}: PSDs of its displacements and loads per unit span", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "buffeting_sections.png"), dpi=110)
    plt.close(fig)

    comparison = os.path.join(directory, "comparison.csv")
    if os.path.exists(comparison):
        r = [x for x in rows(comparison) if x["checked"] == "1"]
        fig, ax = plt.subplots(figsize=(7, 3))
        ratio = [float(x["ratio"]) for x in r]
        err = [float(x["rms_half_width_95"]) / float(x["rms_frequency_domain"]) for x in r]
        ax.errorbar(range(len(r)), ratio, yerr=err, fmt="o", capsize=3)
        ax.axhline(1.0, color="k", lw=0.6)
        for bound in (0.95, 1.05):
            ax.axhline(bound, color="r", lw=0.5, ls="--")
        ax.set_xticks(range(len(r)))
        ax.set_xticklabels([x["name"] for x in r], fontsize=8)
        ax.set_ylabel("RMS time / frequency", fontsize=8)
        ax.set_title("Time-domain RMS over the frequency domain's, 95% intervals (batch means)", fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(directory, "buffeting_rms.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_buffeting.py DIR")
    main(sys.argv[1])
