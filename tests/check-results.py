#!/usr/bin/env python3
"""Every number vibreport writes, checked where it is written.

Runs vibreport on small models whose answers this script computes itself
(its own matrices from the model's data, a complex Gaussian elimination
of its own, no LAPACK, nothing read back from the program but the files)
and compares results.json's fields and the CSVs' columns with them: the
phasors of phased forces, velocities and accelerations, the speed in its
three units, the elements' relative motion and force, the floor's load and
the transmissibility, the time history, the frequency grid and each
column of the frequency-response and speed-sweep CSVs, the RMS velocity
and the peak-to-peak amplitude.  A sign, a unit factor or a dropped
conversion anywhere between the solve and a written number fails here.

Conventions (docs/definitions.md): a force A sin(w t + p) is the phasor
A e^{i p}; a response x = X sin(w t - lag) has the phasor X e^{-i lag}.

usage: check-results.py VIBREPORT ROOT
"""
import cmath
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL", what)


def close(a, b, what, rel=1e-9, scale=None):
    s = scale if scale is not None else max(abs(a), abs(b), 1e-300)
    check(abs(a - b) <= rel * s, "%s: %r vs %r" % (what, a, b))


def lag_close(a, b, what, tol=1e-9):
    d = (a - b + math.pi) % (2 * math.pi) - math.pi
    check(abs(d) <= tol, "%s: lag %r vs %r" % (what, a, b))


def solve(A, b):
    """A x = b by Gaussian elimination with partial pivoting (complex)."""
    n = len(b)
    A = [row[:] for row in A]
    b = b[:]
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(A[i][k]))
        A[k], A[p] = A[p], A[k]
        b[k], b[p] = b[p], b[k]
        for i in range(k + 1, n):
            f = A[i][k] / A[k][k]
            for j in range(k, n):
                A[i][j] -= f * A[k][j]
            b[i] -= f * b[k]
    x = [0j] * n
    for k in reversed(range(n)):
        x[k] = (b[k] - sum(A[k][j] * x[j] for j in range(k + 1, n))) / A[k][k]
    return x


class Chain:
    """Masses on springs with dashpots, Rayleigh damping alpha M + beta K
    (exact as modal ratios when every mode is solved), forces with phases."""

    def __init__(self, masses, springs, alpha=0.0, beta=0.0):
        self.names = [m[0] for m in masses]
        self.m = [m[1] for m in masses]
        self.springs = springs  # (name, a, b or None for ground, k, c)
        self.alpha, self.beta = alpha, beta
        n = len(masses)
        self.K = [[0.0] * n for _ in range(n)]
        self.C = [[0.0] * n for _ in range(n)]
        for _, a, b, k, c in springs:
            for A, v in ((self.K, k), (self.C, c)):
                i = self.names.index(a)
                A[i][i] += v
                if b is not None:
                    j = self.names.index(b)
                    A[j][j] += v
                    A[i][j] -= v
                    A[j][i] -= v

    def Z(self, w):
        n = len(self.m)
        return [[self.K[i][j] - (w * w * self.m[i] if i == j else 0)
                 + 1j * w * (self.C[i][j] + self.alpha * (self.m[i] if i == j else 0) + self.beta * self.K[i][j])
                 for j in range(n)] for i in range(n)]

    def X(self, w, F):
        return solve(self.Z(w), F)

    def yaml(self, title, extra):
        lines = ["title: %s" % title, "masses:"]
        lines += ["  - {name: %s, mass: %r}" % (nm, m) for nm, m in zip(self.names, self.m)]
        lines.append("springs:")
        for name, a, b, k, c in self.springs:
            lines.append("  - {name: %s, between: [%s, %s], stiffness: %r, damping: %r}"
                         % (name, a, b or "ground", k, c))
        if self.alpha or self.beta:
            lines.append("damping: {rayleigh: {alpha: %r, beta: %r}}" % (self.alpha, self.beta))
        return "\n".join(lines) + "\n" + extra


def run(vib, tmp, name, text, formats="json,csv"):
    path = os.path.join(tmp, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(tmp, name)
    p = subprocess.run([vib, "-q", "-f", formats, "-o", out, path], capture_output=True, text=True)
    check(p.returncode == 0, "%s: vibreport exit %d: %s" % (name, p.returncode, p.stderr.strip()))
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f), out


