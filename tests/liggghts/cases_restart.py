"""read_restart of LIGGGHTS' own restart files, and the dump styles xyz, stl and mesh/vtk's
`output face|interpolate`.

Restart: LIGGGHTS writes a gas (prepare, serial or -np 2, one file or the '%' form), then
servodem and LIGGGHTS both read that file and fly it on. No sphere touches another, so the
contact history LIGGGHTS restores and servodem starts afresh plays no part: the continued runs
agree to the printed digit (15 significant; the centre of mass differs in the 16th). Count,
box, radius and mass sums must match exactly.

Dumps: the files themselves are compared. xyz text is the same byte for byte (both sort by
id); STL vertices and normals, and the VTK points and fields, agree numerically (LIGGGHTS
prints 6 digits, servodem the shortest exact ones; LIGGGHTS 3.8 writes VTK 5.1 POLYDATA with
FIELD arrays, servodem legacy 2.0 with SCALARS/VECTORS: the values and where they sit, cell
or point data, are what must agree)."""

import glob
import math
import os
import re

from checks import Case, Check, Files, Series

SCENE = "tests/liggghts/scenes/restart_gas"


def continuation_checks():
    exact = [Series(c, rel=0.0) for c in ("Atoms", "rsum", "msum", "Lx", "Ly", "Lz", "Xlo", "Zhi")]
    # The time starts at 0 at the restart step in both.
    close = [Series(c, rel=1e-12, floor=1e-3) for c in ("Time", "KinEng", "rke", "cm[1]",
                                                          "cm[2]", "cm[3]")]
    return exact + close


def _files(run, pattern):
    return sorted(os.path.relpath(p, run["dir"]) for p in glob.glob(os.path.join(run["dir"],
                                                                                  pattern)))


class SameText(Check):
    """Every file matching `pattern` exists in both runs with the same text."""

    rel = 0.0

    def __init__(self, pattern, mpi=True):
        self.pattern, self.mpi = pattern, mpi

    def compare(self, sd, lg):
        a, b = _files(sd, self.pattern), _files(lg, self.pattern)
        if a != b or not a:
            yield (f"files {self.pattern} (names differ)", len(a), len(b), math.inf, 0, False)
            return
        differ = [f for f in a if open(os.path.join(sd["dir"], f)).read() !=
                  open(os.path.join(lg["dir"], f)).read()]
        yield (f"text of {len(a)} files {self.pattern}" +
               (f", first differing {differ[0]}" if differ else ""), len(a) - len(differ), len(a),
               len(differ), 0, not differ)


def stl_numbers(path):
    """The facet normals and vertices of an ASCII STL, in order."""
    out = []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w[:2] == ["facet", "normal"]:
                out += [float(x) for x in w[2:5]]
            elif w[:1] == ["vertex"]:
                out += [float(x) for x in w[1:4]]
    return out


def vtk_content(path):
    """(points, association, {field: values}) of a legacy VTK file, version 2.0 (SCALARS and
    VECTORS blocks, servodem) or 5.1 (FIELD arrays, LIGGGHTS 3.8 with VTK)."""
    words = open(path).read().split()
    k = words.index("POINTS")
    n = int(words[k + 1])
    points = [float(x) for x in words[k + 3:k + 3 + 3 * n]]
    assoc, fields = None, {}
    i = k + 3 + 3 * n
    while i < len(words):
        w = words[i]
        if w in ("CELL_DATA", "POINT_DATA"):
            assoc, count = w, int(words[i + 1])
            i += 2
        elif w == "FIELD":
            i += 3
            for _ in range(int(words[i - 1])):
                name, comps, tuples = words[i], int(words[i + 1]), int(words[i + 2])
                fields[name] = [float(x) for x in words[i + 4:i + 4 + comps * tuples]]
                i += 4 + comps * tuples
        elif w == "SCALARS":
            fields[words[i + 1]] = [float(x) for x in words[i + 6:i + 6 + count]]
            i += 6 + count
        elif w == "VECTORS":
            fields[words[i + 1]] = [float(x) for x in words[i + 3:i + 3 + 3 * count]]
            i += 3 + 3 * count
        else:
            i += 1
    return points, assoc, fields


def worst(a, b, floor):
    if len(a) != len(b):
        return math.inf
    return max((abs(x - y) / max(abs(x), abs(y), floor) for x, y in zip(a, b)), default=0.0)


class SameNumbers(Check):
    """Every file matching `pattern` in both runs: the same numbers to `rel` (relative to
    max(|a|, |b|, floor)). STL: normals and vertices. VTK: the points, the association (cell
    or point data) and each field of `fields`."""

    def __init__(self, pattern, rel, floor=1e-6, fields=(), mpi=True):
        self.pattern, self.rel, self.floor, self.fields, self.mpi = (
            pattern, rel, floor, fields, mpi)

    def compare(self, sd, lg):
        a, b = _files(sd, self.pattern), _files(lg, self.pattern)
        if a != b or not a:
            yield (f"files {self.pattern} (names differ)", len(a), len(b), math.inf, 0, False)
            return
        d, what = 0.0, ""
        for f in a:
            pa, pb = os.path.join(sd["dir"], f), os.path.join(lg["dir"], f)
            if f.endswith(".stl"):
                diffs = {"numbers": worst(stl_numbers(pa), stl_numbers(pb), self.floor)}
            else:
                (xa, sa, fa), (xb, sb, fb) = vtk_content(pa), vtk_content(pb)
                diffs = {"points": worst(xa, xb, self.floor),
                         "association": 0.0 if sa == sb else math.inf}
                for name in self.fields:
                    diffs[name] = (worst(fa[name], fb[name], self.floor)
                                   if name in fa and name in fb else math.inf)
            for k, v in diffs.items():
                if v > d or not what:
                    d, what = max(d, v), f"{f} {k}"
        yield (f"{len(a)} files {self.pattern}, worst {what}", len(a), len(b), d, self.rel,
               d <= self.rel)


CASES = [
    Case("restart_liggghts_serial", "in.continue", folder=SCENE,
         prepare=("in.gas", {}), prepare_with="liggghts", checks=continuation_checks()),
    # One file holding the two processors' atom chunks one after the other.
    Case("restart_liggghts_np2", "in.continue", folder=SCENE,
         prepare=("in.gas", {}), prepare_with="liggghts -np 2", checks=continuation_checks()),
    # The '%' form: restart.gasbase (header, groups, fixes), restart.gas0 and restart.gas1.
    Case("restart_liggghts_percent", "in.continue", folder=SCENE, vars={"file": "restart.gas%"},
         prepare=("in.gas", {"out": "restart.gas%"}), prepare_with="liggghts -np 2",
         checks=continuation_checks()),

    # ---- dump styles -------------------------------------------------------------------------
    Case("dumps_xyz_stl_mesh_vtk", "in.dumps", folder="tests/liggghts/scenes/dumps",
         checks=[Series("KinEng", rel=1e-10),
                 SameText("post/atoms*.xyz"), SameText("post/all.xyz"),
                 Files("post/ramp*.stl"), SameNumbers("post/ramp*.stl", rel=1e-6),
                 SameNumbers("post/face*.vtk", rel=1e-6, fields=("area", "v", "meshid")),
                 SameNumbers("post/interp*.vtk", rel=1e-6, fields=("area", "v", "meshid"))]),
]
