#!/usr/bin/python3
"""Plots of a windloads-fit run: DIR/fit_derivatives.csv and DIR/fit_functions.csv ->
DIR/fit_derivatives.png (measured and fitted H1*..A4* against K, like the thesis' Figure 23) and
DIR/indicial_functions.png (the fitted Phi(s), like its Figure 22).  Needs python3-matplotlib.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"]


def main(directory, name):
    with open(os.path.join(directory, "fit_derivatives.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(2, 4, figsize=(12, 6), sharex=True)
    for ax, n in zip(axes.flat, NAMES):
        for kind, style in (("fitted", "-"), ("measured", "o")):
            sel = [r for r in rows if r["kind"] == kind]
            ax.plot([float(r["K"]) for r in sel], [float(r[n]) for r in sel], style, mfc="none",
                    color="k" if kind == "fitted" else "tab:red", label=kind)
        ax.set_title(n + "*")
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(r"$K = B\omega/U$")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{name}: flutter derivatives (Scanlan's convention), measured and fitted", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "fit_derivatives.png"), dpi=100)
    plt.close(fig)

    with open(os.path.join(directory, "fit_functions.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    s = [float(r["s"]) for r in rows]
    for key, label in (("lift_alpha", r"$\Phi_{L\alpha}$"), ("lift_heave", r"$\Phi_{Lh}$"),
                       ("moment_alpha", r"$\Phi_{M\alpha}$"), ("moment_heave", r"$\Phi_{Mh}$")):
        ax.plot(s, [float(r[key]) for r in rows], label=label)
    ax.set_xlabel("dimensionless time s = 2Ut/B")
    ax.set_ylabel(r"$\Phi(s)$")
    ax.set_title(f"{name}: fitted indicial functions", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "indicial_functions.png"), dpi=100)
    print("plots: fit_derivatives.png indicial_functions.png")


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        print("usage: plot_fit.py DIR [NAME]")
        sys.exit(0 if len(sys.argv) >= 2 else 2)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "")