def run_file(vib, path, out, formats="json"):
    """A case file as a user runs it: its results.json and output folder."""
    p = subprocess.run([vib, "-q", "-f", formats, "-o", out, path], capture_output=True, text=True)
    check(p.returncode == 0, "%s: exit %d: %s" % (path, p.returncode, p.stderr.strip()))
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f), out


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]


def phased_forces(vib, tmp):
    """Two masses, dashpots and Rayleigh damping, two forces in different
    phases: every field of the steady state, the elements, the floor."""
    ch = Chain([("a", 2.0), ("b", 1.5)],
               [("k1", "a", None, 2000.0, 3.0), ("k2", "a", "b", 1000.0, 1.2), ("k3", "b", None, 500.0, 0.0)],
               alpha=0.3, beta=2e-4)
    w = 25.0
    F = [10 * cmath.exp(0.7j), 4 * cmath.exp(-1.2j)]
    r, out = run(vib, tmp, "phased", ch.yaml("phased forces",
                 "excitation:\n  omega: 25\n  forces: [{at: a, amplitude: 10, phase: 0.7}, "
                 "{at: b, amplitude: 4, phase: -1.2}]\n"
                 "analysis:\n  time: {start: 0, end: 0.5, samples: 101}\n"
                 "  frequency_response: {from: 1, to: 20, points: 41, quantity: velocity}\n"
                 "  speed_sweep: {from_rpm: 30, to_rpm: 300, points: 28}\n"))
    X = ch.X(w, F)
    ex, resp = r["excitation"], r["response"]
    close(ex["omega_rad_s"], w, "excitation.omega_rad_s")
    close(ex["frequency_hz"], w / (2 * math.pi), "excitation.frequency_hz")
    close(ex["speed_rpm"], w * 60 / (2 * math.pi), "excitation.speed_rpm")
    for j in range(2):
        close(ex["force_amplitude"][j], abs(F[j]), "excitation.force_amplitude[%d]" % j)
        lag_close(ex["force_phase_rad"][j], cmath.phase(F[j]), "excitation.force_phase_rad[%d]" % j)
        close(resp["amplitude"][j], abs(X[j]), "response.amplitude[%d]" % j)
        lag_close(resp["phase_rad"][j], -cmath.phase(X[j]), "response.phase_rad[%d]" % j)
        close(resp["velocity"][j], w * abs(X[j]), "response.velocity[%d]" % j)
        close(resp["acceleration"][j], w * w * abs(X[j]), "response.acceleration[%d]" % j)
        close(resp["velocity_rms"][j], w * abs(X[j]) / math.sqrt(2), "response.velocity_rms[%d]" % j)
        close(resp["peak_to_peak"][j], 2 * abs(X[j]), "response.peak_to_peak[%d]" % j)
    # the elements: relative motion X_a - X_b and force (k + i w c)(X_a - X_b)
    ends = {"a": X[0], "b": X[1], None: 0}
    floor = 0j
    for e, (name, a, b, k, c) in zip(r["elements"], ch.springs):
        rel = ends[a] - ends[b]
        force = (k + 1j * w * c) * rel
        close(e["relative_amplitude"], abs(rel), "elements.%s.relative_amplitude" % name)
        lag_close(e["relative_phase_rad"], -cmath.phase(rel), "elements.%s.relative_phase_rad" % name)
        close(e["force_amplitude"], abs(force), "elements.%s.force_amplitude" % name)
        lag_close(e["force_phase_rad"], -cmath.phase(force), "elements.%s.force_phase_rad" % name)
        if b is None:
            floor += force
    tr = r["transmitted"]
    close(tr["force"]["amplitude"], abs(floor), "transmitted.force.amplitude")
    lag_close(tr["force"]["phase_rad"], -cmath.phase(floor), "transmitted.force.phase_rad")
    check(tr["transmissibility"] is None and "phase" in tr.get("transmissibility_reason", ""),
          "forces in two phases: no transmissibility (%r)" % tr.get("transmissibility"))
    # time-response.csv: x_j(t) = |X_j| sin(w t - lag_j)
    head, rows = read_csv(os.path.join(out, "time-response.csv"))
    check(head == ["t", "a", "b"], "time-response.csv header %r" % head)
    check(len(rows) == 101 and abs(rows[0][0]) < 1e-15 and abs(rows[-1][0] - 0.5) < 1e-12,
          "time-response.csv: 101 samples over [0, 0.5] s")
    worst = 0.0
    for row in rows:
        t = row[0]
        for j in range(2):
            want = (X[j] * cmath.exp(1j * w * t)).imag
            worst = max(worst, abs(row[1 + j] - want) / abs(X[j]))
    check(worst < 1e-9, "time-response.csv against X sin(w t - lag) (%.2g)" % worst)
    sweep_csv(ch, F, out, r, "frequency-response.csv", "frequency_hz", 1, 20, 41, True, 1)
    sweep_csv(ch, F, out, r, "speed-sweep.csv", "speed_rpm", 30, 300, 28, False, 0)


