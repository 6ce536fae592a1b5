#!/usr/bin/env python3
"""The design check over real models: every model of a folder of part folders
(the IKEA-Manuals-at-Work layout, CATEGORY/MODEL/NN.obj) reformed to wood and
to metal through the whole pipeline (`mesh2fab reform`), for each fitting
(design, the default, and paper), with the figures of the design check
(report.json, section "checks") as a table, then their distribution and the
goals:

  hd95 <= 0.05 in at least 90% of runs; the box within 10% on every axis in at
  least 90%; nothing below the floor by more than 1% of the height, and the
  result standing on every foot the input stood on (within 1% of the height); no
  floating part (beyond the input's own); every part closed; every section
  within stock; no touching pair overlapping by more than 0.5% of the smaller
  part; every contact joined or explained (none left unformed or untyped; a
  pair tagged none counts where other joints hold its parts together); and
  the workshop plan (workshop/ of the package): every part cut from stock
  placed on a sheet or a length or flagged over-size, every part given stock,
  the stability figures for every model. The over-size parts, the models
  that tip, the material used, and how many runs have an assembly order
  (the others name the joint that holds) are printed.

    Scripts/quality_report.py [DATA] [--fit design paper] [--models chair/stefan ...]
        [--jobs 2] [--gate] [--json out.json] [--keep DIR]

--gate exits 1 when a goal of the first fitting is missed (the CTest gate runs
it on a subset with --models); otherwise the exit status is 1 only when a run
failed.
"""
import argparse
import concurrent.futures
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("data", nargs="?", default=os.path.join(here, "..", "shared", "data", "ikea-manuals-at-work"))
parser.add_argument("--mesh2fab", default=os.path.join(here, "build", "bin", "mesh2fab"))
parser.add_argument("--fit", nargs="+", default=["design", "paper"], choices=["design", "paper"])
parser.add_argument("--to", nargs="+", default=["wood", "metal"], choices=["wood", "metal"])
parser.add_argument("--models", nargs="*", help="CATEGORY/MODEL folders (case-insensitive); default: all")
parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
parser.add_argument("--timeout", type=float, default=600.0)
parser.add_argument("--gate", action="store_true", help="exit 1 when the first fitting misses a goal")
parser.add_argument("--shares", help="with --gate: the share of runs each goal needs, as "
                    "shape=0.5,box=0.7,... (goals: shape, box, floor, floating, closed, stock, "
                    "interference, collision, joined, placed, stability); "
                    "the others keep the report's goals")
parser.add_argument("--angle-ratio", type=float,
                    help="with --gate: the contacts the angle stage leaves infeasible, over all runs, "
                    "at most this share of those infeasible before it (the issue's goal: 0.25)")
parser.add_argument("--strict", action="store_true",
                    help="with --gate: every run must meet every goal (for one model)")
parser.add_argument("--json", help="write every run's figures to this file")
parser.add_argument("--keep", help="keep the outputs in this folder (one per run)")
parser.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="more arguments for mesh2fab reform")
parser.add_argument("--skip-missing", action="store_true",
                    help="exit 77 (a skipped test) when the data folder does not exist")
arguments = parser.parse_args()
if arguments.skip_missing and not os.path.isdir(arguments.data):
    print("no data folder at %s: skipped" % arguments.data)
    sys.exit(77)

folders = sorted(d for d in glob.glob(os.path.join(arguments.data, "*", "*")) if os.path.isdir(d))
if arguments.models:
    wanted = {m.lower().strip("/") for m in arguments.models}
    folders = [f for f in folders if os.path.relpath(f, arguments.data).lower() in wanted]
    missing = wanted - {os.path.relpath(f, arguments.data).lower() for f in folders}
    if missing:
        sys.exit("no such model folders under %s: %s" % (arguments.data, ", ".join(sorted(missing))))
if not folders:
    sys.exit("no model folders under %s" % arguments.data)
work = arguments.keep or tempfile.mkdtemp(prefix="mesh2fab-quality-")
os.makedirs(work, exist_ok=True)

GOALS = [
    ("shape", "hd95 <= 0.05", lambda c: c["hd95"] <= 0.05, 0.90),
    ("box", "box within 10%", lambda c: max(abs(r - 1.0) for r in c["box_ratio"]) <= 0.10, 0.90),
    ("floor", "floor within 1%, feet kept", lambda c: c["floor_depth"] <= 0.01 and c.get("lifted_feet", 0) == 0, 1.0),
    ("floating", "no floating part", lambda c: c["floating_parts"] <= c["input_floating_parts"], 1.0),
    ("closed", "every part closed", lambda c: c["open_parts"] == 0, 1.0),
    ("stock", "every section in stock", lambda c: c["off_stock_parts"] == 0, 1.0),
    ("interference", "no pair overlapping > 0.5%", lambda c: c["max_interference"] <= 0.005, 1.0),
    ("collision", "no joints colliding", lambda c: c.get("colliding_pairs", 0) == 0, 1.0),
    ("joined", "every contact joined", lambda c: c.get("unjoined", 0) == 0, 1.0),
    ("placed", "every part placed/flagged",
     lambda c: c.get("workshop") is not None and c["workshop"]["unplaced"] == 0 and c["workshop"]["unplanned"] == 0, 1.0),
    ("stability", "stability figured",
     lambda c: c.get("workshop") is not None and c["workshop"]["stability"]["known"], 1.0),
]
if arguments.shares:
    shares = dict(item.split("=") for item in arguments.shares.split(","))
    unknown = set(shares) - {g[0] for g in GOALS}
    if unknown:
        sys.exit("unknown goals in --shares: %s" % ", ".join(sorted(unknown)))
    GOALS = [(key, label, test, float(shares.get(key, share))) for key, label, test, share in GOALS]


