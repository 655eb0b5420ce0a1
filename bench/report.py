#!/usr/bin/env python3
"""Turns the Google Benchmark JSON of bench_narrow and bench_broad into CSV tables, Markdown tables
with the ratios ours/peer, and gnuplot data + scripts for the PNG plots (python3 standard library
only; scripts/bench.sh runs gnuplot on the scripts).

Usage: report.py OUT_DIR     (reads OUT_DIR/narrow.json, broad.json, narrow_agreement.csv, and cores.json of
                              bench_broad --threads; writes OUT_DIR/narrow.csv, broad.csv, rays.csv,
                              cores.csv, tables.md, plots/*.gp|*.dat)
       report.py --lights DIR  (reads DIR/lights.json of `testbed bench-lights`, which runs it; writes
                              DIR/lights.md and per sweep x size lights-SWEEP-WxH.dat|.gp, and the .png
                              when gnuplot is on the PATH; prints the number of PNGs written)

Every figure is the median over the repetitions of CPU time (the process's, all threads), which
the other processes of a shared machine disturb less than wall time; with one repetition (--quick)
it is that run's value.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

NARROW_IMPLS = ["robust", "collidesWith", "batch", "batch_compact", "legacy", "fcl", "bullet",
                "contact", "penetration", "manifold", "penetration_manifold", "bullet_contact", "fcl_contact"]  # the contact rows: bench/src/contact_peers.hpp
NARROW_SETS = ["random", "separated", "overlapping", "near_parallel", "sheared"]
PAIR_TYPES = ["obb-obb", "aabb-obb", "sphere-obb", "capsule-obb", "hull-hull"]
# Column titles of the narrow-phase tables.
NARROW_TITLES = {"robust": "robust (placed once)", "collidesWith": "collidesWith (checked)", "batch": "batch (PlacedPair)", "batch_compact": "batch (BoxBatch)",
                 "legacy": "legacy", "fcl": "FCL", "bullet": "Bullet", "contact": "contact (ours)", "penetration": "penetration (ours)", "manifold": "manifold (ours)",
                 "penetration_manifold": "penetration manifold (ours)",
                 "bullet_contact": "Bullet contact", "fcl_contact": "FCL contact"}


def load(path):
    """{base benchmark name: entry} with the median aggregate when there is one."""
    with open(path) as f:
        data = json.load(f)
    runs, medians = {}, {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            raise SystemExit(f"report.py: {path}: benchmark {b['name']} failed: {b.get('error_message')}")
        base = re.sub(r"/(min_time|iterations|repeats|process_time|real_time)[^/]*", "", b.get("run_name", b["name"]))
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[base] = b
        else:
            runs.setdefault(base, []).append(b)
    out = {}
    for base, entries in runs.items():
        out[base] = dict(medians.get(base, entries[0]))
        out[base]["repetitions"] = len(entries)
    return out, data.get("context", {})


def fmt(v, digits=3):
    if v is None:
        return "–"
    if v == 0:
        return "0"
    mag = abs(v)
    if mag >= 100:
        return f"{v:.0f}"
    if mag >= 10:
        return f"{v:.1f}"
    return f"{v:.{digits - 1}f}" if mag >= 1 else f"{v:.{digits}f}"


def narrow(out_dir, md, plots):
    runs, _ = load(os.path.join(out_dir, "narrow.json"))
    agreement = {}
    path = os.path.join(out_dir, "narrow_agreement.csv")
    if os.path.exists(path):
        with open(path) as f:
            for row in csv.DictReader(f):
                agreement[(row["pair_type"], row["set"], row["peer"])] = row
    rows = []
    for key, b in runs.items():
        _, pair_type, set_name, impl = key.split("/")
        # A batch iteration is one collideBatch call over pairs_per_iteration pairs.
        per = b.get("pairs_per_iteration", 1.0) or 1.0
        rows.append({"pair_type": pair_type, "set": set_name, "impl": impl, "ns_per_test": b["cpu_time"] / per,
                     "ns_per_test_wall": b["real_time"] / per, "repetitions": b["repetitions"],
                     "collide_fraction": b.get("collide_fraction")})
    ns = {(r["pair_type"], r["set"], r["impl"]): r["ns_per_test"] for r in rows}
    for r in rows:
        robust = ns.get((r["pair_type"], r["set"], "robust"))
        r["robust_over_impl"] = robust / r["ns_per_test"] if robust else None
        random = ns.get((r["pair_type"], "random", r["impl"]))
        r["over_random_set"] = r["ns_per_test"] / random if random else None
        a = agreement.get((r["pair_type"], r["set"], r["impl"]))
        for k in ["disagree", "oracle_agrees_with_robust", "oracle_agrees_with_peer", "in_band",
                  "robust_wrong_outside_band", "peer_wrong_outside_band"]:
            r[k] = a[k] if a else ""
    rows.sort(key=lambda r: (PAIR_TYPES.index(r["pair_type"]), NARROW_SETS.index(r["set"]), NARROW_IMPLS.index(r["impl"])))
    with open(os.path.join(out_dir, "narrow.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    def ratio(t, s, num, den):
        a, b = ns.get((t, s, num)), ns.get((t, s, den))
        return a / b if a and b else None

    ratios = [("robust/FCL", "robust", "fcl"), ("robust/Bullet", "robust", "bullet"), ("batch/FCL", "batch", "fcl"), ("BoxBatch/FCL", "batch_compact", "fcl"),
              ("robust/legacy", "robust", "legacy"), ("robust/collidesWith", "robust", "collidesWith"),
              ("contact/Bullet contact", "contact", "bullet_contact"), ("penetration/Bullet contact", "penetration", "bullet_contact"),
              ("manifold/Bullet contact", "manifold", "bullet_contact"),
              ("penetration manifold/Bullet contact", "penetration_manifold", "bullet_contact"), ("contact/FCL contact", "contact", "fcl_contact")]
    md.append("## Narrow phase: ns per test (median CPU time); ratios ours/peer (< 1: ours faster)\n")
    for t in PAIR_TYPES:
        if not any(k[0] == t for k in ns):
            continue
        md.append(f"### {t}\n")
        md.append("| set | collide | " + " | ".join(NARROW_TITLES[i] for i in NARROW_IMPLS) + " | "
                  + " | ".join(r[0] for r in ratios) + " |")
        md.append("|---" * (2 + len(NARROW_IMPLS) + len(ratios)) + "|")
        for s in NARROW_SETS:
            if (t, s, "robust") not in ns:
                continue
            frac = next(r["collide_fraction"] for r in rows if r["pair_type"] == t and r["set"] == s and r["impl"] == "robust")
            md.append(f"| {s}{' (ours only)' if s == 'sheared' else ''} | {100 * frac:.0f}% | "
                      + " | ".join(fmt(ns.get((t, s, i))) for i in NARROW_IMPLS) + " | "
                      + " | ".join(fmt(ratio(t, s, a, b), 2) for _, a, b in ratios) + " |")
        md.append("")
    md.append("### Sheared against orthonormal boxes: sheared / random (the same pairs but for the shear of the box frames)\n")
    md.append("| pair type | collide random | collide sheared | robust | collidesWith | batch | batch (BoxBatch) | legacy |")
    md.append("|---|---|---|---|---|---|---|---|")
    for t in PAIR_TYPES:
        if (t, "sheared", "robust") not in ns or (t, "random", "robust") not in ns:
            continue
        fr = {s: next(r["collide_fraction"] for r in rows if r["pair_type"] == t and r["set"] == s and r["impl"] == "robust")
              for s in ("random", "sheared")}
        md.append(f"| {t} | {100 * fr['random']:.1f}% | {100 * fr['sheared']:.1f}% | "
                  + " | ".join(f"{ns[(t, 'sheared', i)] / ns[(t, 'random', i)]:.2f}" if (t, "sheared", i) in ns and (t, "random", i) in ns else "–"
                               for i in ["robust", "collidesWith", "batch", "batch_compact", "legacy"]) + " |")
    md.append("")
    md.append("### Verdict agreement with robust (untimed pass over the same sets; oracle::cgal on every disagreement)\n")
    same = [k for k, a in agreement.items() if int(a["disagree"]) == 0]
    identical = [k for k in agreement if k[2] in ("collidesWith", "batch", "batch_compact", "contact", "penetration", "manifold",
                                                  "penetration_manifold")]
    identical_differ = sum(int(agreement[k]["disagree"]) for k in identical)
    md.append(f"collidesWith, both batch rows and the contact, penetration and both manifold rows (their overlap flag) must equal robust on every pair (the run fails otherwise): they differ on "
              f"{identical_differ} pairs in all {len({(k[0], k[1]) for k in identical})} sets. Of all {len(agreement)} "
              f"(pair type, set, row) combinations, {len(same)} agree with robust on every pair; the others:\n")
    md.append("| pair type | set | peer | pairs | differ | oracle sides with robust | with peer | in band | peer wrong outside band | robust wrong outside band |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    differing = {k: a for k, a in agreement.items() if int(a["disagree"]) != 0}
    for (t, s, p), a in sorted(differing.items(), key=lambda kv: (PAIR_TYPES.index(kv[0][0]), NARROW_SETS.index(kv[0][1]), NARROW_IMPLS.index(kv[0][2]))):
        md.append(f"| {t} | {s} | {p} | {a['pairs']} | {a['disagree']} | {a['oracle_agrees_with_robust']} | "
                  f"{a['oracle_agrees_with_peer']} | {a['in_band']} | {a['peer_wrong_outside_band']} | {a['robust_wrong_outside_band']} |")
    md.append("")

    for t in PAIR_TYPES:
        if not any(k[0] == t for k in ns):
            continue
        dat = os.path.join(plots, f"narrow_{t}.dat")
        with open(dat, "w") as f:
            f.write("set " + " ".join(NARROW_IMPLS) + "\n")
            for s in NARROW_SETS:
                f.write(s + " " + " ".join(f"{ns[(t, s, i)]:.3f}" if (t, s, i) in ns else "?" for i in NARROW_IMPLS) + "\n")
        with open(os.path.join(plots, f"narrow_{t}.gp"), "w") as f:
            f.write(f"""set terminal pngcairo size 1000,480 font ',10' noenhanced