def sweep_csv(ch, F, out, r, name, xhead, lo, hi, npts, logx, power):
    """A sweep's CSV and its results.json block: the grid, each DOF's
    amplitude (times w^power) and lag (power quarter periods less)."""
    head, rows = read_csv(os.path.join(out, name))
    check(head == [xhead, "a", "b", "lag_a", "lag_b"], "%s header %r" % (name, head))
    check(len(rows) == npts, "%s: %d rows" % (name, len(rows)))
    block = r["frequency_response" if xhead == "frequency_hz" else "speed_sweep"]
    xs = block["frequency_hz" if xhead == "frequency_hz" else "speed_rpm"]
    for i, row in enumerate(rows):
        u = i / (npts - 1)
        x = lo * (hi / lo) ** u if logx else lo + (hi - lo) * u
        close(row[0], x, "%s grid point %d" % (name, i), rel=1e-12)
        close(xs[i], x, "%s in results.json, point %d" % (xhead, i), rel=1e-12)
        w = 2 * math.pi * x / (1 if xhead == "frequency_hz" else 60)
        X = ch.X(w, F)
        for j in range(2):
            V = X[j] * (1j * w) ** power
            close(row[1 + j], abs(V), "%s %s at %g" % (name, "ab"[j], x))
            lag_close(row[3 + j], -cmath.phase(V), "%s lag_%s at %g" % (name, "ab"[j], x))
            close(block["amplitude"][i][j], abs(V), "%s.amplitude at %g" % (name, x))
            lag_close(block["phase_rad"][i][j], -cmath.phase(V), "%s.phase_rad at %g" % (name, x))


def transfer_functions(vib, tmp):
    """Frequency response functions H_kj = X_k/F_j, a unit force at j
    alone (Ewins, Modal Testing, sec. 2.3): mobility i w H, in
    results.json's frequency_response.transfer and transfer-functions.csv,
    against this script's own inverse of Z; and they are not the
    operating deflection response of the case's two forces."""
    ch = Chain([("a", 2.0), ("b", 1.5)],
               [("k1", "a", None, 2000.0, 3.0), ("k2", "a", "b", 1000.0, 1.2), ("k3", "b", None, 500.0, 0.0)],
               alpha=0.3, beta=2e-4)
    r, out = run(vib, tmp, "transfer", ch.yaml("transfer functions",
                 "excitation:\n  omega: 25\n  forces: [{at: a, amplitude: 10}, {at: b, amplitude: 4, phase: 1}]\n"
                 "analysis:\n  frequency_response: {from: 2, to: 12, points: 21, scale: linear, "
                 "quantity: mobility, inputs: [a, b], outputs: [b, a]}\n"))
    fr = r["frequency_response"]
    check(fr["transfer_quantity"] == "mobility", "transfer_quantity %r" % fr.get("transfer_quantity"))
    pairs = [(i, o) for i in ("a", "b") for o in ("b", "a")]
    check([(t["input"], t["output"]) for t in fr["transfer"]] == pairs, "transfer pairs in order")
    head, rows = read_csv(os.path.join(out, "transfer-functions.csv"))
    want_head = ["frequency_hz"] + ["H_%s_%s" % (o, i) for i, o in pairs] + ["lag_%s_%s" % (o, i) for i, o in pairs]
    check(head == want_head, "transfer-functions.csv header %r" % head)
    for p in range(21):
        f = 2 + 10 * p / 20
        w = 2 * math.pi * f
        close(rows[p][0], f, "transfer-functions.csv frequency %d" % p, rel=1e-12)
        for q, (i, o) in enumerate(pairs):
            unit = [1 + 0j if n == i else 0j for n in ("a", "b")]
            H = ch.X(w, unit)["ab".index(o)] * 1j * w
            t = fr["transfer"][q]
            close(t["amplitude"][p], abs(H), "transfer %s->%s |H| at %g Hz" % (i, o, f))
            lag_close(t["phase_rad"][p], -cmath.phase(H), "transfer %s->%s lag at %g Hz" % (i, o, f))
            close(rows[p][1 + q], abs(H), "transfer-functions.csv H_%s_%s at %g Hz" % (o, i, f))
            lag_close(rows[p][1 + len(pairs) + q], -cmath.phase(H), "transfer-functions.csv lag at %g Hz" % f)
    ods = fr["amplitude"][0][0]
    H = ch.X(2 * math.pi * 2, [10 + 0j, 4 * cmath.exp(1j)])[0] * 1j * 2 * math.pi * 2
    close(ods, abs(H), "the operating deflection response stays the loads' response")


