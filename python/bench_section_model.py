#!/usr/bin/env python3
"""Speed of windloads.SectionModel.run from Python, beside the C++ benchmark and beside a plain
NumPy/Python implementation of the same exact recursion (what a user writes today).

    /usr/bin/python3 python/bench_section_model.py [--build BUILD] [--steps 1000000] [--plain-steps 20000]

The case is the C++ benchmark's (src/tools/bench_main.cpp, BM_SectionStep/exact): Akashi, all four
self-excited functions and the two gust channels, ds = 0.01 (dt = 1/128 s, U = ds B / (2 dt)),
alpha = 0.01 cos(0.5 s), hdot = 0.1 sin(0.3 s), w = 0.5 sin(0.7 s), u = 0.8 cos(0.2 s).  Prints
the time per step of each and the ratios.  Targets (issue 12): run within 1.5x of the C++ step,
and at least 100x faster than the plain Python loop.  A program that prints figures, not a test.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DT = 1.0 / 128.0
DS = 0.01


def inputs(n, model):
    s = np.arange(n) * DS
    return dict(time=np.arange(n) * DT, h=np.zeros(n), hdot=0.1 * np.sin(0.3 * s), alpha=0.01 * np.cos(0.5 * s),
                alphadot=np.zeros(n), u=0.8 * np.cos(0.2 * s), w=0.5 * np.sin(0.7 * s))


# CPU time, not wall time: this machine's 2 cores are shared, and a wall clock counts the time
# other processes had the core.  process_time() includes the kernel's time on our behalf (the
# page faults of new output arrays), as Google Benchmark's cpu_time does for the C++ loop.
clock = time.process_time


def best_of(repeats, f):
    times = []
    for _ in range(repeats):
        start = clock()
        f()
        times.append(clock() - start)
    return min(times)


def cpp_step_ns(build):
    """BM_SectionStep/exact's CPU time per step [ns] from windloads-bench (Google Benchmark,
    JSON): the fastest of 5 repetitions, as the Python figures are the fastest of theirs."""
    exe = build / "bin" / "windloads-bench"
    out = subprocess.run([str(exe), "--benchmark_filter=BM_SectionStep/exact", "--benchmark_format=json",
                          "--benchmark_repetitions=5"], capture_output=True, text=True, check=True)
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}
    runs = [r for r in json.loads(out.stdout)["benchmarks"] if r.get("run_type") == "iteration"]
    return min(r["cpu_time"] * scale[r["time_unit"]] for r in runs)


# ---------------------------------------------------------------------------------------------
# The plain implementation: the exact recursion of exact_memory.hpp written out in NumPy and
# Python, as a user would without the package (weights once for the fixed step, then a loop).

def moments(z):
    """M_0, M_1, M_2 of exact_memory.hpp (series for z < 1, where the recurrence cancels)."""
    m0 = -np.expm1(-z)
    if z < 1.0:
        n = np.arange(24)
        s1 = np.sum((-z) ** n / np.array([math.factorial(k + 2) for k in n], dtype=float))
        s2 = np.sum((-z) ** n / np.array([math.factorial(k + 3) for k in n], dtype=float))
        return m0, z * s1, 2.0 * z * s2
    m1 = 1.0 - m0 / z
    return m0, m1, 1.0 - 2.0 * m1 / z


def weights(a, b, ds, quadratic):
    """(decay, weight_previous, weight_old, weight_new) per term; r = 1 (a fixed step)."""
    out = []
    for aj, bj in zip(a, b):
        if bj == 0.0:
            out.append((1.0, 0.0, 0.0, 0.0))
            continue
        m0, m1, m2 = moments(bj * ds)
        if quadratic:
            out.append((math.exp(-bj * ds), aj * (m2 - m1) / 2.0, aj * (m0 - m2), aj * (m2 + m1) / 2.0))
        else:
            out.append((math.exp(-bj * ds), 0.0, aj * (m0 - m1), aj * m1))
    return out


def plain_python(deck, U, rho, x, n):
    """Per step: six memory channels (lift/moment from alpha, from hdot/U, from w/U) and the loads."""
    B = deck.width
    q = 0.5 * rho * U * U
    qB, qBB = q * B, q * B * B
    c = deck.static_coefficients(0.0)
    cs = deck.static_slopes(0.0)
    f = deck.functions
    channels = [f["lift_alpha"], f["lift_heave"], f["moment_alpha"], f["moment_heave"], f["lift_heave"], f["moment_heave"]]
    phi0 = [fn.initial_value() for fn in channels]
    first = [weights(fn.a, fn.b, DS, False) for fn in channels]
    later = [weights(fn.a, fn.b, DS, True) for fn in channels]
    y = [[0.0] * fn.terms for fn in channels]
    last = [0.0] * 6
    prev = [0.0] * 6
    lift = np.empty(n)
    moment = np.empty(n)
    drag = np.empty(n)
    t, hdot, alpha, u, w = (x[k].tolist() for k in ("time", "hdot", "alpha", "u", "w"))
    for i in range(n):
        xs = [alpha[i], hdot[i] / U, alpha[i], hdot[i] / U, w[i] / U, w[i] / U]
        r = [0.0] * 6
        for ch in range(6):
            if i == 0:
                last[ch] = prev[ch] = xs[ch]
            else:
                ws = first[ch] if i == 1 else later[ch]
                yc = y[ch]
                for j, (e, wp, wo, wn) in enumerate(ws):
                    yc[j] = e * yc[j] + wp * prev[ch] + wo * last[ch] + wn * xs[ch]
                prev[ch], last[ch] = last[ch], xs[ch]
            r[ch] = phi0[ch] * xs[ch] + sum(y[ch])
        beta = w[i] / U
        drag[i] = qB * c["drag"] + 2.0 * u[i] / U * qB * c["drag"] + qB * (cs["drag"] + c["lift"]) * beta
        lift[i] = (qB * c["lift"] + qB * deck.lift_slope * (r[0] + r[1]) + qB * deck.lift_slope * r[4]
                   + 2.0 * u[i] / U * qB * c["lift"] - qB * c["drag"] * beta)
        moment[i] = qBB * c["moment"] + qBB * deck.moment_slope * (r[2] + r[3]) + qBB * deck.moment_slope * r[5] + 2.0 * u[i] / U * qBB * c["moment"]
    return drag, lift, moment


def plain_numpy(deck, U, rho, x, n):
    """The same with the channels as small NumPy arrays per step (vectorised over the terms)."""
    B = deck.width
    q = 0.5 * rho * U * U
    f = deck.functions
    channels = [f["lift_alpha"], f["lift_heave"], f["moment_alpha"], f["moment_heave"], f["lift_heave"], f["moment_heave"]]
    phi0 = np.array([fn.initial_value() for fn in channels])
    def table(quadratic):
        w = np.zeros((6, 4, 4))
        w[:, :, 0] = 1.0
        for ch, fn in enumerate(channels):
            w[ch, :fn.terms] = weights(fn.a, fn.b, DS, quadratic)
        return w
    first, later = table(False), table(True)
    y = np.zeros((6, 4))
    last = np.zeros(6)
    prev = np.zeros(6)
    c = deck.static_coefficients(0.0)
    cs = deck.static_slopes(0.0)
    slopes = np.array([deck.lift_slope * q * B, deck.lift_slope * q * B, deck.moment_slope * q * B * B,
                       deck.moment_slope * q * B * B, deck.lift_slope * q * B, deck.moment_slope * q * B * B])
    out = np.empty((n, 3))
    for i in range(n):
        xs = np.array([x["alpha"][i], x["hdot"][i] / U, x["alpha"][i], x["hdot"][i] / U, x["w"][i] / U, x["w"][i] / U])
        if i == 0:
            last[:] = xs
            prev[:] = xs
        else:
            ws = first if i == 1 else later
            y = ws[:, :, 0] * y + ws[:, :, 1] * prev[:, None] + ws[:, :, 2] * last[:, None] + ws[:, :, 3] * xs[:, None]
            prev, last = last, xs
        r = slopes * (phi0 * xs + y.sum(axis=1))
        gust = 2.0 * x["u"][i] / U
        beta = x["w"][i] / U
        out[i] = [q * B * (c["drag"] * (1 + gust) + (cs["drag"] + c["lift"]) * beta),
                  q * B * c["lift"] * (1 + gust) + r[0] + r[1] + r[4] - q * B * c["drag"] * beta,
                  q * B * B * c["moment"] * (1 + gust) + r[2] + r[3] + r[5]]
    return out[:, 0], out[:, 1], out[:, 2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", type=Path, default=HERE.parent / "build", help="the build folder (default: ../build)")
    parser.add_argument("--steps", type=int, default=1_000_000)
    parser.add_argument("--plain-steps", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    sys.path.insert(0, str(args.build / "python"))
    import windloads

    deck = windloads.Deck.load("akashi")
    U = DS * deck.width / (2.0 * DT)
    model = windloads.SectionModel(deck, U)
    x = inputs(args.steps, model)

    cpp = cpp_step_ns(args.build)  # again after the Python runs: the faster of the two

    # The first run of the process writes into new memory (a page fault per page on first
    # touch); a run after the arrays of an earlier one were dropped gets that memory back from
    # the model (python/src/section_model.cpp, OutputPool); out= writes into given arrays.
    start = clock()
    model.run(**x)
    t_first = (clock() - start) / args.steps * 1e9

    def again():
        model.reset()
        model.run(**x)

    t_run = best_of(args.repeats, again) / args.steps * 1e9
    model.reset()
    reused = model.run(**x)

    def into():
        model.reset()
        model.run(**x, out=reused)

    t_into = best_of(args.repeats, into) / args.steps * 1e9
    cpp = min(cpp, cpp_step_ns(args.build))

    n = args.plain_steps
    small = {k: v[:n] for k, v in x.items()}
    rho = model.parameters["air_density"]
    plain_runs = 3
    t_python = best_of(plain_runs, lambda: plain_python(deck, U, rho, small, n)) / n * 1e9
    t_numpy = best_of(plain_runs, lambda: plain_numpy(deck, U, rho, small, n)) / n * 1e9
    py_drag, py_lift, py_moment = plain_python(deck, U, rho, small, n)
    np_drag, np_lift, np_moment = plain_numpy(deck, U, rho, small, n)
    model.reset()
    ref = model.run(**small)
    agreement = max(np.max(np.abs(a - b)) / np.max(np.abs(b)) for a, b in
                    ((py_lift, ref.lift), (py_moment, ref.moment), (py_drag, ref.drag), (np_lift, ref.lift), (np_moment, ref.moment)))
    plain = min(t_python, t_numpy)

    print(f"SectionModel step, Akashi, all four functions + gust channels, ds = {DS}, with gusts (CPU time per step)")
    print(f"  C++ windloads-bench BM_SectionStep/exact (best of 10) {cpp:9.1f} ns/step")
    print(f"  Python SectionModel.run, {args.steps:.0e} steps:")
    print(f"    repeated (best of {args.repeats}; memory of dropped results)  {t_run:9.1f} ns/step  {1e9 / t_run:10.3g} steps/s  "
          f"{t_run / cpp:5.2f}x the C++ step")
    print(f"    into out= (the arrays of an earlier run)     {t_into:9.1f} ns/step  {1e9 / t_into:10.3g} steps/s  "
          f"{t_into / cpp:5.2f}x the C++ step")
    print(f"    first run of the process (new memory)       {t_first:9.1f} ns/step  {1e9 / t_first:10.3g} steps/s  "
          f"{t_first / cpp:5.2f}x the C++ step")
    print(f"  plain Python loop ({n} steps, best of {plain_runs})      {t_python:9.1f} ns/step  {t_python / t_run:8.0f}x run's time")
    print(f"  plain NumPy-per-step loop ({n} steps, best of {plain_runs}) {t_numpy:9.1f} ns/step  {t_numpy / t_run:8.0f}x run's time")
    print(f"  (the plain loops agree with run to {agreement:.1e} relative)")
    print(f"targets (repeated run): <= 1.5x the C++ step: {'met' if t_run <= 1.5 * cpp else 'MISSED'} ({t_run / cpp:.2f}x); "
          f">= 100x faster than the faster plain loop: {'met' if plain >= 100 * t_run else 'MISSED'} ({plain / t_run:.0f}x)")


if __name__ == "__main__":
    main()