set output '{os.path.join(out_dir, f"narrow_{t}.png")}'
set title 'Narrow phase, {t}: ns per test (median CPU time, log scale; lower is better; sheared: ours only)'
set logscale y
set style data histogram
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set datafile missing '?'
set ylabel 'ns per test'
set yrange [*:*]
set grid ytics
set key outside right top
plot for [c=2:{len(NARROW_IMPLS) + 1}] '{dat}' using c:xtic(1) title columnhead
""")


BROAD_IMPLS = ["ours_frame", "ours_morton_frame", "ours_cached_frame", "ours_rebuild_frame", "ours_par_frame", "ours_par_rebuild_frame", "ours_fresh_frame",
               "ours_build", "ours_par_build", "ours_refit", "ours_place", "ours_candidates", "ours_selfpairs", "peer_place", "brute_frame",
               "bullet_frame", "embree_rebuild_frame", "embree_refit_frame"]
FRAME_IMPLS = ["ours_frame", "ours_morton_frame", "ours_cached_frame", "ours_rebuild_frame", "ours_par_frame", "ours_par_rebuild_frame", "ours_fresh_frame",
               "brute_frame", "bullet_frame", "embree_rebuild_frame", "embree_refit_frame"]


def broad(out_dir, md, plots):
    runs, _ = load(os.path.join(out_dir, "broad.json"))
    rows, ray_rows, step_rows = [], [], []
    for key, b in runs.items():
        parts = key.split("/")
        if parts[0] == "broad":
            rows.append({"motion": parts[1], "objects": int(parts[2]), "impl": parts[3], "ms_per_frame": b["cpu_time"],
                         "ms_per_frame_wall": b["real_time"], "repetitions": b["repetitions"], "pairs": b.get("pairs")})
        elif parts[0] == "step":
            step_rows.append({"statics": int(parts[1]), "movers": int(b.get("movers", 0)), "impl": parts[2],
                              "ms_per_frame": b["cpu_time"], "ms_per_frame_wall": b["real_time"],
                              "repetitions": b["repetitions"], "pairs": b.get("pairs")})
        else:
            per_ray = b["cpu_time"] / b.get("rays_per_iteration", 1)  # batched rows time many rays an iteration
            ray_rows.append({"objects": int(parts[1]), "impl": parts[2], "ns_per_ray": per_ray,
                             "rays_per_second": 1e9 / per_ray, "repetitions": b["repetitions"],
                             "hit_fraction": b.get("hit_fraction"), "disagree": b.get("disagree")})
    ms = {(r["motion"], r["objects"], r["impl"]): r["ms_per_frame"] for r in rows}
    for r in rows:
        ours = ms.get((r["motion"], r["objects"], "ours_frame"))
        r["ours_frame_over_impl"] = ours / r["ms_per_frame"] if ours and r["impl"] in FRAME_IMPLS else None
    rows.sort(key=lambda r: (r["motion"] != "replace", r["objects"], BROAD_IMPLS.index(r["impl"])))
    with open(os.path.join(out_dir, "broad.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    ns = {(r["objects"], r["impl"]): r["ns_per_ray"] for r in ray_rows}
    for r in ray_rows:
        ours = ns.get((r["objects"], "ours"))
        r["ours_over_impl"] = ours / r["ns_per_ray"] if ours else None
    ray_rows.sort(key=lambda r: (r["objects"], r["impl"] != "ours"))
    with open(os.path.join(out_dir, "rays.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(ray_rows[0].keys()))
        w.writeheader()
        w.writerows(ray_rows)

    sizes = sorted({r["objects"] for r in rows})
    titles = {"replace": "everything re-placed every frame", "small": "small motion (each object moves a little)"}
    md.append("## Broad phase: ms per frame (median CPU time), same exact filter everywhere; ratio ours/peer (< 1: ours faster)\n")
    for motion in ["replace", "small"]:
        md.append(f"### {motion}: {titles[motion]}\n")
        if motion == "replace":
            cols = [("ours: build + selfPairs", "ours_frame"), ("ours: Morton build + selfPairs", "ours_morton_frame"),
                    ("ours: build", "ours_build"), ("ours: placement", "ours_place"),
                    ("ours: selfPairs", "ours_selfpairs"), ("ours: candidate walk", "ours_candidates"), ("peers' placement", "peer_place"),
                    ("ours: parallel build + selfPairs", "ours_par_frame"), ("ours: parallel build", "ours_par_build"),
                    ("ours: new tree + selfPairs", "ours_fresh_frame"), ("brute force", "brute_frame"), ("Bullet dbvt", "bullet_frame"), ("Embree rebuild + rtcCollide", "embree_rebuild_frame")]
            ratio = [("ours/Bullet", "ours_frame", "bullet_frame"), ("ours/Embree", "ours_frame", "embree_rebuild_frame"),
                     ("Morton/Embree", "ours_morton_frame", "embree_rebuild_frame"), ("ours/brute", "ours_frame", "brute_frame")]
        else:
            cols = [("ours: refit + selfPairs", "ours_frame"), ("ours: refit + selfPairs(cache)", "ours_cached_frame"),
                    ("ours: refit", "ours_refit"), ("ours: selfPairs", "ours_selfpairs"),
                    ("ours: build + selfPairs", "ours_rebuild_frame"), ("brute force", "brute_frame"), ("Bullet dbvt", "bullet_frame"),
                    ("Embree rebuild", "embree_rebuild_frame"), ("Embree refit", "embree_refit_frame")]
            ratio = [("ours/Bullet", "ours_frame", "bullet_frame"), ("ours/Embree rebuild", "ours_frame", "embree_rebuild_frame"),
                     ("ours/Embree refit", "ours_frame", "embree_refit_frame"), ("ours/brute", "ours_frame", "brute_frame"),
                     ("cached/Bullet", "ours_cached_frame", "bullet_frame"),
                     ("cached/Embree rebuild", "ours_cached_frame", "embree_rebuild_frame"),
                     ("cached/Embree refit", "ours_cached_frame", "embree_refit_frame")]
        md.append("| objects | pairs | " + " | ".join(c for c, _ in cols) + " | " + " | ".join(c for c, _, _ in ratio) + " |")
        md.append("|---" * (2 + len(cols) + len(ratio)) + "|")
        for n in sizes:
            pairs = next((r["pairs"] for r in rows if r["motion"] == motion and r["objects"] == n and r["impl"] == "ours_frame"), None)
            def quotient(a, b):
                return ms[(motion, n, a)] / ms[(motion, n, b)] if (motion, n, a) in ms and (motion, n, b) in ms else None
            md.append(f"| {n} | {fmt(pairs)} | " + " | ".join(fmt(ms.get((motion, n, k))) for _, k in cols) + " | "
                      + " | ".join(fmt(quotient(a, b), 2) for _, a, b in ratio) + " |")
        md.append("")
        dat = os.path.join(plots, f"broad_{motion}.dat")
        impls = [k for _, k in cols if k in FRAME_IMPLS]
        labels = {k: c for c, k in cols}
        with open(dat, "w") as f:
            f.write("objects " + " ".join(f'"{labels[k]}"' for k in impls) + "\n")
            for n in sizes:
                f.write(f"{n} " + " ".join(f"{ms[(motion, n, k)]:.6f}" if (motion, n, k) in ms else "?" for k in impls) + "\n")
        with open(os.path.join(plots, f"broad_{motion}.gp"), "w") as f:
            f.write(f"""set terminal pngcairo size 800,500 font ',10' noenhanced