def one_force(vib, tmp):
    """One force on an isolator: |F_T|/|F| = sqrt(1 + (2 z r)^2) /
    sqrt((1 - r^2)^2 + (2 z r)^2) (Rao, Mechanical Vibrations, sec. 9.10)."""
    m, k, c, w, F0 = 20.0, 8.0e4, 160.0, 110.0, 50.0
    r, _ = run(vib, tmp, "isolator", "title: isolator\nmasses: [{name: m, mass: 20}]\n"
               "springs: [{name: k, between: [m, ground], stiffness: 8.0e4, damping: 160}]\n"
               "excitation: {omega: 110, forces: [{at: m, amplitude: 50, phase: 0.3}]}\n", "json")
    wn, z = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    q = w / wn
    T = math.sqrt(1 + (2 * z * q) ** 2) / math.sqrt((1 - q * q) ** 2 + (2 * z * q) ** 2)
    tr = r["transmitted"]
    close(tr["transmissibility"], T, "transmitted.transmissibility, one force")
    close(tr["force"]["amplitude"], T * F0, "transmitted.force.amplitude, one force")
    close(tr["applied"], F0, "transmitted.applied")
    check(tr["applied_unit"] == "N" and tr["force"]["unit"] == "N", "transmitted units")


def base_motion(vib, tmp):
    """A floor moving Y sin(w t) under an isolator with modal damping z:
    |X/Y| = sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2)), the lag
    atan2(2 z r^3, 1 - r^2 + (2 z r)^2) (Rao, sec. 3.6.2), damping on the
    motion relative to the floor; no force transmissibility."""
    r, _ = run(vib, tmp, "floor", "title: isolator on a floor\nmasses: [{name: m, mass: 1}]\n"
               "springs: [{name: mount, between: [m, ground], stiffness: 1600}]\ndamping: {ratio: 0.1}\n"
               "excitation: {frequency_hz: 10, base: [{springs: [mount], displacement: 0.001}]}\n", "json")
    z, q = 0.1, 2 * math.pi * 10 / 40
    T = math.sqrt((1 + (2 * z * q) ** 2) / ((1 - q * q) ** 2 + (2 * z * q) ** 2))
    close(r["response"]["transmissibility"][0], T, "response.transmissibility |X/Y|")
    close(r["response"]["amplitude"][0], T * 1e-3, "response.amplitude under floor motion")
    lag_close(r["response"]["phase_rad"][0], math.atan2(2 * z * q ** 3, 1 - q * q + (2 * z * q) ** 2),
              "response.phase_rad under floor motion")
    check(r["transmitted"]["transmissibility"] is None, "floor motion: no force transmissibility")


def participation(vib, tmp):
    """Effective modal mass of the two-storey shear frame m1 = 2m, m2 = m,
    k1 = 2k, k2 = k (Chopra, Dynamics of Structures, Example 13.1 and
    sec. 13.2.5): phi_1 = [1/2, 1], phi_2 = [-1, 1], so Gamma_n = L_n / M_n
    with L = phi' M 1 gives effective masses 8m/3 and m/3 of the total 3m.
    Also Gamma recomputed from results.json's own mode shapes, and the
    warning when the one mode asked for holds 8/9 < 90 %."""
    m, k = 100.0, 1.0e4
    frame = ("title: two-storey frame\nmasses: [{name: floor1, mass: 200}, {name: floor2, mass: 100}]\n"
             "springs: [{name: k1, between: [floor1, ground], stiffness: 2.0e4},\n"
             "          {name: k2, between: [floor1, floor2], stiffness: 1.0e4}]\n")
    r, _ = run(vib, tmp, "frame2", frame, "json")
    p = r["participation"]
    close(p["total_mass"], 3 * m, "participation.total_mass = r'Mr")
    close(p["effective_mass"][0], 8 * m / 3, "participation.effective_mass, mode 1 (8m/3)")
    close(p["effective_mass"][1], m / 3, "participation.effective_mass, mode 2 (m/3)")
    close(p["fraction"][0], 8 / 9, "participation.fraction, mode 1")
    close(p["cumulative"][1], 1.0, "participation.cumulative over all modes")
    masses = [2 * m, m]
    for kk, phi in enumerate(r["mode_shapes"]):
        g = sum(masses[i] * phi[i] for i in range(2))
        close(p["factors"][kk], g, "participation.factors = phi' M r from mode_shapes, mode %d" % (kk + 1))
        close(p["effective_mass"][kk], g * g, "participation.effective_mass = factor^2, mode %d" % (kk + 1))
    path = os.path.join(tmp, "frame1.yaml")
    with open(path, "w") as f:
        f.write(frame + "analysis: {modes: 1}\n")
    out = subprocess.run([vib, "-q", "-f", "json", "-o", os.path.join(tmp, "frame1"), path], capture_output=True,
                         text=True)
    check(out.returncode == 0 and "the lowest mode holds 88.9 % of the mass the supports move" in out.stderr,
          "participation: the warning under 90 %%: %s" % out.stderr.strip())


