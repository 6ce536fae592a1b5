#!/usr/bin/env python3
"""Every model of a folder of part folders (the IKEA-Manuals-at-Work layout:
CATEGORY/MODEL/NN.obj) through the whole pipeline, to wood and to metal, with
`mesh2fab reform`: per model and target the stage reached, the warnings, the
joints formed and the time; then a summary line. Exit status 1 when any run
failed or crashed.

    Scripts/real_data_report.py [DATA_FOLDER] [--mesh2fab build/bin/mesh2fab] [--timeout 300]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("data", nargs="?", default=os.path.join(here, "..", "shared", "data", "ikea-manuals-at-work"))
parser.add_argument("--mesh2fab", default=os.path.join(here, "build", "bin", "mesh2fab"))
parser.add_argument("--timeout", type=float, default=300.0)
arguments = parser.parse_args()

folders = sorted(d for d in glob.glob(os.path.join(arguments.data, "*", "*")) if os.path.isdir(d))
if not folders:
    sys.exit("no model folders under %s" % arguments.data)
stages = ["read", "analyze", "suggest", "reform", "angles", "joints", "forming", "specification"]
work = tempfile.mkdtemp(prefix="mesh2fab-real-")
failures, runs, total, formed, warnings_total = [], 0, 0.0, 0, 0
unformed, refined, added = 0, 0, 0
print("%-28s %-6s %-6s %5s %-14s %8s %7s %8s %7s %5s %8s" % (
    "model", "to", "status", "parts", "reached", "warnings", "joints", "unformed", "resized", "added",
    "seconds"))
for folder in folders:
    name = os.path.relpath(folder, arguments.data)
    for target in ("wood", "metal"):
        out = os.path.join(work, name.replace(os.sep, "-") + "-" + target)
        start = time.time()
        try:
            result = subprocess.run([arguments.mesh2fab, "reform", folder, "--to", target, "--out", out,
                                     "--overwrite", "--no-picture"], capture_output=True, text=True,
                                    timeout=arguments.timeout)
            code = result.returncode
        except subprocess.TimeoutExpired:
            code = "timeout"
        seconds = time.time() - start
        runs += 1
        total += seconds
        report = {}
        try:
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
        except (OSError, ValueError):
            pass
        reached = [s for s in stages if s in report.get("stages", {})]
        status = "ok" if code == 0 else ("crash" if isinstance(code, int) and code < 0 else str(code))
        if code != 0:
            failures.append("%s to %s: %s" % (name, target, status))
        warnings = len(report.get("warnings", []))
        warnings_total += warnings
        formed += report.get("formed_joints", 0)
        unformed += report.get("unformed_joints", 0)
        refined += report.get("refined_parts", 0)
        added += report.get("added_parts", 0)
        print("%-28s %-6s %-6s %5s %-14s %8d %7s %8s %7s %5s %8.2f" % (
            name, target, status, report.get("parts", "-"), reached[-1] if reached else "-", warnings,
            report.get("formed_joints", "-"), report.get("unformed_joints", "-"),
            report.get("refined_parts", "-"), report.get("added_parts", "-"), seconds))
        sys.stdout.flush()
print("summary: %d models, %d runs, %d failures, %d warnings, %d joints formed (cut or marked), %d not "
      "formed, %d parts resized, %d dowels added, %.1f s in all (%.2f s a run)" % (
          len(folders), runs, len(failures), warnings_total, formed, unformed, refined, added, total,
          total / max(1, runs)))
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