def lastError(stderr):
    """The last lines of a failed run's messages that say something (colour codes dropped)."""
    import re
    lines = [re.sub(r"\x1b\[[0-9;]*m", "", l).strip() for l in stderr.splitlines()]
    return " | ".join([l for l in lines if l][-3:])


def run(job):
    folder, target, fit = job
    name = os.path.relpath(folder, arguments.data)
    out = os.path.join(work, "%s-%s-%s" % (name.replace(os.sep, "-"), target, fit))
    command = [arguments.mesh2fab, "reform", folder, "--to", target, "--fit", fit, "--out", out,
               "--overwrite"] + (["--no-picture"] if not arguments.keep else []) + arguments.extra
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=arguments.timeout)
        code = result.returncode
        stderr = result.stderr
    except subprocess.TimeoutExpired:
        code, stderr = "timeout", ""
    except OSError as e:
        code, stderr = "cannot run", str(e)
    report = {}
    try:
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
    except (OSError, ValueError):
        pass
    # Joints made between parts that the result's analysis finds more than
    # 3 mm apart (a weld or a screw across a gap).
    gapped = None
    try:
        import csv
        with open(os.path.join(out, "contacts.csv")) as f:
            mm = report.get("millimetres_per_unit", 1.0)
            gapped = sum(1 for row in csv.DictReader(f)
                         if row["joint_type"] not in ("", "none") and float(row["distance"]) * mm > 3.0)
    except (OSError, ValueError, KeyError):
        pass
    if not arguments.keep:
        shutil.rmtree(out, ignore_errors=True)
    checks = report.get("checks")
    if checks is not None:
        # Contacts with no joint made: not formed, or tagged none.
        status = report.get("joint_status", {})
        checks["unjoined"] = status.get("not formed", 0) + status.get("none", 0)
        checks["workshop"] = report.get("workshop")
        checks["gapped_joints"] = gapped
        import re
        left = [re.match(r"contact restoration left (\d+) of", w) for w in report.get("warnings", [])]
        checks["open_contacts"] = sum(int(m.group(1)) for m in left if m)
    angles = report.get("angles") or {}
    return {"model": name, "to": target, "fit": fit, "code": code, "checks": checks,
            "infeasible": [angles.get("infeasible_before"), angles.get("infeasible_after")]
            if "infeasible_before" in angles else None,
            "parts": report.get("parts"), "split": report.get("split_parts"),
            "error": lastError(stderr) if code != 0 else ""}


jobs = [(f, t, fit) for fit in arguments.fit for f in folders for t in arguments.to]
results = []
with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, arguments.jobs)) as pool:
    for r in pool.map(run, jobs):
        results.append(r)

