#!/usr/bin/env python3
"""Secular wheel load of a run, read from its trajectory.csv and report.json (plain python3).

Usage: scripts/secular-load.py RUN_DIR [RUN_DIR ...]
(RUN_DIR is the --out directory of `tumbledock run STUDY`; the study embedded in report.json gives
I_D, I_C is the paper's 2.2·I3 unless the study says otherwise.)

For each run, at every trajectory sample:
  H_I = R_CIᵀ·(I_C·w_CI_C + h_w_C)   chaser body + wheel angular momentum in I [N·m·s]
  n   = R_DIᵀ·I_D·w_DI_D / |…|       direction of the debris' (constant) angular momentum
and R(q) = (q4² − |q_v|²)·I3 + 2·q_v·q_vᵀ − 2·q4·[q_v×] (MODEL.md, scalar last). Printed:
  - the load rate along n: least-squares slope of H_I·n over the tracked part of the approach
    (from t_track, default 100 s, to the capture time) [mN·m·s/s], and the transverse |H_I⊥n|
    at capture;
  - H_I at capture, the tracking momentum I_C·w at capture (chaser rotating with the debris,
    expressed in I) and |h_w| = |H_I − I_C·w_CI_I| at capture, with the cosine between the
    accumulated H_I and the tracking momentum (negative: they add; positive: they oppose);
  - the peak of |h_w| until capture and over the whole file.
"""
import csv
import json
import math
import sys


def rot(q):  # R(q) of MODEL.md: maps the reference frame's components to the body's
    x, y, z, w = q
    s = w * w - (x * x + y * y + z * z)
    v = (x, y, z)
    sk = ((0, -z, y), (z, 0, -x), (-y, x, 0))
    return [[s * (i == j) + 2 * v[i] * v[j] - 2 * w * sk[i][j] for j in range(3)] for i in range(3)]


def mul_t(R, a):  # Rᵀ·a
    return [sum(R[i][j] * a[i] for i in range(3)) for j in range(3)]


def mul(R, a):
    return [sum(R[i][j] * a[j] for j in range(3)) for i in range(3)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def diag(v):
    return [[v[i] if i == j else 0.0 for j in range(3)] for i in range(3)]


def inertia_of(study, key_full, key_ratio, key_axial, default):
    body = study.get(key_full[0], {})
    if "inertia_kg_m2" in body:
        v = body["inertia_kg_m2"]
        return v if isinstance(v[0], list) else diag(v)
    if key_ratio in body:
        k, izz = body[key_ratio], body.get(key_axial, 1.1)
        return diag([k * izz, k * izz, izz])
    return default


def analyse(run_dir, t_track):
    report = json.load(open(f"{run_dir}/report.json"))
    study, result = report["study"], report["result"]
    I_D = inertia_of(study, ["debris"], "inertia_ratio", "axial_inertia_kg_m2", diag([1.1] * 3))
    I_C = inertia_of(study, ["chaser"], "", "", diag([2.2] * 3))
    t_cap = result.get("capture_time_s") or result["end_time_s"]
    rows = list(csv.DictReader(open(f"{run_dir}/trajectory.csv")))
    g = lambda r, p: [float(r[p + s]) for s in ("x", "y", "z")]
    q = lambda r, p: [float(r[f"{p}_{i}"]) for i in (1, 2, 3, 4)]
    ts, hn, hw, out = [], [], [], {}
    n = None
    for r in rows:
        t = float(r["t"])
        R_CI, R_DI = rot(q(r, "q_CI")), rot(q(r, "q_DI"))
        w_CI_C, h_w_C, w_DI_D = g(r, "w_CI_C_"), g(r, "h_w_C_"), g(r, "w_DI_D_")
        H_I = mul_t(R_CI, [a + b for a, b in zip(mul(I_C, w_CI_C), h_w_C)])
        if n is None:
            L = mul_t(R_DI, mul(I_D, w_DI_D))
            n = [a / norm(L) for a in L]
        ts.append(t)
        hn.append(dot(H_I, n))
        hw.append((t, norm(h_w_C)))
        if t <= t_cap + 1e-9:
            track = mul_t(R_CI, mul(I_C, w_CI_C))  # I_C·w of the chaser, in I
            out = {"t": t, "H_I": H_I, "track": track, "h_w": norm(h_w_C),
                   "H_perp": norm([a - dot(H_I, n) * b for a, b in zip(H_I, n)])}
    sel = [(t, h) for t, h in zip(ts, hn) if t_track <= t <= t_cap]
    mt = sum(t for t, _ in sel) / len(sel)
    mh = sum(h for _, h in sel) / len(sel)
    slope = sum((t - mt) * (h - mh) for t, h in sel) / sum((t - mt) ** 2 for t, _ in sel)
    H, T = out["H_I"], out["track"]
    cos = dot(H, T) / (norm(H) * norm(T)) if norm(H) > 0 else float("nan")
    print(f"{run_dir}: capture {t_cap:.1f} s")
    print(f"  load rate along n over [{t_track:g}, {t_cap:.1f}] s: {1e3 * slope:.2f} mN·m·s/s;"
          f" H·n at capture {dot(H, n):+.3f}, |H⊥n| {out['H_perp']:.3f} N·m·s")
    print(f"  at capture: |H_I| {norm(H):.3f}, |I_C·w| {norm(T):.3f}, cos(H, I_C·w) {cos:+.3f},"
          f" |h_w| = |H − I_C·w| {out['h_w']:.3f} N·m·s")
    print(f"  peak |h_w|: until capture {max(h for t, h in hw if t <= t_cap + 1e-9):.4f},"
          f" whole file {max(h for _, h in hw):.4f} N·m·s (report: {result['peak_wheel_momentum']:.4f})")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--t-track=")]
    t_track = next((float(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--t-track=")), 100.0)
    for d in args:
        analyse(d, t_track)