def orders(vib, tmp):
    """A fixed force at 1x and an unbalance at 2x, m e (2 w)^2: the RMS
    velocity over both orders sqrt(sum_k (w_k A_k)^2 / 2), and the
    peak-to-peak of their sum, sampled here."""
    ch = Chain([("m", 3.0)], [("k", "m", None, 3.0e4, 20.0)])
    w = 40.0
    r, _ = run(vib, tmp, "orders", ch.yaml("two orders",
               "excitation:\n  omega: 40\n  forces: [{at: m, amplitude: 5}, "
               "{at: m, unbalance: 0.002, order: 2, phase: 0.4}]\n"), "json")
    X1 = ch.X(w, [5 + 0j])[0]
    X2 = ch.X(2 * w, [0.002 * (2 * w) ** 2 * cmath.exp(0.4j)])[0]
    resp = r["response"]
    close(resp["velocity_rms"][0], math.sqrt((w * abs(X1)) ** 2 / 2 + (2 * w * abs(X2)) ** 2 / 2),
          "response.velocity_rms over two orders")
    xs = [(X1 * cmath.exp(1j * w * t) + X2 * cmath.exp(2j * w * t)).imag
          for t in (2 * math.pi / w * i / 20000 for i in range(20000))]
    close(resp["peak_to_peak"][0], max(xs) - min(xs), "response.peak_to_peak over two orders", rel=1e-6)
    o2 = resp["orders"][1]
    close(o2["order"], 2, "response.orders[1].order")
    close(o2["amplitude"][0], abs(X2), "response.orders[1].amplitude")
    lag_close(o2["phase_rad"][0], -cmath.phase(X2), "response.orders[1].phase_rad")


def truncated_sweep(vib, root, tmp):
    """With the lowest modes only, the frequency response stops at the
    highest mode solved (or the forcing, above it) unless asked further."""
    r, _ = run_file(vib, os.path.join(root, "tests/data/chain-modes.yaml"), os.path.join(tmp, "chain-modes"))
    top = max(r["natural_frequencies"]["hz"][-1], r["excitation"]["frequency_hz"])
    check(r["frequency_response"]["frequency_hz"][-1] <= top * (1 + 1e-12),
          "a truncated sweep stops at the highest mode solved (%g Hz, the sweep %g Hz)"
          % (top, r["frequency_response"]["frequency_hz"][-1]))


def formats_choose_files(vib, root, tmp):
    """-f json holds what the report would show: the template's sweeps,
    critical speeds, transient and measures, whatever -f says."""
    r, out = run_file(vib, os.path.join(root, "cases/lathe.yaml"), os.path.join(tmp, "lathe-json"))
    for key in ("frequency_response", "speed_sweep", "critical_speeds", "transient", "measures"):
        check(key in r, "-f json holds %s" % key)
    check(sorted(os.listdir(out)) == ["results.json"], "-f json writes results.json alone: %s" % os.listdir(out))


def main():
    vib = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        phased_forces(vib, tmp)
        transfer_functions(vib, tmp)
        one_force(vib, tmp)
        base_motion(vib, tmp)
        orders(vib, tmp)
        participation(vib, tmp)
        truncated_sweep(vib, sys.argv[2], tmp)
        formats_choose_files(vib, sys.argv[2], tmp)
    print("results: %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
