"""mesh2fab analyze: what it writes, its exit codes, and what it refuses."""
import csv
import json
import os
import subprocess
import sys
import tempfile

tool, data = sys.argv[1], sys.argv[2]
chair = os.path.join(data, "ikea", "chair_stefan")
work = tempfile.mkdtemp(prefix="mesh2fab-cli-")


def run(*args, env=None):
    result = subprocess.run([tool, *args], capture_output=True, text=True, env=env, timeout=300)
    return result.returncode, result.stdout + result.stderr


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


code, text = run("--help")
check(code == 0 and "analyze" in text, "--help: %d %s" % (code, text))
code, text = run("analyze", "--help")
check(code == 0 and "--out" in text, "analyze --help: %d" % code)

out = os.path.join(work, "out")
code, text = run("analyze", chair, "--out", out)
check(code == 0, "analyze: exit %d: %s" % (code, text))
expected = {"model.vtp", "graph.vtp", "parts.csv", "contacts.csv", "report.json"}
if os.environ.get("DISPLAY"):
    expected.add("model.png")
check(expected <= set(os.listdir(out)), "outputs: %s" % os.listdir(out))
report = json.load(open(os.path.join(out, "report.json")))
check(report["parts"] == 6 and report["contacts"] > 0, "report: %s" % report)
with open(os.path.join(out, "parts.csv")) as f:
    rows = f.read().splitlines()
check(len(rows) == 7 and rows[0].startswith("part,name,material,length"), "parts.csv: %s" % rows[:2])
# An X display that does not answer: the picture is left out and said, the
# rest written (VTK alone would abort the process).
gone = dict(os.environ)
gone["DISPLAY"] = ":7531"
code, text = run("analyze", chair, "--out", os.path.join(work, "nodisplay"), env=gone)
check(code == 0 and "cannot connect to the X display ':7531'" in text and
      not os.path.exists(os.path.join(work, "nodisplay", "model.png")) and
      os.path.isfile(os.path.join(work, "nodisplay", "report.json")), "unanswering display: %d %s" % (code, text))

# A non-empty output folder is not overwritten unless asked.
before = {f: os.path.getmtime(os.path.join(out, f)) for f in os.listdir(out)}
code, text = run("analyze", chair, "--out", out)
check(code == 2 and "--overwrite" in text, "refuse: %d %s" % (code, text))
check(before == {f: os.path.getmtime(os.path.join(out, f)) for f in os.listdir(out)}, "files changed")
code, text = run("analyze", chair, "--out", out, "--overwrite")
check(code == 0, "overwrite: %d %s" % (code, text))

# The package is written whole or not at all: a run that fails after its
# first stage (a database that is not one) leaves the previous package as it
# was, a link in the folder is replaced and its target left alone, and a new
# package removes its predecessor's files but not the user's.
def listing(folder):
    return {os.path.relpath(os.path.join(d, f), folder): open(os.path.join(d, f), "rb").read()
            for d, _, files in os.walk(folder) for f in files}
package = os.path.join(work, "package")
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--to", "wood", "--out", package,
                 "--no-picture")
check(code == 0 and os.path.isfile(os.path.join(package, "cutlist.csv")), "reform package: %d %s" % (code, text))
with open(os.path.join(package, "my-notes.txt"), "w") as f:
    f.write("mine")
whole = listing(package)
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--to", "metal", "--out", package,
                 "--overwrite", "--no-picture", "--database", "/dev/zero")
check(code == 2 and "not a regular file" in text, "failing run: %d %s" % (code, text))
check(listing(package) == whole, "a failed run changed the package")
check(not [f for f in os.listdir(package) if f.startswith(".mesh2fab-staging-")], "staging left behind")
precious = os.path.join(work, "precious.csv")
with open(precious, "w") as f:
    f.write("precious")
os.remove(os.path.join(package, "parts.csv"))
os.symlink(precious, os.path.join(package, "parts.csv"))
code, text = run("analyze", chair, "--out", package, "--overwrite", "--no-picture")
check(code == 0, "analyze over a package: %d %s" % (code, text))
check(open(precious).read() == "precious" and not os.path.islink(os.path.join(package, "parts.csv")),
      "a link in the output folder was written through")
check(not os.path.exists(os.path.join(package, "cutlist.csv")) and not os.path.exists(os.path.join(package, "parts")),
      "the previous package's files stayed: %s" % sorted(os.listdir(package)))
check(open(os.path.join(package, "my-notes.txt")).read() == "mine", "a user's file was removed")

