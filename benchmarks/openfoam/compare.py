#!/usr/bin/env python3
"""Side-by-side statistics of a ktgf tfm_bubbling_bed run and the OpenFOAM peer run, both reduced
with the same definitions (bedstats.py): for each series statistic the value of each code, its
scatter (batch-means uncertainty of a mean; for a std the spread over WINDOWS sub-windows taken as
independent runs; for a frequency the periodogram resolution), the difference and whether it lies
within 2 combined scatters. Field statistics (profile, alpha_s RMS, theta) have no scatter estimate
here and are listed with their difference only.
usage: compare.py KTGF_RUN_DIR OPENFOAM_OUT_DIR [OUT.json]
  KTGF_RUN_DIR: `ktgf run harness/scenes/tfm_bubbling_bed.json --out DIR` (summary.json, series.csv)
  OPENFOAM_OUT_DIR: bench_openfoam.sh's OUT (openfoam_summary.json, openfoam_series.csv, openfoam_frames.csv)"""
import csv
import json
import math
import os
import sys

import bedstats as bs


def read_csv(path, t0):
    cols = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if float(row["t"]) < t0 - 1e-9:
                continue
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return cols


def reduce(dp, dt, h_level, h_frac):
    m = {}
    s = bs.series_summary(dp, dt)
    m["dp mean [Pa]"] = (s["mean"], s["uncertainty_of_mean"])
    m["dp std [Pa]"] = (s["std"], s["std_scatter"])
    m["dp frequency [Hz]"] = (s["dominant_frequency_hz"], s["frequency_resolution_hz"])
    for name, xs in (("bed height, alpha_s 0.1 [m]", h_level), ("bed height, 95 % of solids [m]", h_frac)):
        hs = bs.series_summary(xs, 0)
        m[name + " mean"] = (hs["mean"], hs["uncertainty_of_mean"])
        m[name + " std"] = (hs["std"], hs["std_scatter"])
    return m


def main():
    kdir, odir = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else None
    ks = json.load(open(os.path.join(kdir, "summary.json")))["results"]
    os_ = json.load(open(os.path.join(odir, "openfoam_summary.json")))
    kser = read_csv(os.path.join(kdir, "series.csv"), ks["t_start_stats_s"])
    oser = read_csv(os.path.join(odir, "openfoam_series.csv"), os_["startup_s"])
    ofr = read_csv(os.path.join(odir, "openfoam_frames.csv"), os_["startup_s"])
    k = reduce(kser["pressure_drop"], ks["sample_dt_s"], kser["bed_height"], kser["bed_height_solids_fraction"])
    o = reduce(oser["pressure_drop"], os_["sample_dt_s"], ofr["bed_height"], ofr["bed_height_solids_fraction"])
    k["dp / weight"] = (ks["dp_over_weight"], ks["pressure_drop"]["uncertainty_of_mean"] / ks["weight_per_area"]["mean"])
    o["dp / weight"] = (os_["dp_over_weight"], os_["pressure_drop"]["uncertainty_of_mean"] / os_["weight_per_area"])
    rows = []
    for name in k:
        (vk, sk), (vo, so) = k[name], o[name]
        comb = math.hypot(sk, so)
        rows.append({"metric": name, "ktgf": vk, "ktgf_scatter": sk, "openfoam": vo, "openfoam_scatter": so,
                     "relative_difference": (vk - vo) / vo if vo else float("nan"),
                     "within_2_scatters": abs(vk - vo) <= 2 * comb})
    fields = []
    for name in ("bed_height_of_mean_profile", "alpha_s_rms_in_bed", "theta_mean_in_bed"):
        vk, vo = ks[name], os_[name]
        fields.append({"metric": name, "ktgf": vk, "openfoam": vo, "relative_difference": (vk - vo) / vo if vo else None})
    # the time-mean profile every 10th row (0.05 m on the 30 x 200 grid) up to the top of the bed
    kp, op = ks["profile_vs_height"], os_["profile_vs_height"]
    if len(kp) == len(op):
        for j in range(0, len(op), 10):
            a_k, a_o = kp[j]["alpha_s_mean"], op[j]["alpha_s_mean"]
            if a_o < 0.05 and a_k < 0.05:
                break
            fields.append({"metric": f"alpha_s mean at y = {op[j]['y']:.4f} m", "ktgf": a_k, "openfoam": a_o,
                           "relative_difference": (a_k - a_o) / a_o if a_o else None})
    # the time-mean bed alpha_s across the width (columns i and nx-1-i averaged), every other column:
    # where the bubbles rise (a dilute column) and how dense the wall layers are
    kl, ol = ks.get("lateral_profile_bed", []), os_.get("lateral_profile_bed", [])
    if kl and len(kl) == len(ol):
        n = len(ol)
        for i in range(0, (n + 1) // 2, 2):
            a_k = 0.5 * (kl[i]["alpha_s_mean"] + kl[n - 1 - i]["alpha_s_mean"])
            a_o = 0.5 * (ol[i]["alpha_s_mean"] + ol[n - 1 - i]["alpha_s_mean"])
            fields.append({"metric": f"bed alpha_s at x = {ol[i]['x']:.4f} m (mirrored)", "ktgf": a_k, "openfoam": a_o,
                           "relative_difference": (a_k - a_o) / a_o if a_o else None})
        if all("v_s_solids_weighted" in p for p in kl + ol):
            for i in range(0, (n + 1) // 2, 2):
                v_k = 0.5 * (kl[i]["v_s_solids_weighted"] + kl[n - 1 - i]["v_s_solids_weighted"])
                v_o = 0.5 * (ol[i]["v_s_solids_weighted"] + ol[n - 1 - i]["v_s_solids_weighted"])
                fields.append({"metric": f"bed v_s [m/s] at x = {ol[i]['x']:.4f} m (mirrored)", "ktgf": v_k,
                               "openfoam": v_o, "relative_difference": None})
    print(f"{'metric':36s} {'ktgf':>22s} {'OpenFOAM':>22s} {'diff':>8s}  within 2 scatters")
    for r in rows:
        print(f"{r['metric']:36s} {r['ktgf']:11.5g} ± {r['ktgf_scatter']:<8.2g} {r['openfoam']:11.5g} ± "
              f"{r['openfoam_scatter']:<8.2g} {100 * r['relative_difference']:+7.1f}%  {'yes' if r['within_2_scatters'] else 'NO'}")
    for r in fields:
        d = r["relative_difference"]
        print(f"{r['metric']:36s} {r['ktgf']:22.5g} {r['openfoam']:22.5g} {'' if d is None else f'{100 * d:+7.1f}%'}")
    if out:
        res = {"schema": "ktgf.openfoam_comparison/1", "ktgf_run": os.path.abspath(kdir),
               "openfoam_run": os.path.abspath(odir), "series_statistics": rows, "field_statistics": fields,
               "ktgf_cell_steps_per_cpu_s": ks.get("cell_steps_per_cpu_s"),
               "openfoam_cell_steps_per_cpu_s": os_["cell_steps_per_s"]}
        with open(out + ".tmp", "w") as f:
            json.dump(res, f, indent=1)
        os.replace(out + ".tmp", out)


if __name__ == "__main__":
    main()
