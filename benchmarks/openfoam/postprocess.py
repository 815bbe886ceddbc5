"""Reduces a twoPhaseEulerFoam fluidisedBed run to the statistics the ktgf bubbling-bed scene writes,
with ktgf's definitions (bedstats.py = harness/src/run/bubbling_common.cpp): pressure drop (inlet minus
outlet patch, resampled every SAMPLE_DT) mean, std, uncertainty and dominant frequency; bed height per
frame at alpha_s = 0.1 (ktgf's) and below which 95 % of the solids lie; the time-mean profile, the
per-cell RMS of alpha_s and the solids-weighted Theta in the bed (cells below the mean-profile bed
height); the cost (wall and CPU s, steps, cells, cell-steps/s). Also writes OUT's directory
openfoam_series.csv (t, pressure_drop) and openfoam_frames.csv (t, bed_height, bed_height_solids_fraction).
usage: postprocess.py CASE END_TIME OUT.json"""
import glob
import json
import math
import os
import re
import sys

import bedstats as bs

NX, NY, H, W = 30, 200, 1.0, 0.15
STARTUP = float(os.environ.get("KTGF_OF_STARTUP", "0.5"))  # s discarded as start-up (bed expansion transient)
SAMPLE_DT = 1e-3  # s, ktgf's tfm_bubbling_bed sample_dt
DX, DY = W / NX, H / NY

case, end_time, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]


def read_internal(path):
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", txt)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+([0-9eE.+-]+)", txt)
        return [float(m2.group(1))] * (NX * NY)
    n = int(m.group(1))
    body = txt[m.end():]
    vals = body.split(")", 1)[0].split()
    assert len(vals) == n, (path, n, len(vals))
    return [float(v) for v in vals]


def rows_of(alpha):
    return [sum(alpha[j * NX:(j + 1) * NX]) / NX for j in range(NY)]


def read_internal_vy(path):
    """The y components of a nonuniform List<vector> internal field (uniform: its y component)."""
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", txt)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", txt)
        return [float(m2.group(1).split()[1])] * (NX * NY)
    n = int(m.group(1))
    vals = re.findall(r"\(([^()]*)\)", txt[m.end():].split("\n)", 1)[0])
    assert len(vals) == n, (path, n, len(vals))
    return [float(v.split()[1]) for v in vals]


times = sorted((float(os.path.basename(d)), d) for d in glob.glob(os.path.join(case, "[0-9]*"))
               if re.fullmatch(r"[0-9.eE+-]+", os.path.basename(d)) and float(os.path.basename(d)) > 0)
frames = [(t, read_internal(os.path.join(d, "alpha.particles")), read_internal(os.path.join(d, "Theta.particles")),
           read_internal_vy(os.path.join(d, "U.particles")))
          for t, d in times if t >= STARTUP - 1e-9]
nc = NX * NY
am, aq, swt, sw, swv = [0.0] * nc, [0.0] * nc, [0.0] * nc, [0.0] * nc, [0.0] * nc
h_level, h_frac = [], []
for _, a, th, vy in frames:
    r = rows_of(a)
    h_level.append(bs.bed_height_level(r, DY))
    h_frac.append(bs.bed_height_solids_fraction(r, DY))
    for k in range(nc):
        am[k] += a[k]
        aq[k] += a[k] * a[k]
        swt[k] += a[k] * th[k]
        sw[k] += a[k]
        swv[k] += a[k] * vy[k]