# A stop (SIGINT, as from Ctrl-C) at any moment: the run ends with 130, the
# previous package whole and no staging folder left; or, when the signal
# came as the package was moving into place, the new package whole (the move
# holds the signal back until it is done).
import signal as signals
import time
code, text = run("reform", chair, "--to", "wood", "--out", package, "--overwrite", "--no-picture")
check(code == 0, "reform before the stops: %d %s" % (code, text))
whole = listing(package)
stopped = 0
for delay in (0.05, 0.3, 0.8, 1.5, 3.0, 6.0):
    process = subprocess.Popen([tool, "reform", chair, "--to", "metal", "--out", package, "--overwrite",
                                "--no-picture"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(delay)
    process.send_signal(signals.SIGINT)
    output = process.communicate(timeout=300)[0]
    # (-2: stopped by the signal itself, before the program could set its handler)
    check(process.returncode in (0, 130, -2), "stopped after %.2f s: exit %d %s" % (delay, process.returncode, output))
    check(not [f for f in os.listdir(package) if f.startswith(".mesh2fab-staging-")],
          "a stop after %.2f s left a staging folder" % delay)
    now = listing(package)
    if process.returncode != 0:
        stopped += 1
        check(("interrupted" in output or process.returncode == -2) and now == whole,
              "a stop after %.2f s changed the package: %s" % (delay, output))
    else:
        manifest = sorted(open(os.path.join(package, ".mesh2fab-manifest")).read().split())
        check(manifest == sorted(f for f in now if f != ".mesh2fab-manifest" and f != "my-notes.txt") and
              json.loads(now["report.json"])["command"] == "reform", "a package after a late stop is not whole")
        whole = now
check(stopped >= 2, "only %d of 6 runs were stopped before they ended" % stopped)
# A run stopped before its package was whole leaves no folder it made.
fresh = os.path.join(work, "stopped-fresh")
process = subprocess.Popen([tool, "reform", chair, "--to", "metal", "--out", fresh, "--no-picture"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
time.sleep(0.5)
process.send_signal(signals.SIGINT)
output = process.communicate(timeout=300)[0]
check(process.returncode == 0 or not os.path.exists(fresh),
      "a stopped run (exit %d) left the folder it made: %s" % (process.returncode, os.listdir(fresh) if os.path.isdir(fresh) else fresh))

# Part names as a file can give them: escape and control bytes, 300
# characters, a group that appears twice with another between. Each is
# written clean, and said.
box = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
faces = "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n"
def shifted(x):
    return "".join("f %s\n" % " ".join(str(int(i) + x) for i in line.split()[1:]) for line in faces.splitlines())
names_obj = os.path.join(work, "names.obj")
with open(names_obj, "w") as f:
    f.write(box + "g seat\x1b[31m\x07\n" + faces)
    f.write(box.replace("v 0", "v 2").replace("v 1", "v 3") + "g " + "L" * 300 + "\n" + shifted(8))
    f.write(box.replace("v 0 ", "v 0.2 ") + "g leg\n" + shifted(16))
    f.write(box.replace("v 0 ", "v 4 ").replace("v 1 ", "v 5 ") + "g rail\n" + shifted(24))
    f.write("g leg\n" + shifted(16).replace("f ", "f ", 1))
code, text = run("analyze", names_obj, "--out", os.path.join(work, "names"))
check(code == 0, "odd part names: exit %d: %s" % (code, text))
check("control or escape" in text and "were cut" in text and "appear more than once" in text,
      "odd part names are said: %s" % text)
with open(os.path.join(work, "names", "parts.csv"), "rb") as f:
    table = f.read()
check(b"\x1b" not in table and b"\x07" not in table and b"L" * 101 not in table and b"L" * 100 in table,
      "odd part names in parts.csv: %r" % table[:300])
check(not any(c < 0x20 and c not in (0x0a, 0x0d) for c in text.encode()), "control bytes on the terminal")

# One group given twice in a row (one part as OBJ defines, of two loose
# pieces): split by connectivity and named from the group.
twice_obj = os.path.join(work, "twice.obj")
with open(twice_obj, "w") as f:
    f.write(box + "g leg\n" + faces + box.replace("v 0", "v 2").replace("v 1", "v 3") + "g leg\n" + shifted(8))
code, text = run("analyze", twice_obj, "--out", os.path.join(work, "twice"), "--no-picture")
check(code == 0, "one group twice: exit %d: %s" % (code, text))
with open(os.path.join(work, "twice", "parts.csv")) as f:
    rows = f.read().splitlines()[1:]
check([r.split(",")[1] for r in rows] == ["leg_0", "leg_1"], "one group twice: parts %s" % rows)

# Bad input: exit code 2 and a message, no crash.
bad = os.path.join(work, "bad.obj")
with open(bad, "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
nan = os.path.join(work, "nan.obj")
with open(nan, "w") as f:
    f.write("v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
# Files that VTK's readers or the conversion would trust: face indices beyond
# the vertices (ASCII and binary PLY, VTP), a header that declares more than
# the file holds.
import struct
ply_header = "ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n" \
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
far_ply = os.path.join(work, "far.ply")
with open(far_ply, "w") as f:
    f.write(ply_header % ("ascii", 3) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 100000000\n")
negative_ply = os.path.join(work, "negative.ply")
with open(negative_ply, "wb") as f:
    f.write((ply_header % ("binary_little_endian", 3)).encode())
    f.write(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, -5))
huge_ply = os.path.join(work, "huge.ply")
with open(huge_ply, "w") as f:
    f.write(ply_header % ("ascii", 2000000000) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
far_vtp = os.path.join(work, "far.vtp")
with open(far_vtp, "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64"><PolyData><Piece NumberOfPoints="4" NumberOfPolys="2">'
            '<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">'
            '0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Polys>'
            '<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 0 1 300000000</DataArray>'
            '<DataArray type="Int64" Name="offsets" format="ascii">3 6</DataArray></Polys>'
            '</Piece></PolyData></VTKFile>\n')
# Files that crashed or aborted VTK's readers (found by the fuzz targets): a
# PLY line short of its values, PLY faces without vertex_indices, an empty
# PLY header line, a binary STL whose count is beyond its size, VTP arrays of
# -1e300 components and pieces of 2e9 points.
short_ply = os.path.join(work, "short.ply")
with open(short_ply, "w") as f:
    f.write(ply_header % ("ascii", 3) + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n")
unnamed_ply = os.path.join(work, "unnamed.ply")
with open(unnamed_ply, "w") as f:
    f.write((ply_header % ("ascii", 3)).replace("vertex_indices", "vertex_indhces") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
blank_ply = os.path.join(work, "blank.ply")
with open(blank_ply, "w") as f:
    f.write((ply_header % ("ascii", 3)).replace("element face", "\nelement face") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
empty_element_ply = os.path.join(work, "empty_element.ply")
with open(empty_element_ply, "wb") as f:  # 4e9 elements of nothing: a 4 s loop
    f.write((ply_header % ("binary_little_endian", 3)).replace("element face", "element junk 4000000000\nelement face").encode())
    f.write(struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2))
huge_stl = os.path.join(work, "huge.stl")
with open(huge_stl, "wb") as f:
    f.write(b"\xff" * 80 + struct.pack("<I", 1979711500) + struct.pack("<12fH", *([0.0] * 12), 0))
def vtp(piece, components):
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64"><PolyData><Piece NumberOfPoints="%s" NumberOfPolys="1">'
            '<Points><DataArray type="Float32" NumberOfComponents="%s" format="ascii">'
            '0 0 0 1 0 0 0 1 0</DataArray></Points><Polys>'
            '<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>'
            '<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray></Polys>'
            '</Piece></PolyData></VTKFile>\n') % (piece, components)
components_vtp = os.path.join(work, "components.vtp")
with open(components_vtp, "w") as f:
    f.write(vtp("3", "-1e300"))
points_vtp = os.path.join(work, "points.vtp")
with open(points_vtp, "w") as f:
    f.write(vtp("2000000000", "3"))
for args, words in (
    (("analyze", short_ply, "--out", os.path.join(work, "c1")), "vertex 1 on a line without all its values"),
    (("analyze", unnamed_ply, "--out", os.path.join(work, "c2")), "faces without a vertex_indices list"),
    (("analyze", blank_ply, "--out", os.path.join(work, "c3")), "not PLY"),
    (("analyze", huge_stl, "--out", os.path.join(work, "c4")), "declares 1979711500 triangles"),
    (("analyze", empty_element_ply, "--out", os.path.join(work, "c7")), "junk element(s) with no properties"),
    (("analyze", components_vtp, "--out", os.path.join(work, "c5")), "NumberOfComponents"),
    (("analyze", points_vtp, "--out", os.path.join(work, "c6")), "more points and cells"),
    (("analyze", far_ply, "--out", os.path.join(work, "p1")), "naming vertex 100000000 of 3"),
    (("analyze", negative_ply, "--out", os.path.join(work, "p2")), "naming vertex -5 of 3"),
    (("analyze", huge_ply, "--out", os.path.join(work, "p3")), "declares 2000000000 vertex"),
    (("analyze", far_vtp, "--out", os.path.join(work, "p4")), "names point 300000000"),
    # Non-finite numbers are refused at parsing (ranges let NaN through).
    (("reform", chair, "--out", os.path.join(work, "n1"), "--mm-per-unit", "nan"), "finite number"),
    (("reform", chair, "--out", os.path.join(work, "n2"), "--angle-threshold", "nan"), "finite number"),
    (("reform", chair, "--out", os.path.join(work, "n3"), "--clearance", "inf"), "finite number"),
    (("analyze", os.path.join(work, "missing.obj"), "--out", os.path.join(work, "o1")), "does not exist"),
    (("analyze", bad, "--out", os.path.join(work, "o2")), "does not exist"),
    (("analyze", nan, "--out", os.path.join(work, "o3")), "NaN"),
    (("analyze", chair, "--out", "/proc/mesh2fab-cannot-write"), "output folder"),
    (("frobnicate",), ""),
):
    code, text = run(*args)
    check(code == 2 and words in text, "%s: exit %d: %s" % (args, code, text))


# The same run twice writes the same package, byte for byte (but the
# report's timings): corefinement's output order is made canonical.
def package_bytes(folder):
    return {name: content for name, content in listing(folder).items() if name != "report.json"}
runs = []
for k in range(2):
    folder = os.path.join(work, "again-%d" % k)
    code, text = run("reform", chair, "--to", "wood", "--out", folder, "--no-picture")
    check(code == 0, "reform run %d: %d %s" % (k, code, text))
    runs.append(package_bytes(folder))
check(runs[0] == runs[1] and any(name.startswith("parts") for name in runs[0]),
      "two runs differ in: %s" % sorted(n for n in set(runs[0]) | set(runs[1]) if runs[0].get(n) != runs[1].get(n)))

# Any scale: the chair drawn 2^100 times larger and 2^100 times smaller
# (powers of two, so that every coordinate is exact) analyses to the same
# contacts and relative sizes, and reforms to the same design when its unit
# is given; without it, the unit guessed from its size makes it no furniture,
# and that is refused, not reformed into parts of no sense.
def scaled_chair(factor, folder):
    os.makedirs(folder)
    for name in sorted(os.listdir(chair)):
        with open(os.path.join(chair, name)) as source, open(os.path.join(folder, name), "w") as f:
            for line in source:
                if line.startswith("v "):
                    f.write("v %r %r %r\n" % tuple(float(x) * factor for x in line.split()[1:4]))
                else:
                    f.write(line)
def analysed(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "parts.csv"))))
    pairs = [(r["part_a"], r["part_b"]) for r in csv.DictReader(open(os.path.join(folder, "contacts.csv")))]
    return rows, pairs
code, text = run("analyze", chair, "--out", os.path.join(work, "scale-1"), "--no-picture")
check(code == 0, "analyze at scale 1: %d %s" % (code, text))
rows1, pairs1 = analysed(os.path.join(work, "scale-1"))
code, text = run("reform", chair, "--to", "metal", "--out", os.path.join(work, "scale-1-reform"), "--no-picture")
check(code == 0, "reform at scale 1: %d %s" % (code, text))
hd95 = json.load(open(os.path.join(work, "scale-1-reform", "report.json")))["checks"]["hd95"]
# The steel seat lies on its rails (oval tubes): each rail's crown meets the
# seat's underside, none comes up through it, and the chair goes together
# part by part.
heights = {}
name = None
for line in open(os.path.join(work, "scale-1-reform", "model.obj")):
    if line.startswith("o "):
        name = line[2:].strip()
        heights[name] = [float("inf"), -float("inf")]
    elif line.startswith("v ") and name is not None:
        y = float(line.split()[2])  # OBJ: +Y up
        heights[name] = [min(heights[name][0], y), max(heights[name][1], y)]
for rail in ("02", "03"):
    check(abs(heights[rail][1] - heights["01"][0]) < 0.5,
          "STEFAN to metal: rail %s's top %.1f mm is not at the seat's underside %.1f mm"
          % (rail, heights[rail][1], heights["01"][0]))
assembly = json.load(open(os.path.join(work, "scale-1-reform", "report.json")))["workshop"]["assembly"]
check(assembly["complete"], "STEFAN to metal has no assembly order: %s" % assembly)
# Joints only where parts touch or were in contact: no weld or bolt across a
# gap (the front stretcher was welded to a back leg's lower member 17 mm off).
mm = json.load(open(os.path.join(work, "scale-1-reform", "report.json")))["millimetres_per_unit"]
gapped = [(r["name_a"], r["name_b"], float(r["distance"]) * mm)
          for r in csv.DictReader(open(os.path.join(work, "scale-1-reform", "contacts.csv")))
          if r["joint_type"] not in ("", "none") and float(r["distance"]) * mm > 3.0]
check(not gapped, "STEFAN to metal: joints across a gap: %s" % gapped)
for exponent in (100, -100):
    factor = 2.0 ** exponent
    folder = os.path.join(work, "chair-2^%d" % exponent)
    scaled_chair(factor, folder)
    code, text = run("analyze", folder, "--out", folder + "-analysed", "--no-picture")
    check(code == 0, "analyze at 2^%d: %d %s" % (exponent, code, text))
    rows, pairs = analysed(folder + "-analysed")
    check(pairs == pairs1, "contacts at 2^%d: %s, not %s" % (exponent, pairs, pairs1))
    for r, r1 in zip(rows, rows1):
        for key in ("length", "width", "height", "thickness"):
            check(abs(float(r[key]) / factor - float(r1[key])) <= 1e-5 * float(r1["length"]),  # (6 digits in the CSV)
                  "part %s %s at 2^%d: %s, not %s" % (r["part"], key, exponent, r[key], r1[key]))
    code, text = run("reform", folder, "--to", "metal", "--out", folder + "-guessed", "--no-picture")
    check(code == 2 and "furniture is 1 mm to 1 km" in text, "reform at 2^%d, unit guessed: %d %s" % (exponent, code, text))
    check(not os.path.exists(folder + "-guessed"), "a refused reform left the folder it made")
    code, text = run("reform", folder, "--to", "metal", "--out", folder + "-reformed", "--no-picture",
                     "--mm-per-unit", repr(1000.0 / factor))
    check(code == 0, "reform at 2^%d, unit given: %d %s" % (exponent, code, text))
    same = json.load(open(os.path.join(folder + "-reformed", "report.json")))["checks"]["hd95"]
    check(abs(same - hd95) <= 1e-9, "reform at 2^%d: hd95 %.6f, not %.6f" % (exponent, same, hd95))
# A full disk: every output is checked; exit 1, the file named, and nothing
# of the failed package in the folder. The disk is made full by a limit on
# the size of the files the program writes (with SIGXFSZ ignored, a write
# past it fails as on a full disk); the outputs are never written through a
# link, so /dev/full in their place would not do.
import resource
import signal
def limited(size):
    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))
    return apply
# (The limit is per file: 2 kB stops model.vtp of analyze and markers.vtp of
# reform, 100 kB reform's model.obj.)
for command, size in ((("analyze", chair), 2000),
                      (("reform", chair, "--to", "metal", "--no-picture"), 2000),
                      (("reform", chair, "--to", "metal", "--no-picture"), 100000)):
    out = os.path.join(work, "full-%s-%d" % (command[0], size))
    os.makedirs(out)
    result = subprocess.run([tool, *command, "--out", out, "--overwrite"], capture_output=True, text=True,
                            timeout=300, preexec_fn=limited(size))
    text = result.stdout + result.stderr
    check(result.returncode == 1 and "cannot write" in text.lower() and out in text,
          "full disk after %d bytes: %d %s" % (size, result.returncode, text))
    check(os.listdir(out) == [], "a failed package was left: %s" % os.listdir(out))

# Without a display: everything but the picture, and a message saying so.
env = dict(os.environ)
env.pop("DISPLAY", None)
code, text = run("analyze", chair, "--out", os.path.join(work, "headless"), env=env)
check(code == 0 and "xvfb-run" in text, "headless: %d %s" % (code, text))
check("model.png" not in os.listdir(os.path.join(work, "headless")), "a picture without display")
# generate: a tagged model, coloured by material.
code, text = run("generate", "--category", "bed", "--style", "mixed", "--seed", "2",
                 "--out", os.path.join(work, "bed"))
check(code == 0, "generate: %d %s" % (code, text))
with open(os.path.join(work, "bed", "contacts.csv")) as f:
    rows = f.read().splitlines()
check(rows[0].endswith("joint_type") and all(r.split(",")[-1] for r in rows[1:]), "joint types: %s" % rows[:3])
code, text = run("generate", "--category", "sofa", "--out", os.path.join(work, "sofa"))
check(code == 2, "unknown category: %d" % code)

# database build from a tagged folder of part files, then info.
import shutil
folder = os.path.join(work, "lack")
shutil.copytree(os.path.join(data, "ikea", "table_lack"), folder)
tags = {"category": "table",
        "materials": {"00": "wood", "01": "wood", "02": "metal", "03": "metal", "04": "metal", "05": "metal"},
        "joints": [{"parts": ["00", "02"], "type": "screw"}, {"parts": ["01", "03"], "type": "bolt"}]}
with open(os.path.join(folder, "mesh2fab-tags.json"), "w") as f:
    json.dump(tags, f)
database = os.path.join(work, "db", "mine.vtpc")
code, text = run("database", "build", "--out", database, folder)
check(code == 0 and "1 models (6 parts)" in text, "database build: %d %s" % (code, text))
code, text = run("database", "build", "--out", database, folder)
check(code == 2 and "--overwrite" in text, "database overwrite: %d %s" % (code, text))
# The pieces folder is the database's own: a stale piece goes with --overwrite,
# a folder of that name without the index is not written into, and one that
# holds a user's file is not replaced.
pieces = os.path.join(work, "db", "mine")
first_pieces = sorted(os.listdir(pieces))
check(first_pieces and all(p.startswith("mine_") and p.endswith(".vtp") for p in first_pieces),
      "database pieces: %s" % first_pieces)
with open(os.path.join(pieces, "mine_151_0.vtp"), "w") as f:
    f.write("stale")
code, text = run("database", "build", "--overwrite", "--out", database, folder)
check(code == 0 and sorted(os.listdir(pieces)) == first_pieces, "stale pieces: %d %s %s" % (code, text, os.listdir(pieces)))
check(not [f for f in os.listdir(os.path.join(work, "db")) if f.startswith(".mesh2fab-staging-")], "database staging left")
os.rename(database, database + ".aside")
code, text = run("database", "build", "--out", database, folder)
check(code == 2 and "--overwrite" in text and "mine" in text, "pieces folder without index: %d %s" % (code, text))
os.rename(database + ".aside", database)
with open(os.path.join(pieces, "notes.txt"), "w") as f:
    f.write("mine")
code, text = run("database", "build", "--overwrite", "--out", database, folder)
check(code == 2 and "notes.txt" in text, "a user's file in the pieces folder: %d %s" % (code, text))
check(open(os.path.join(pieces, "notes.txt")).read() == "mine", "the user's file")
os.remove(os.path.join(pieces, "notes.txt"))
env = dict(os.environ)
env["MESH2FAB_CACHE_DIR"] = os.path.join(work, "cache")
code, text = run("database", "info", database, env=env)
check(code == 0 and "1 models, 6 parts (2 wood, 4 metal)" in text and "screw: 1" in text and "bolt: 1" in text,
      "database info: %d %s" % (code, text))
check("trained in" in text, "first info trains: %s" % text)
code, text = run("database", "info", database, env=env)
check(code == 0 and "training from cache" in text, "second info uses the cache: %s" % text)
# A stage keeps the database's converted models in the same cache, under the
# sizes and times of its files: used again, refused (and rewritten) when
# damaged, and a rebuilt database gets a file of its own.
cache = os.path.join(work, "cache")
def model_files():
    return sorted(f for f in os.listdir(cache) if f.startswith("models-") and f.endswith(".bin"))
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--database", database,
                 "--out", os.path.join(work, "c1"), "--no-picture", env=env)
check(code == 0 and len(model_files()) == 1, "models cached: %d %s %s" % (code, text, model_files()))
cached = os.path.join(cache, model_files()[0])
good = open(cached, "rb").read()
with open(cached, "wb") as f:
    f.write(good[:len(good) // 2])
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--database", database,
                 "--out", os.path.join(work, "c2"), "--no-picture", env=env)
check(code == 0 and "database cache refused" in text and open(cached, "rb").read() == good,
      "damaged models cache: %d %s" % (code, text))
check(open(os.path.join(work, "c1", "parts.csv")).read() == open(os.path.join(work, "c2", "parts.csv")).read(),
      "same suggestion from the cache and from the file")
code, text = run("database", "build", "--overwrite", "--out", database, folder)
check(code == 0, "database rebuilt: %d %s" % (code, text))
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--database", database,
                 "--out", os.path.join(work, "c3"), "--no-picture", env=env)
check(code == 0 and len(model_files()) == 2, "rebuilt database cached anew: %d %s %s" % (code, text, model_files()))
# The angle histograms as a picture: a PNG of the chart's size.
histograms = os.path.join(work, "angles.png")
code, text = run("database", "info", database, "--picture", histograms, env=env)
with open(histograms, "rb") as f:
    head = f.read(24)
check(code == 0 and head[:8] == b"\x89PNG\r\n\x1a\n" and
      (int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")) == (900, 450),
      "database info --picture: %d %s" % (code, text))
# A contradictory tag file: refused, naming the file and the entry.
tags["joints"].append({"parts": ["02", "00"], "type": "weld"})
with open(os.path.join(folder, "mesh2fab-tags.json"), "w") as f:
    json.dump(tags, f)
code, text = run("database", "build", "--overwrite", "--out", database, folder)
check(code == 2 and "mesh2fab-tags.json" in text and "joints[2]" in text, "bad tags: %d %s" % (code, text))
# Tags kept apart from the models (--tags-root): a tag file per model path of
# a collection, parts of unknown material allowed; a tag file for a model that
# is not in the collection is refused, naming both.
collection = os.path.join(work, "collection")
os.makedirs(os.path.join(collection, "Table"))
shutil.copytree(os.path.join(data, "ikea", "table_lack"), os.path.join(collection, "Table", "lack"))
tag_root = os.path.join(work, "tag-root")
os.makedirs(os.path.join(tag_root, "Table", "lack"))
apart = {"category": "table", "product": "a coffee table",
         "materials": {"00": "wood", "01": "unknown", "02": "metal", "03": "metal", "04": "metal", "05": "metal"},
         "joints": [{"parts": ["00", "02"], "type": "screw"}]}
with open(os.path.join(tag_root, "Table", "lack", "mesh2fab-tags.json"), "w") as f:
    json.dump(apart, f)
apart_database = os.path.join(work, "db", "apart.vtpc")
code, text = run("database", "build", "--out", apart_database, "--tags-root", tag_root, collection)
check(code == 0 and "1 models (6 parts)" in text, "database build --tags-root: %d %s" % (code, text))
code, text = run("database", "info", apart_database, env=env)
check(code == 0 and "1 models, 6 parts (1 wood, 4 metal)" in text and "screw: 1" in text,
      "database info of a tagged collection: %d %s" % (code, text))
os.makedirs(os.path.join(tag_root, "Table", "gone"))
with open(os.path.join(tag_root, "Table", "gone", "mesh2fab-tags.json"), "w") as f:
    json.dump(apart, f)
code, text = run("database", "build", "--overwrite", "--out", apart_database, "--tags-root", tag_root, collection)
check(code == 2 and "gone" in text and "no folder" in text, "a tag file of no model: %d %s" % (code, text))
code, text = run("database", "info", os.path.join(work, "missing.vtpc"))
check(code == 2 and "does not exist" in text, "missing database: %d %s" % (code, text))
# A database named by its bare file name from its own folder.
result = subprocess.run([tool, "database", "info", "mine.vtpc"], capture_output=True, text=True,
                        env=env, timeout=300, cwd=os.path.dirname(database))
check(result.returncode == 0 and "1 models, 6 parts" in result.stdout,
      "bare database name: %d %s" % (result.returncode, result.stdout + result.stderr))
# A device, and an index that names an entry two billion places away.
code, text = run("database", "info", "/dev/zero")
check(code == 2 and "not a regular file" in text, "/dev/zero database: %d %s" % (code, text))
with open(database) as f:
    index = f.read()
huge = os.path.join(os.path.dirname(database), "huge.vtpc")
with open(huge, "w") as f:
    f.write(index.replace('<Partitions index="0"', '<Partitions index="2000000000"', 1))
code, text = run("database", "info", huge)
check(code == 2 and "2000000000" in text and "huge.vtpc" in text, "huge index: %d %s" % (code, text))
# suggest: materials for a real model against the default database and a user database.
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--out", os.path.join(work, "s1"))
check(code == 0 and "suggested materials for 6 parts" in text, "suggest: %d %s" % (code, text))
with open(os.path.join(work, "s1", "parts.csv")) as f:
    rows = [r.split(",") for r in f.read().splitlines()[1:]]
check(len(rows) == 6 and all(r[2] in ("wood", "metal") for r in rows), "suggested materials: %s" % rows)
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--fixed", "00=plastic",
                 "--out", os.path.join(work, "s2"))
check(code == 2 and "plastic" in text and "wood or metal" in text, "bad fixed material: %d %s" % (code, text))
code, text = run("suggest", os.path.join(data, "ikea", "table_lack"), "--database",
                 os.path.join(work, "nothing.vtpc"), "--out", os.path.join(work, "s3"))
check(code == 2 and "does not exist" in text, "missing database: %d %s" % (code, text))
# reform: a generated wooden chair to metal, and a real model flipped.
code, text = run("generate", "--category", "chair", "--style", "wood", "--seed", "21", "--out", os.path.join(work, "wchair"))
check(code == 0, "generate chair: %d %s" % (code, text))
code, text = run("reform", os.path.join(work, "wchair", "model.vtp"), "--to", "metal", "--up", "z",
                 "--out", os.path.join(work, "r1"))
check(code == 0 and "reformed" in text, "reform: %d %s" % (code, text))
with open(os.path.join(work, "r1", "parts.csv")) as f:
    rows = [r.split(",") for r in f.read().splitlines()[1:]]
check(rows and all(r[2] == "metal" for r in rows), "reformed materials: %s" % rows)
report = json.load(open(os.path.join(work, "r1", "report.json")))
check(report["command"] == "reform" and "reform" in report["stages"] and "joints" in report["stages"],
      "reform report: %s" % report)
with open(os.path.join(work, "r1", "joints.csv")) as f:
    joints = [r.split(",") for r in f.read().splitlines()]
check(joints[0][3] == "joint_type" and len(joints) == report["contacts"] + 1 and all(j[3] for j in joints[1:]),
      "joints.csv: %s" % joints[:3])
# The fabrication specification: a cut list whose counts add up to the parts,
# the model as OBJ (an object per part) and one STL per part.
with open(os.path.join(work, "r1", "cutlist.csv")) as f:
    cut_rows = list(csv.DictReader(f))
check(cut_rows and sum(int(r["count"]) for r in cut_rows) == report["parts"] and
      all(float(r["length_mm"]) >= float(r["width_mm"]) >= float(r["thickness_mm"]) > 0 for r in cut_rows),
      "cutlist.csv: %s" % cut_rows[:3])
legs = [r for r in cut_rows if "leg" in r["parts"]]
check(legs and all(int(r["count"]) == r["parts"].count(",") + 1 for r in legs), "cut list legs: %s" % legs)
with open(os.path.join(work, "r1", "model.obj")) as f:
    objects = [line.split()[1] for line in f if line.startswith("o ")]
check(len(objects) == report["parts"], "model.obj objects: %s" % objects)
stls = sorted(os.listdir(os.path.join(work, "r1", "parts")))
check(len(stls) == report["parts"] and all(s.endswith(".stl") for s in stls), "parts/: %s" % stls)
check(all(o in report["outputs"] for o in ("cutlist.csv", "joints.csv", "model.obj", "parts/")),
      "outputs: %s" % report["outputs"])
# The design check's section of the report, with one verdict per check.
check(set(report["checks"]["passed"]) == {"shape", "box", "floor", "floating", "interference", "collision",
                                          "closed", "stock"}
      and 0.0 <= report["checks"]["hd95"] < 1.0 and report["fit"] == "design", "checks: %s" % report.get("checks"))
# Another model reformed into the same folder: the part files of the earlier
# run that this one does not write are removed, not left to pass for parts;
# a file the user put there stays.
earlier = set(os.listdir(os.path.join(work, "r1", "parts")))
mine = os.path.join(work, "r1", "parts", "my_own_part.stl")
open(mine, "w").close()
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--to", "metal",
                 "--out", os.path.join(work, "r1"), "--overwrite", "--no-picture")
now = set(os.listdir(os.path.join(work, "r1", "parts")))
check(code == 0 and len(now) == 7 and "my_own_part.stl" in now and not (earlier & now),
      "stale part files after --overwrite: %d %s %s" % (code, text, sorted(now)))
check("angles" in report and report["angles"]["infeasible_after"] <= report["angles"]["infeasible_before"] + 0,
      "angles report: %s" % report.get("angles"))
check(report["reform_options"] == {"split_members": True, "cut_outlines": True, "contact_normals": True,
                                   "moulded_shells": True, "keep_floor": True, "foot_anchor": 0.25},
      "reform options: %s" % report.get("reform_options"))
# The design fitting's departures from the paper, each switched off: said in
# the report; a table of boards keeps its parts (nothing to split or mould).
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--to", "metal", "--out",
                 os.path.join(work, "r5"), "--no-picture", "--no-workshop", "--no-split-members",
                 "--no-contact-normals", "--no-moulded-shells", "--no-floor", "--foot-anchor", "0")