set output '{os.path.join(out_dir, f"broad_{motion}.png")}'
set title 'Broad phase, {titles[motion]}: ms per frame (median CPU time)'
set logscale xy
set xrange [{sizes[0] / 1.5}:{sizes[-1] * 1.5}]
set datafile missing '?'
set xlabel 'objects'
set ylabel 'ms per frame'
set grid
set key top left
plot for [c=2:{len(impls) + 1}] '{dat}' using 1:c with linespoints lw 2 title columnhead
""")
    if step_rows:
        step(out_dir, md, step_rows)
    md.append("## Rays: ns per ray and rays per second (median CPU time); ratio ours/Embree (< 1: ours faster)\n")
    md.append("| objects | rays | hit fraction | ours ns/ray | ours batched ns/ray | Embree ns/ray | ours Mrays/s | Embree Mrays/s | ours/Embree | batched/Embree | answers differ |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|")
    ray_sizes = sorted({r["objects"] for r in ray_rows})
    ratio = lambda a, b: a / b if a and b else None
    for n in ray_sizes:
        for kind, tail in (("random", ""), ("camera", "_camera")):
            o, e, bt = ns.get((n, "ours" + tail)), ns.get((n, "embree" + tail)), ns.get((n, "ours_batch" + tail))
            if o is None or e is None:
                continue
            row = next(r for r in ray_rows if r["objects"] == n and r["impl"] == "ours" + tail)
            md.append(f"| {n} | {kind} | {row['hit_fraction']:.2f} | {fmt(o)} | {fmt(bt)} | {fmt(e)} | {fmt(1e3 / o)} | {fmt(1e3 / e)} "
                      f"| {fmt(o / e, 2)} | {fmt(ratio(bt, e), 2)} | {fmt(row['disagree'])} |")
    md.append("")
    dat = os.path.join(plots, "rays.dat")
    with open(dat, "w") as f:
        f.write("objects ours embree\n")
        for n in ray_sizes:
            f.write(f"{n} {1e3 / ns[(n, 'ours')]:.4f} {1e3 / ns[(n, 'embree')]:.4f}\n")
    with open(os.path.join(plots, "rays.gp"), "w") as f:
        f.write(f"""set terminal pngcairo size 800,500 font ',10' noenhanced
