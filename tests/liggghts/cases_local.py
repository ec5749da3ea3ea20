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


_FOLDER = "tests/liggghts/scenes/local_contacts"

CASES = [
    Case("local_contacts", "in.local", folder=_FOLDER, prepare=("in.bed", {}),
         checks=[Series("nc", rel=1e-6), Series("KinEng", rel=1e-6, mpi=False)] +
                [LocalDump(f"post/pairs_{s}.txt", rel=0.0) for s in (0, 100, 200)] +
                [LocalDump(f"post/pairs_{s}.txt", norm_of=(3, 4, 5)) for s in (0, 100, 200)] +
                [LocalDump(f"post/walls_{s}.txt", rel=0.0) for s in (0, 100, 200)] +
                [LocalDump(f"post/walls_{s}.txt", norm_of=(3, 4, 5)) for s in (0, 100, 200)]),
]
