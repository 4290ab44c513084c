#!/usr/bin/python3
"""The equivalent of `vibreport cases/lathe-paper.yaml` in Python/matplotlib,
for the benchmark only: the same solve, the same outputs (results.json,
time-response.csv, four SVG figures and a multi-page PDF).  Not a test."""
import json, math, os, sys

import numpy as np
import scipy.linalg as la
import yaml
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.backends.backend_pdf import PdfPages

case_path, out = sys.argv[1], sys.argv[2]
os.makedirs(os.path.join(out, "figures"), exist_ok=True)
case = yaml.safe_load(open(case_path))
mx = case["matrices"]
labels = mx["labels"]
n = len(labels)
M = np.diag(mx["mass"]).astype(float)
K = np.array(mx["stiffness"], float) * float(mx.get("scale", {}).get("stiffness", 1))
zeta = np.full(n, case["damping"]["ratio"])
w = case["excitation"]["speed_rpm"] * 2 * math.pi / 60
F = np.zeros(n)
for f in case["excitation"]["forces"]:
    F[labels.index(f["at"])] += f["amplitude"]

lam, phi = la.eigh(K, M)
om = np.sqrt(np.abs(lam))
Q = phi.T @ F
den = om**2 - w**2 + 2j * zeta * om * w
Xm = phi @ (Q / den)
Cm = M @ phi @ np.diag(2 * zeta * om) @ phi.T @ M
X = np.linalg.solve(K - w**2 * M + 1j * w * Cm, F)
A, lag = np.abs(X), -np.angle(X)
t = np.linspace(0, 0.2, 2000)
x = A[None, :] * np.sin(w * t[:, None] - lag[None, :])
json.dump({"natural_frequencies": om.tolist(), "amplitude": A.tolist(), "phase": lag.tolist(),
           "modal_force": Q.tolist(), "difference": float(np.max(np.abs(X - Xm)) / np.max(A))},
          open(os.path.join(out, "results.json"), "w"), indent=2)
np.savetxt(os.path.join(out, "time-response.csv"), np.column_stack([t, x]), delimiter=",",
           header="t," + ",".join(labels), comments="")

figs = []
fig, ax = plt.subplots(figsize=(6.7, 3.5))
for j in range(n):
    ax.add_patch(plt.Rectangle((j, 1), 0.8, 0.4, fill=False))
    ax.text(j + 0.4, 1.2, labels[j], ha="center", fontsize=8)
ax.set_xlim(-0.5, n); ax.set_ylim(0, 2); ax.axis("off")
figs.append(("schematic", fig))
fig, axs = plt.subplots(3, 2, figsize=(6.7, 6))
for k, a in enumerate(axs.flat):
    a.barh(labels, phi[:, k]); a.set_title(f"Mode {k+1} — ω = {om[k]:.6g} rad/s", fontsize=9)
figs.append(("modes", fig))
fig, axs = plt.subplots(3, 2, figsize=(6.7, 7), sharex=True)
for j, a in enumerate(axs.flat):
    a.plot(t * 1e3, x[:, j] * 1e6); a.set_title(f"{labels[j]}  A = {A[j]*1e6:.4g} µm", fontsize=9)
figs.append(("responses", fig))
fig, axs = plt.subplots(3, 1, figsize=(6.7, 6.5))
tt = np.linspace(0, 3 * 2 * math.pi / w, 600)
for j, s in ((0, "-"), (3, "--")):
    y = A[j] * np.sin(w * tt - lag[j]) * 1e6
    axs[0].plot(tt * 1e3, y, s); axs[1 if j == 0 else 2].plot(tt * 1e3, y, s)
figs.append(("exploded", fig))
with PdfPages(os.path.join(out, "report.pdf")) as pdf:
    for name, fig in figs:
        fig.savefig(os.path.join(out, "figures", name + ".svg"))
        pdf.savefig(fig)