set output '{os.path.join(out_dir, "rays.png")}'
set title 'Closest hit: million rays per second (median CPU time; higher is better)'
set logscale x
set xrange [{ray_sizes[0] / 1.5}:{ray_sizes[-1] * 1.5}]
set xlabel 'objects'
set ylabel 'Mrays/s'
set yrange [0:*]
set grid
set key top right
plot for [c=2:3] '{dat}' using 1:c with linespoints lw 2 title columnhead
""")


def step(out_dir, md, rows):
    """The collision step rows of bench_broad (step/<statics>/<impl>): step.csv and one table."""
    rows.sort(key=lambda r: (r["statics"], r["impl"] != "ours"))
    with open(os.path.join(out_dir, "step.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    ms = {(r["statics"], r["impl"]): r for r in rows}
    md.append("## Collision step: ms per frame (median CPU time), World::step() against btCollisionWorld, same exact filter\n")
    md.append("| statics | movers | pairs | ours | Bullet | ours/Bullet |")
    md.append("|---|---|---|---|---|---|")
    for n in sorted({r["statics"] for r in rows}):
        o, b = ms.get((n, "ours")), ms.get((n, "bullet"))
        q = o["ms_per_frame"] / b["ms_per_frame"] if o and b else None
        md.append(f"| {n} | {(o or b)['movers']} | {fmt((o or b)['pairs'])} | {fmt(o and o['ms_per_frame'])} | "
                  f"{fmt(b and b['ms_per_frame'])} | {fmt(q, 2)} |")
    md.append("")


# ---- the lighting benchmark (testbed bench-lights, bench/lights/) ----

def g(v, digits=6):
    """printf's %.<digits>g, as bench/lights/rows.cpp writes CSV numbers."""
    return "%.*g" % (digits, v)