failed_runs = [r for r in results if r["code"] != 0 or not r["checks"]]
exit_code = 0
for fit in arguments.fit:
    rows = [r for r in results if r["fit"] == fit]
    print("\n== fit %s: %d runs ==" % (fit, len(rows)))
    print("%-26s %-5s %5s %6s %17s %6s %5s %6s %5s %5s %5s %4s %5s %s" % (
        "model", "to", "parts", "hd95", "box x/y/z", "floor", "float", "inter", "open", "stock",
        "unjn", "over", "tip", "failed"))
    for r in rows:
        c = r["checks"]
        if not c:
            print("%-26s %-5s  run failed (%s) %s" % (r["model"], r["to"], r["code"], r["error"]))
            continue
        failed = [k for k, v in c["passed"].items() if not v]
        failed += [key for key, label, test, share in GOALS
                   if key in ("joined", "placed", "stability") and not test(c)]
        w = c.get("workshop") or {}
        st = w.get("stability") or {}
        tip = ("%5.1f" % st["tipping_angle"]) if st.get("known") else "    -"
        if st.get("known") and not st.get("stable"):
            tip += "!"
        print("%-26s %-5s %5s %6.3f %17s %6.3f %5d %6.3f %5d %5d %5d %4s %5s %s" % (
            r["model"], r["to"], r["parts"], c["hd95"], "/".join("%.2f" % b for b in c["box_ratio"]),
            max(c["floor_depth"], c.get("feet_lift", 0.0)), c["floating_parts"], c["max_interference"], c["open_parts"],
            c["off_stock_parts"], c.get("unjoined", 0), w.get("oversize", "-"), tip, ",".join(failed)))
    good = [r["checks"] for r in rows if r["checks"]]
    if not good:
        continue
    hd = sorted(c["hd95"] for c in good)
    q = lambda p: hd[min(len(hd) - 1, int(p * (len(hd) - 1) + 0.5))]
    print("hd95 over %d runs: min %.3f, 25%% %.3f, median %.3f, 75%% %.3f, 90%% %.3f, max %.3f" % (
        len(hd), hd[0], q(0.25), q(0.5), q(0.75), q(0.9), hd[-1]))
    worst_box = sorted(max(abs(b - 1.0) for b in c["box_ratio"]) for c in good)
    print("largest box change: median %.1f%%, 90%% %.1f%%, max %.1f%%" % (
        100 * worst_box[len(worst_box) // 2], 100 * worst_box[int(0.9 * (len(worst_box) - 1))],
        100 * worst_box[-1]))
    for key, label, test, share in GOALS:
        passing = sum(1 for c in good if test(c))
        ok = passing >= (1.0 if arguments.strict else share) * len(rows)
        print("goal %-24s %3d of %3d runs (%5.1f%%; wanted %3.0f%%) %s" % (
            label, passing, len(rows), 100.0 * passing / len(rows), 100 * share, "met" if ok else "MISSED"))
        if not ok and arguments.gate and fit == arguments.fit[0]:
            exit_code = 1
    # The angle stage: contacts whose angle is infeasible for their material,
    # before and after it, per category and target.
    counts = {}
    for r in rows:
        if r.get("infeasible"):
            key = "%s to %s" % (r["model"].split(os.sep)[0], r["to"])
            before, after = counts.get(key, (0, 0))
            counts[key] = (before + r["infeasible"][0], after + r["infeasible"][1])
    if counts:
        total = [sum(v[0] for v in counts.values()), sum(v[1] for v in counts.values())]
        print("infeasible contact angles, before / after the angle stage: %d / %d (%s)" % (
            total[0], total[1], ", ".join("%s %d/%d" % (k, v[0], v[1]) for k, v in sorted(counts.items()) if v[0])))
        if arguments.angle_ratio is not None:
            ok = total[1] <= arguments.angle_ratio * total[0]
            print("goal angles: after at most %.2f of before: %d <= %.2f %s" % (
                arguments.angle_ratio, total[1], arguments.angle_ratio * total[0], "met" if ok else "MISSED"))
            if not ok and arguments.gate and fit == arguments.fit[0]:
                exit_code = 1
    # The workshop: what is over-size, what tips, how much material is used.
    plans = [(r, r["checks"]["workshop"]) for r in rows if r["checks"] and r["checks"].get("workshop")]
    if plans:
        oversize = sum(w["oversize"] for r, w in plans)
        tipping = ["%s to %s (%s, %.1f deg)" % (r["model"], r["to"], w["stability"]["tipping_direction"],
                                               w["stability"]["tipping_angle"])
                   for r, w in plans if w["stability"]["known"] and not w["stability"]["stable"]]
        used = sorted(w["sheet_used"] for r, w in plans if w["sheets"])
        lengths = sorted(w["length_used"] for r, w in plans if w["lengths"])
        assembled = sum(1 for r, w in plans if w.get("assembly", {}).get("complete"))
        bounded = sum(1 for r, w in plans if w.get("assembly", {}).get("search_bounded"))
        print("assembly: an order found in %d of %d runs; %d blocked with the joint named, %d of them at the "
              "search bound" % (assembled, len(plans), len(plans) - assembled, bounded))
        print("workshop: %d over-size parts in %d runs; sheet material used median %s, lengths %s; "
              "%d runs tip or fail a load case%s" % (
                  oversize, sum(1 for r, w in plans if w["oversize"]),
                  "%.0f%%" % (100 * used[len(used) // 2]) if used else "-",
                  "%.0f%%" % (100 * lengths[len(lengths) // 2]) if lengths else "-",
                  len(tipping), (": " + "; ".join(tipping)) if tipping else ""))
    measured = [r["checks"] for r in rows if r["checks"]]
    gapped = [c["gapped_joints"] for c in measured if c.get("gapped_joints")]
    left = [c["open_contacts"] for c in measured if c.get("open_contacts")]
    print("gaps: %d joints made across more than 3 mm in %d runs; %d original contacts left open by contact "
          "restoration in %d runs" % (sum(gapped), len(gapped), sum(left), len(left)))
    print("runs failed: %d" % sum(1 for r in rows if r["code"] != 0 or not r["checks"]))
if arguments.json:
    with open(arguments.json, "w") as f:
        json.dump(results, f, indent=1)
for r in failed_runs:
    print("FAIL %s to %s (%s): %s %s" % (r["model"], r["to"], r["fit"], r["code"], r["error"]))
if failed_runs:
    exit_code = 1
sys.exit(exit_code)
