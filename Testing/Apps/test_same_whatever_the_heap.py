"""A reform writes the same files whatever the state of the memory it runs in.

VADHOLMA (Data/ikea/table_vadholma) reformed to wood four times, two at a
time, each process with its heap padded otherwise (glibc's top_pad): the
same model.obj and parts, and the same report but for its timings. Its
fourteen slats are trimmed and cut one after another, and the triangles of
each cut follow from the last one's mesh, where four cocircular corners can
take either diagonal.
"""
import concurrent.futures
import filecmp
import json
import os
import subprocess
import sys
import tempfile

tool, data = sys.argv[1], sys.argv[2]
model = os.path.join(data, "ikea", "table_vadholma")
work = tempfile.mkdtemp(prefix="mesh2fab-heap-")
pads = [0, 65536, 131072, 1048576]


def reform(pad):
    out = os.path.join(work, "pad%d" % pad)
    env = dict(os.environ, GLIBC_TUNABLES="glibc.malloc.top_pad=%d" % pad)
    result = subprocess.run([tool, "reform", model, "--to", "wood", "--no-picture", "--no-workshop",
                             "--out", out], capture_output=True, text=True, env=env, timeout=600)
    if result.returncode != 0:
        print("FAIL: reform with top_pad %d: exit %d: %s" % (pad, result.returncode,
                                                          result.stdout + result.stderr))
        sys.exit(1)
    return out


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    outs = list(pool.map(reform, pads))


def rounded(value):
    # A volume the design check measures on several threads may differ in
    # its last digit (a lazy exact number's double, refined by another
    # thread): figures are compared to twelve digits.
    if isinstance(value, float):
        return float("%.12g" % value)
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [rounded(v) for v in value]
    return value


def report(out):
    r = json.load(open(os.path.join(out, "report.json")))
    for key in ("stages", "command", "outputs", "input"):
        r.pop(key, None)
    return rounded(r)


failed = False
first = outs[0]
for out in outs[1:]:
    for name in ["model.obj"] + sorted("parts/" + f for f in os.listdir(os.path.join(first, "parts"))):
        if not filecmp.cmp(os.path.join(first, name), os.path.join(out, name), shallow=False):
            print("FAIL: %s differs between %s and %s" % (name, first, out))
            failed = True
    if report(out) != report(first):
        print("FAIL: report.json differs between %s and %s" % (first, out))
        failed = True
if failed:
    sys.exit(1)
print("the same files from %d reforms of VADHOLMA, heaps padded %s" % (len(pads), pads))
