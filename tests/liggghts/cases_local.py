"""Contact output: compute contact/atom, pair/gran/local, wall/gran/local and dump local.

Both programs start from one bed (in.bed, made once by servodem) on a floor mesh of 32
coplanar triangles and report its contacts for 200 steps. Deterministic: the two integrate
the same state to round-off, so counts match exactly and force sums to 1e-6. The dumped
forces are the contacts evaluated again at output time with the end-of-step velocities (not
the forces applied during the step); a sphere whose contact lies across an edge between two
coplanar triangles is one row, as in LIGGGHTS. Reporting the contacts with the velocities of
the force pass instead (the half-step ones) moves the pair sum at step 0 by 7.4e-4, so the
1e-6 check tells the two rules apart.
"""

import math
import os
import re

from checks import Case, Check, Series


def read_dump_local(path):
    """The rows of a dump local snapshot: [[float, ...], ...] (no file: None)."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        lines = f.read().splitlines()
    count = int(lines[lines.index("ITEM: NUMBER OF ENTRIES") + 1])
    start = next(k for k, ln in enumerate(lines) if ln.startswith("ITEM: ENTRIES")) + 1
    rows = [[float(w) for w in ln.split()] for ln in lines[start:start + count]]
    if len(rows) != count:
        raise ValueError(f"{path}: {len(rows)} rows for {count} entries")
    return rows


class LocalDump(Check):
    """A figure of one dump local snapshot: the number of entries (`norm_of=None`), or the sum
    over entries of the length of the vector in three columns (0-based `norm_of`), relative."""

    def __init__(self, file, norm_of=None, rel=1e-6, mpi=True):
        self.file, self.norm_of, self.rel, self.mpi = file, norm_of, rel, mpi
        self.floor = 1e-300

    def value(self, run):
        rows = read_dump_local(os.path.join(run["dir"], self.file))
        if rows is None:
            return math.nan
        if self.norm_of is None:
            return float(len(rows))
        a, b, c = self.norm_of
        return sum(math.sqrt(r[a] ** 2 + r[b] ** 2 + r[c] ** 2) for r in rows)

    def compare(self, sd, lg):
        a, b = self.value(sd), self.value(lg)
        d = abs(a - b) / max(abs(a), abs(b), self.floor) if not (math.isnan(a) or math.isnan(b)) \
            else math.inf
        what = f"entries of {self.file}" if self.norm_of is None else \
            f"sum |columns {self.norm_of}| of {self.file}"
        yield (what, a, b, d, self.rel, d <= self.rel and a > 0)


def read_vtk_fields(path):
    """A legacy VTK file as (its layout, {section or field name: [values]}): the layout keeps
    every header line and the number of values on every data line (None: no file)."""
    if not os.path.exists(path):
        return None
    layout, values, current = [], {}, None
    with open(path) as f:
        for line in f.read().split("\n"):
            w = line.split()
            numeric = bool(w) and all(re.fullmatch(r"[-+0-9.eE]+", x) for x in w)
            if numeric:
                values.setdefault(current, []).extend(float(x) for x in w)
                layout.append(len(w))
            else:
                layout.append(line)
                if w:
                    current = w[0]
    return layout, values


class ForceChains(Check):
    """dump local/gran/vtk of pairs: the same layout line by line (headers, values per line)
    and, contact by contact (matched by the two ids, in any order), the same end points,
    |force_normal| and delta, relative."""

    def __init__(self, file, rel=1e-6, mpi=True):
        self.file, self.rel, self.mpi = file, rel, mpi

    def contacts(self, values):
        out = {}
        for k in range(len(values["id1"])):
            key = tuple(sorted((values["id1"][k], values["id2"][k])))
            p = values["POINTS"][6 * k:6 * k + 6]
            ends = sorted([tuple(p[:3]), tuple(p[3:])])
            fn = math.sqrt(sum(x * x for x in values["force_normal"][3 * k:3 * k + 3]))
            out[key] = list(ends[0]) + list(ends[1]) + [fn, values["delta"][k]]
        return out

    def compare(self, sd, lg):
        a = read_vtk_fields(os.path.join(sd["dir"], self.file))
        b = read_vtk_fields(os.path.join(lg["dir"], self.file))
        if a is None or b is None:
            yield (f"{self.file} (missing)", math.nan, math.nan, math.inf, self.rel, False)
            return
        same_layout = a[0] == b[0]
        ca, cb = self.contacts(a[1]), self.contacts(b[1])
        worst = 0.0 if ca.keys() == cb.keys() else math.inf
        for key in ca.keys() & cb.keys():
            for x, y in zip(ca[key], cb[key]):
                scale = max(abs(x), abs(y))
                if scale > 1e-12:  # positions print 6 digits; skip round-off zeros
                    worst = max(worst, abs(x - y) / scale)
        yield (f"{self.file}: layout {'same' if same_layout else 'differs'}, contacts",
               len(ca), len(cb), worst, self.rel, same_layout and worst <= self.rel and ca)


_FOLDER = "tests/liggghts/scenes/local_contacts"

CASES = [
    Case("local_contacts", "in.local", folder=_FOLDER, prepare=("in.bed", {}),
         checks=[Series("nc", rel=1e-6), Series("KinEng", rel=1e-6, mpi=False)] +
                [LocalDump(f"post/pairs_{s}.txt", rel=0.0) for s in (0, 100, 200)] +
                [LocalDump(f"post/pairs_{s}.txt", norm_of=(3, 4, 5)) for s in (0, 100, 200)] +
                [LocalDump(f"post/walls_{s}.txt", rel=0.0) for s in (0, 100, 200)] +
                [LocalDump(f"post/walls_{s}.txt", norm_of=(3, 4, 5)) for s in (0, 100, 200)] +
                [ForceChains(f"post/chains_{s}.vtk") for s in (0, 100, 200)]),
]
