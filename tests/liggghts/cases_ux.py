"""dump mesh/vtk to a .vtp name: both programs write VTK XML PolyData, compared as data.

LIGGGHTS 3.8 (built with VTK) writes the points as Float32 and adds Range attributes and
InformationKey elements; servodem writes Float64 and no extras. What must agree: the piece's
point and polygon counts, the points (to Float32 precision), the polygon connectivity, and each
array's values and where it sits (CellData for `output face`, PointData for `output
interpolate`)."""

import glob
import math
import os
import xml.etree.ElementTree as ET

from checks import Case, Check, Series


def vtp_content(path):
    """(counts, points, connectivity, {name: (association, values)}) of a PolyData file."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")

    def numbers(element):
        return [float(x) for x in (element.text or "").split()] if element is not None else []

    counts = (piece.get("NumberOfPoints"), piece.get("NumberOfPolys"))
    points = numbers(piece.find("Points/DataArray"))
    connectivity = numbers(piece.find("Polys/DataArray[@Name='connectivity']"))
    arrays = {}
    for assoc in ("PointData", "CellData"):
        for a in piece.findall(assoc + "/DataArray"):
            arrays[a.get("Name")] = (assoc, numbers(a))
    return counts, points, connectivity, arrays


def worst(a, b, floor):
    if len(a) != len(b):
        return math.inf
    return max((abs(x - y) / max(abs(x), abs(y), floor) for x, y in zip(a, b)), default=0.0)


class SameVtp(Check):
    """Every .vtp file matching `pattern` in both runs: the same counts, connectivity and array
    associations exactly, the points to Float32 resolution and the arrays `fields` to `rel`."""

    def __init__(self, pattern, rel, floor=1e-6, fields=(), mpi=True):
        self.pattern, self.rel, self.floor, self.fields, self.mpi = (
            pattern, rel, floor, fields, mpi)

    def compare(self, sd, lg):
        def names(run):
            return sorted(os.path.relpath(p, run["dir"])
                          for p in glob.glob(os.path.join(run["dir"], self.pattern)))
        a, b = names(sd), names(lg)
        if a != b or not a:
            yield (f"files {self.pattern} (names differ)", len(a), len(b), math.inf, 0, False)
            return
        # Two rows: the points (Float32 in LIGGGHTS) and everything else at `rel`.
        worst_of = {"points": (0.0, ""), "data": (0.0, "")}
        for f in a:
            ca, xa, ka, fa = vtp_content(os.path.join(sd["dir"], f))
            cb, xb, kb, fb = vtp_content(os.path.join(lg["dir"], f))
            diffs = {"counts": 0.0 if ca == cb else math.inf,
                     "connectivity": 0.0 if ka == kb else math.inf}
            for name in self.fields:
                same_place = name in fa and name in fb and fa[name][0] == fb[name][0]
                diffs[name] = worst(fa[name][1], fb[name][1], self.floor) if same_place \
                    else math.inf
            for row, items in (("points", {"points": worst(xa, xb, self.floor)}),
                               ("data", diffs)):
                for k, v in items.items():
                    if v > worst_of[row][0] or not worst_of[row][1]:
                        worst_of[row] = (max(worst_of[row][0], v), f"{f} {k}")
        for row, tol in (("points", FLOAT32), ("data", self.rel)):
            d, what = worst_of[row]
            yield (f"{len(a)} files {self.pattern} {row}, worst {what}", len(a), len(b), d, tol,
                   d <= tol)


FLOAT32 = 1.2e-7  # relative resolution of a Float32 (2^-23)
FIELDS = ("area", "v", "meshid", "normal_stress_average", "shear_stress_average")

CASES = [
    Case("dumps_mesh_vtp", "in.dumps_vtp", folder="tests/liggghts/scenes/dumps_vtp",
         checks=[Series("KinEng", rel=1e-10),
                 SameVtp("post/face*.vtp", rel=1e-6, fields=FIELDS),
                 SameVtp("post/interp*.vtp", rel=1e-6, fields=FIELDS)]),
    # Spheres at rest on a plate: the stress arrays carry their weight (3.9 Pa on one triangle).
    Case("dumps_mesh_vtp_stress", "in.stress_vtp", folder="tests/liggghts/scenes/dumps_vtp",
         checks=[Series("KinEng", rel=1e-8, floor=1e-12),
                 SameVtp("post/stress*.vtp", rel=1e-8, floor=1e-9,
                         fields=("area", "normal_stress_average", "shear_stress_average",
                                 "stress"))]),
]