def lights_kernel_row(rows, row):
    for k in rows:
        if k["mode"] == "kernel" and k["sweep"] == row["sweep"] and k["size"] == row["size"] and k["lights"] == row["lights"]:
            return k
    return None


def first_seen(values):
    out = []
    for v in values:
        if v not in out:
            out.append(v)
    return out


def lights_markdown(path, rows, modes, sweeps, sizes):
    """lights.md: per sweep x size, the shading ms of every mode against the light count (with the
    measured coverage and each mode's ratio to the kernel and, where the floor is known, to it),
    then ns per light-pixel."""
    out = []
    for sweep in sweeps:
        for size in sizes:
            at = [r for r in rows if r["sweep"] == sweep and r["size"] == size]
            if not at:
                continue
            counts = sorted(first_seen(r["lights"] for r in at))
            out.append(f"#### {sweep}, {size}, {at[-1]['device']}\n")
            for nanoseconds in (False, True):
                out.append("\nns per light-pixel: per light reaching a pixel (lighting ms / (covered pixels × "
                           "lights/px)) / per pixel × light (lighting ms / (W × H × lights), = ms per light per megapixel):"
                           if nanoseconds else
                           "\nLighting ms (frame minus G-buffer pass; median), in parentheses ÷ kernel at the same point, "
                           "in brackets ÷ the floor (bench/README.md, \"The floor\"), where known:")
                out.append("\n\n| lights | radius (m) | lights/px |" + "".join(f" {m} |" for m in modes))
                out.append("\n| ---: | ---: | ---: |" + " ---: |" * len(modes) + "\n")
                for n in counts:
                    any_row, cells = None, ""
                    for mode in modes:
                        r = next((x for x in at if x["mode"] == mode and x["lights"] == n), None)
                        if r is None:
                            cells += " |"
                            continue
                        any_row, k = r, lights_kernel_row(rows, r)
                        if nanoseconds:
                            per_light = g(r["ns_per_light_pixel"], 3) if r["avg_lights_per_pixel"] > 0 else "–"
                            cells += f" {per_light} / {g(r['ns_per_pixel_light'], 3)}"
                        else:
                            cells += " " + g(r["shading_ms"], 4)
                            if k is not None and k is not r and k["shading_ms"] > 0:
                                cells += " (" + g(r["shading_ms"] / k["shading_ms"], 3) + ")"
                            if r.get("vs_floor") is not None:
                                cells += " [" + g(r["vs_floor"], 3) + "]"
                        cells += " |"
                    out.append(f"| {n} | {g(any_row['radius'], 3)} | {g(any_row['avg_lights_per_pixel'], 3)} |{cells}\n")
            out.append("\n")
    with open(path, "w") as f:
        f.write("".join(out))