nf = max(len(frames), 1)
mean = [x / nf for x in am]
rms = [math.sqrt(max(q / nf - m * m, 0.0)) for q, m in zip(aq, mean)]
mean_rows = rows_of(mean)
h_mean = bs.bed_height_level(mean_rows, DY)
bed = [k for k in range(nc) if (k // NX + 0.5) * DY < h_mean]
# time-mean alpha_s per column over the bed rows (cell centre below h_mean), as ktgf's lateral_profile_bed
bed_rows = max(sum(1 for j in range(NY) if (j + 0.5) * DY < h_mean), 1)
# and the solids-weighted vertical solids velocity sum(alpha v) / sum(alpha) (ktgf's v_s_solids_weighted)
lateral_bed = [{"x": (i + 0.5) * DX, "alpha_s_mean": sum(mean[i + NX * j] for j in range(bed_rows)) / bed_rows,
                "v_s_solids_weighted": (sum(swv[i + NX * j] for j in range(bed_rows)) / w)
                if (w := sum(sw[i + NX * j] for j in range(bed_rows))) > 0 else 0.0}
               for i in range(NX)]
profile = [{"y": (j + 0.5) * DY, "alpha_s_mean": mean_rows[j],
            "alpha_s_rms": sum(rms[j * NX:(j + 1) * NX]) / NX,
            "theta_mean": (sum(swt[j * NX:(j + 1) * NX]) / s) if (s := sum(sw[j * NX:(j + 1) * NX])) > 0 else 0.0}
           for j in range(NY)]


def read_series(name):
    files = glob.glob(os.path.join(case, "postProcessing", name, "*", "surfaceFieldValue.dat"))
    t, v = [], []
    for line in open(files[0]):
        if line.startswith("#") or not line.strip():
            continue
        a, b = line.split()[:2]
        t.append(float(a))
        v.append(float(b))
    return t, v


ti, pin = read_series("pInlet")
_, pout = read_series("pOutlet")
# resample every SAMPLE_DT after the start-up: the last solver step at or before each sample time
dp_t, dp_v, i = [], [], 0
ts = STARTUP
while ts <= ti[-1] + 1e-12:
    while i + 1 < len(ti) and ti[i + 1] <= ts + 1e-12:
        i += 1
    if ti[i] <= ts + 1e-12:
        dp_t.append(ts)
        dp_v.append(pin[i] - pout[i])
    ts += SAMPLE_DT
wall, user, sys_t = (float(x) for x in open(os.path.join(case, "time.txt")).read().split())
steps = sum(1 for line in open(os.path.join(case, "log.solver")) if line.startswith("Time = "))
rho_s, rho_g, g, alpha0, h0 = 2500.0, 1.16, 9.81, 0.55, 0.5  # the tutorial: g 9.81, air at 300 K, 1e5 Pa
# the inlet and outlet patches bound the whole column: buoyant solids plus the gas column
weight = (rho_s - rho_g) * g * alpha0 * h0 + rho_g * g * H
dp = bs.series_summary(dp_v, SAMPLE_DT)
frame_dt = (frames[-1][0] - frames[0][0]) / (len(frames) - 1) if len(frames) > 1 else 0.0
hl = bs.series_summary(h_level, 0)
hf = bs.series_summary(h_frac, 0)
summary = {
    "schema": "ktgf.openfoam_peer/2",
    "solver": "OpenFOAM v1912 twoPhaseEulerFoam (Debian openfoam 1912.200626)",
    "case": "RAS/fluidisedBed tutorial, laminar gas, isothermal 300 K",
    "end_time_s": end_time,
    "startup_s": STARTUP,
    "cells": NX * NY,
    "steps": steps,
    "wall_s": wall,
    "cpu_s": user + sys_t,
    "cell_steps_per_s": NX * NY * steps / (user + sys_t),
    "sample_dt_s": SAMPLE_DT,
    "frame_dt_s": frame_dt,
    "frames": len(frames),
    "pressure_drop": dp,
    "weight_per_area": weight,
    "dp_over_weight": dp["mean"] / weight,
    "bed_height": dict(hl, level_alpha_s=bs.LEVEL_ALPHA),
    "bed_height_solids_fraction": dict(hf, fraction_of_solids=bs.SOLIDS_FRACTION),
    "bed_height_of_mean_profile": h_mean,
    "alpha_s_rms_in_bed": sum(rms[k] for k in bed) / max(len(bed), 1),
    "theta_mean_in_bed": sum(swt[k] for k in bed) / s if (s := sum(sw[k] for k in bed)) > 0 else 0.0,
    "profile_vs_height": profile,
    "lateral_profile_bed": lateral_bed,
    "definitions": "ktgf's (harness/src/run/bubbling_common.cpp), via benchmarks/openfoam/bedstats.py; "
                   "dp between the inlet and outlet patches (ktgf: between the bottom and top cell rows)",
}
def clean(x):
    """NaN (no samples) becomes null: the file stays valid JSON."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x


tmp = out + ".tmp"
with open(tmp, "w") as f:
    json.dump(clean(summary), f, indent=1, allow_nan=False)
os.replace(tmp, out)
odir = os.path.dirname(os.path.abspath(out))
for name, header, rows in (("openfoam_series.csv", "t,pressure_drop", zip(dp_t, dp_v)),
                           ("openfoam_frames.csv", "t,bed_height,bed_height_solids_fraction",
                            zip([f[0] for f in frames], h_level, h_frac))):
    path = os.path.join(odir, name)
    with open(path + ".tmp", "w") as f:
        f.write(header + "\n")
        for r in rows:
            f.write(",".join(f"{x:.10g}" for x in r) + "\n")
    os.replace(path + ".tmp", path)