r5 = json.load(open(os.path.join(work, "r5", "report.json"))) if code == 0 else {}
check(code == 0 and r5["reform_options"] == {"split_members": False, "cut_outlines": True, "contact_normals": False,
                                            "moulded_shells": False, "keep_floor": False, "foot_anchor": 0.0}
      and r5["parts"] == 6 and r5["split_parts"] == 0, "reform with the paper's switches: %d %s %s" % (code, text, r5))
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--foot-anchor", "-1", "--out", os.path.join(work, "r6"))
check(code == 2 and "foot-anchor" in text, "negative foot anchor: %d %s" % (code, text))
check(report["angles"]["sawn_kink_angle"] == 20.0 and report["angles"]["sawn_contacts"] >= 0
      and report["angles"]["sawn_parts"] <= report["angles"]["sawn_contacts"], "sawn kinks: %s" % report["angles"])
code, text = run("reform", os.path.join(data, "ikea", "table_lack"), "--sawn-kink-angle", "50", "--out", os.path.join(work, "r6"))
check(code == 2 and "sawn-kink-angle" in text, "sawn kink angle out of range: %d %s" % (code, text))
code, text = run("reform", os.path.join(data, "ikea", "chair_skogsta_2"), "--out", os.path.join(work, "r2"))
check(code == 0, "reform real model: %d %s" % (code, text))
code, text = run("reform", os.path.join(work, "wchair", "model.vtp"), "--to", "plastic", "--out", os.path.join(work, "r3"))
check(code == 2, "unknown target: %d %s" % (code, text))
code, text = run("reform", os.path.join(work, "wchair", "model.vtp"), "--parts", "seat=glass", "--out", os.path.join(work, "r4"))
check(code == 2 and "wood or metal" in text, "bad part target: %d %s" % (code, text))
# An output folder that cannot be made, and an input that cannot be read.
code, text = run("analyze", os.path.join(data, "ikea", "table_lack"), "--out", "/proc/mesh2fab-cannot-write")
check(code == 2 and "mesh2fab-cannot-write" in text, "unwritable output folder: %d %s" % (code, text))
garbage = os.path.join(work, "garbage.stl")
with open(garbage, "wb") as f:
    f.write(b"\x00garbage")
code, text = run("analyze", garbage, "--out", os.path.join(work, "g1"))
check(code == 2, "unreadable input: %d %s" % (code, text))
print("command line ok")