def lights_plots(out_dir, rows, modes, sweeps, sizes):
    """One gnuplot data file and script per sweep x size; runs gnuplot when it is on the PATH.
    Returns the number of PNGs written."""
    have_gnuplot = shutil.which("gnuplot") is not None
    pngs = 0
    for sweep in sweeps:
        for size in sizes:
            stem = f"lights-{sweep}-{size}"
            data, plot, device = [], "", ""
            for block, mode in enumerate(modes):
                data.append(f"# {mode}\n")
                for r in rows:
                    if r["mode"] == mode and r["sweep"] == sweep and r["size"] == size:
                        data.append(f"{r['lights']} {g(r['shading_ms'])} {g(r['avg_lights_per_pixel'])}\n")
                        device = r["device"]
                data.append("\n\n")
                plot += ("plot " if not plot else ", \\\n     ") + \
                    f"'{stem}.dat' index {block} using 1:2 with linespoints title '{mode}'"
            with open(os.path.join(out_dir, stem + ".dat"), "w") as f:
                f.write("".join(data))
            with open(os.path.join(out_dir, stem + ".gp"), "w") as f:
                f.write(f"set terminal pngcairo size 900,600 noenhanced\nset output '{stem}.png'\n"
                        f"set title 'lighting cost, {sweep}, {size}, {device}'\n"
                        "set logscale xy\nset xlabel 'lights'\nset ylabel 'lighting ms (frame minus G-buffer pass), median'\n"
                        "set key top left\nset grid\n" + plot + "\n")
            if have_gnuplot:
                if subprocess.run(["gnuplot", stem + ".gp"], cwd=out_dir, stdout=sys.stderr).returncode != 0:
                    raise SystemExit(f"bench-lights: gnuplot failed on {os.path.join(out_dir, stem + '.gp')}")
                pngs += 1
    if not have_gnuplot:
        print("bench-lights: gnuplot not found: wrote the .gp scripts, no PNGs", file=sys.stderr)
    return pngs


