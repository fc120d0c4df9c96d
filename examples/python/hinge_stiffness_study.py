#!/usr/bin/env python3
"""How stiff must the flexure hinges be? A study an engineer would run in a notebook.

The twelve hinges' axial stiffness (the paper's FEA gives 3.15e8 N/m) is swept from half to twice
its value. For each hexapod: the payload's sag at zenith and at the horizon, the compensated
command that puts a 6 mm move back where it belongs at 45 deg, and the lowest platform modes.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/hinge_stiffness_study.py --out results/hinge_study

Cells are marked with `# %%` (Jupyter, VS Code and Spyder run them one by one).
"""

# %% Set up
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")  # files, no window (remove for a notebook)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hexbench  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--hexapod", default=os.path.join(HERE, "..", "..", "scenarios", "hexapod.yaml"))
parser.add_argument("--out", default="hinge_study")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

nominal = hexbench.Hexapod.load(args.hexapod)
key = "hinge.axial_stiffness_N_per_m"
k0 = nominal.values(key)[key]
factors = np.array([0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0])
home = nominal.home_pose
move = home + np.array([6e-3, 0, 0, 0, 0, 0])  # Table 3's x move
UM = 1e-6

# %% Sweep
rows = []
for factor in factors:
    hexapod = nominal.with_values({key: factor * k0})  # read again by the strict reader
    ws = hexbench.CompliantModel(hexapod).workspace()
    zenith = ws.solve(home, elevation_deg=90)
    horizon = ws.solve(home, elevation_deg=0)
    compensated = ws.compensate(move, elevation_deg=45)
    modes = ws.modes(elevation_deg=90)
    platform = [f for f, c in zip(modes.frequency, modes.character) if c == "platform"]
    rows.append({
        "factor": factor,
        "k": factor * k0,
        "sag_zenith_um": -zenith.deflection[2] / UM,
        "sag_horizon_um": np.linalg.norm(horizon.deflection[:3]) / UM,
        "correction_um": np.max(np.abs(hexapod.active_length(compensated.correction))) / UM,
        "f1_Hz": platform[0],
        "f_platform_Hz": platform[:8],
    })
    print(f"k = {factor:4.2f} x {k0:.3g} N/m: sag {rows[-1]['sag_zenith_um']:.3f} um at zenith, "
          f"{rows[-1]['sag_horizon_um']:.3f} um at the horizon; compensation up to {rows[-1]['correction_um']:.3f} um "
          f"of leg; first platform mode {platform[0]:.1f} Hz")

# %% A check built another way: a leg-dominated sag goes as 1/k, a leg-dominated frequency as sqrt(k).
sag = np.array([r["sag_zenith_um"] for r in rows])
f1 = np.array([r["f1_Hz"] for r in rows])
i0 = int(np.argmin(np.abs(factors - 1.0)))
print("sag x k relative to nominal:", np.round(sag * factors / sag[i0], 3))
print("f1 / sqrt(k) relative to nominal:", np.round(f1 / np.sqrt(factors) / f1[i0], 3))
# The hinges' bending and the payload's weight on the tilted legs add a little of their own: measured
# within 1 % (sag) and 1.2 % (frequency) over the sweep. Beyond 5 % something is wrong.
if np.max(np.abs(sag * factors / sag[i0] - 1)) > 0.05 or np.max(np.abs(f1 / np.sqrt(factors) / f1[i0] - 1)) > 0.05:
    raise SystemExit("the sag is not about 1/k or the first mode not about sqrt(k): the model is not leg-dominated here")

# %% Plot
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
k = factors * k0 / 1e8
ax = axes[0]
ax.plot(k, sag, "o-", label="zenith (along z)")
ax.plot(k, [r["sag_horizon_um"] for r in rows], "s-", label="horizon (|translation|)")
ax.plot(k, sag[i0] * k[i0] / k, "k:", label="1/k through nominal, zenith")
ax.set(xlabel="hinge axial stiffness (1e8 N/m)", ylabel="pivot sag under the 1.2 t payload (µm)",
       title="Gravity sag")
ax.legend()
ax = axes[1]
ax.plot(k, [r["correction_um"] for r in rows], "o-", color="C2")
ax.set(xlabel="hinge axial stiffness (1e8 N/m)", ylabel="largest leg correction (µm)",
       title="Compensated x 6 mm move at 45°")
ax = axes[2]
# The symmetric hexapod's platform modes come in pairs (x and y alike): one line per distinct frequency.
first = rows[0]["f_platform_Hz"]
groups = []  # runs of modes of one frequency
for m in range(len(first)):
    if groups and abs(first[m] / first[groups[-1][-1]] - 1) < 1e-3:
        groups[-1].append(m)
    else:
        groups.append([m])
for group in groups[:3]:
    label = "platform modes " + ", ".join(str(m + 1) for m in group) + (" (a pair)" if len(group) == 2 else "")
    if len(group) == 1:
        label = f"platform mode {group[0] + 1}"
    ax.plot(k, [r["f_platform_Hz"][group[0]] for r in rows], "o-", label=label)
ax.plot(k, f1[i0] * np.sqrt(k / k[i0]), "k:", label="√k through nominal, mode 1")
ax.set(xlabel="hinge axial stiffness (1e8 N/m)", ylabel="frequency (Hz)", title="Lowest platform modes at zenith")
ax.legend()
for ax in axes:
    ax.axvline(k0 / 1e8, color="0.6", lw=0.8)
    ax.grid(alpha=0.3)
fig.suptitle(f"Hinge axial stiffness study: {os.path.basename(nominal.source)} (grey: the paper's FEA value)")
figure = os.path.join(args.out, "hinge_stiffness_study.png")
fig.savefig(figure, dpi=110)
with open(os.path.join(args.out, "hinge_stiffness_study.csv"), "w", encoding="utf-8") as f:
    f.write("axial_stiffness_N_per_m,sag_zenith_um,sag_horizon_um,correction_um,first_platform_mode_Hz\n")
    for r in rows:
        f.write(f"{r['k']:.6g},{r['sag_zenith_um']:.6g},{r['sag_horizon_um']:.6g},{r['correction_um']:.6g},{r['f1_Hz']:.6g}\n")
print("wrote", figure)
