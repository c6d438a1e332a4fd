#!/usr/bin/python3
"""Plots of the chapter VII validation written by `windloads-validate --plots DIR`.

Reads DIR/points.csv, DIR/curves.csv and DIR/history.csv; writes DIR/<deck>_<input>_<output>.png
(phase and amplitude against k, like the thesis' Figures 28-31 and 34-37) and DIR/history.png
(input and loads against s, like its Figure 27).  Needs Debian's python3-matplotlib.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(directory, history_deck):
    curves = defaultdict(list)
    for r in read(os.path.join(directory, "curves.csv")):
        curves[(r["deck"], r["input"], r["output"])].append(r)
    points = defaultdict(list)
    for r in read(os.path.join(directory, "points.csv")):
        points[(r["deck"], r["input"], r["output"])].append(r)

    input_label = {"alpha": r"$\alpha(s) = \cos ks$", "heave": r"$z'(s) = \cos ks$"}
    output_label = {"lift": r"$L/(qB)$", "moment": r"$M/(qB^2)$"}
    written = []
    for key, curve in sorted(curves.items()):
        deck, inp, out = key
        fig, (ax_phase, ax_amp) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True)
        k = [float(r["k"]) for r in curve]
        ax_phase.plot(k, [float(r["phase_ref"]) for r in curve], "k-", label=r"$C\,T(k)$ (indicial functions)")
        ax_amp.plot(k, [float(r["amplitude_ref"]) for r in curve], "k-")
        style = {"exact": ("o", "tab:blue", "exact memory (this code)"),
                 "thesis": ("x", "tab:red", r"thesis scheme, eq. 6.3, $s_L$ = 20")}
        for scheme, (marker, color, label) in style.items():
            rows = [r for r in points.get(key, []) if r["scheme"] == scheme]
            if not rows:
                continue
            kk = [float(r["k"]) for r in rows]
            ax_phase.plot(kk, [float(r["phase"]) for r in rows], marker, color=color, label=label, mfc="none")
            ax_amp.plot(kk, [float(r["amplitude"]) for r in rows], marker, color=color, mfc="none")
        published = [r for r in points.get(key, []) if r["scheme"] == "exact" and r["thesis_program_amplitude"]]
        if published:
            kk = [float(r["k"]) for r in published]
            ax_phase.plot(kk, [float(r["thesis_program_phase"]) for r in published], "s", color="tab:green",
                          mfc="none", label="thesis' published program output")
            ax_amp.plot(kk, [float(r["thesis_program_amplitude"]) for r in published], "s", color="tab:green",
                        mfc="none")
        ax_phase.set_ylabel("phase [rad]")
        ax_amp.set_ylabel("amplitude of " + output_label[out])
        ax_amp.set_xlabel(r"reduced frequency $k = \omega B / 2U$")
        ax_phase.set_title(f"{deck}: {out} for {input_label[inp]}")
        ax_phase.grid(True, alpha=0.3)
        ax_amp.grid(True, alpha=0.3)
        ax_phase.legend(fontsize=8)
        fig.tight_layout()
        name = os.path.join(directory, f"{deck}_{inp}_{out}.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        written.append(name)

    history = read(os.path.join(directory, "history.csv"))
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 7.0), sharex=True)
    for scheme, color in (("exact", "tab:blue"), ("thesis", "tab:red")):
        rows = [r for r in history if r["scheme"] == scheme]
        if not rows:
            continue
        s = [float(r["s"]) for r in rows]
        if scheme == "exact":
            axes[0].plot(s, [float(r["alpha"]) for r in rows], "k-")
        axes[1].plot(s, [float(r["lift_N_per_m"]) for r in rows], color=color, label=scheme)
        axes[2].plot(s, [float(r["moment_Nm_per_m"]) for r in rows], color=color, label=scheme)
    axes[0].set_ylabel(r"$\alpha$ [rad]")
    axes[1].set_ylabel("lift [N/m]\n(positive down)")
    axes[2].set_ylabel("moment [N m/m]\n(nose-up)")
    axes[2].set_xlabel("dimensionless time s = 2Ut/B")
    axes[0].set_title(f"{history_deck}: forced rotation, k = 0.5, U = 20 m/s\nself-excited loads", fontsize=10)
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    name = os.path.join(directory, "history.png")
    fig.savefig(name, dpi=110)
    plt.close(fig)
    written.append(name)
    print("plots:", " ".join(os.path.basename(w) for w in written))


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        print("usage: plot_validation.py DIR [DECK_NAME]")
        sys.exit(0 if len(sys.argv) >= 2 else 2)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "")