def lights(out_dir):
    """The tables and plots of DIR/lights.json (every row, in its order)."""
    with open(os.path.join(out_dir, "lights.json")) as f:
        rows = json.load(f)["rows"]
    for r in rows:
        r["size"] = f"{r['width']}x{r['height']}"
    modes = first_seen(r["mode"] for r in rows)
    sweeps = first_seen(r["sweep"] for r in rows)
    sizes = first_seen(r["size"] for r in rows)
    pngs = lights_plots(out_dir, rows, modes, sweeps, sizes)
    lights_markdown(os.path.join(out_dir, "lights.md"), rows, modes, sweeps, sizes)
    print(pngs)
    return 0


def cores(out_dir, md):
    """The many-cores rows (bench_broad --threads): wall-clock ms per frame (median real time: the
    process CPU time sums every thread's), by thread count."""
    runs, context = load(os.path.join(out_dir, "cores.json"))
    ms, threads, rows = {}, set(), []
    for key, b in runs.items():
        parts = key.split("/")
        if parts[0] != "cores":
            continue
        motion, n, impl, t = parts[1], int(parts[2]), parts[3], int(parts[4])
        ms[(motion, n, impl, t)] = b["real_time"]
        threads.add(t)
        rows.append({"motion": motion, "objects": n, "impl": impl, "threads": t, "ms_per_frame_wall": b["real_time"],
                     "ms_per_frame_cpu": b["cpu_time"], "repetitions": b["repetitions"], "pairs": b.get("pairs")})
    if not rows:
        return
    rows.sort(key=lambda r: (r["motion"] != "replace", r["objects"], r["impl"], r["threads"]))
    with open(os.path.join(out_dir, "cores.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    ts = sorted(threads)
    md.append(f"## Many cores: wall ms per frame (median real time) by thread count ({context.get('num_cpus', '?')} CPUs)\n")
    md.append("| motion | objects | implementation | " + " | ".join(f"{t} threads" for t in ts) + " |")
    md.append("|---|---|---|" + "---|" * len(ts))
    keys = sorted({(r["motion"], r["objects"], r["impl"]) for r in rows}, key=lambda k: (k[0] != "replace", k[1], k[2]))
    for motion, n, impl in keys:
        md.append(f"| {motion} | {n} | {impl} | " + " | ".join(fmt(ms.get((motion, n, impl, t))) for t in ts) + " |")
    for n in sorted({k[1] for k in keys if k[0] == "replace"}):
        for impl in ("ours_par_frame", "ours_morton_frame"):
            md.append(f"| replace | {n} | {impl}/embree_frame | " + " | ".join(
                fmt(ms[("replace", n, impl, t)] / ms[("replace", n, "embree_frame", t)], 2)
                if ("replace", n, impl, t) in ms and ("replace", n, "embree_frame", t) in ms else "–"
                for t in ts) + " |")
    for n in sorted({k[1] for k in keys if k[0] == "small"}):
        for impl in ("ours_frame", "ours_cached_frame"):
            for peer in ("bullet_frame", "embree_refit_frame"):
                md.append(f"| small | {n} | {impl}/{peer} | " + " | ".join(
                    fmt(ms[("small", n, impl, t)] / ms[("small", n, peer, peer_threads(peer, t))], 2)
                    if ("small", n, impl, t) in ms and ("small", n, peer, peer_threads(peer, t)) in ms else "–"
                    for t in ts) + " |")
    md.append("")


def peer_threads(peer, t):
    """The thread count of the peer row a ratio at t threads divides by: Bullet runs on one thread only."""
    return 1 if peer == "bullet_frame" else t


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--lights":
        return lights(sys.argv[2])
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) == 2 else 2
    out_dir = os.path.abspath(sys.argv[1])
    plots = os.path.join(out_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    md = []
    if os.path.exists(os.path.join(out_dir, "narrow.json")):
        narrow(out_dir, md, plots)
    if os.path.exists(os.path.join(out_dir, "broad.json")):
        broad(out_dir, md, plots)
    if os.path.exists(os.path.join(out_dir, "cores.json")):
        cores(out_dir, md)
    with open(os.path.join(out_dir, "tables.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
