"""Compatibility cases of regions and particle set-up: region cone/prism/plane/union/intersect,
create_atoms random, delete_atoms, velocity set/ramp/zero with sum (scenes/regions)."""

import glob
import math
import os

from checks import Case, Check, Last, Lines, Series

SCENE = "tests/liggghts/scenes/regions"


class DumpRows(Check):
    """The last file matching `pattern` (a LAMMPS text dump sorted by id) holds the same atoms:
    ids, types and coordinates equal to `rel` (relative to max(|a|, |b|, 1))."""

    def __init__(self, pattern, rel, mpi=True):
        self.pattern, self.rel, self.mpi = pattern, rel, mpi

    @staticmethod
    def rows(run, pattern):
        files = sorted(glob.glob(os.path.join(run["dir"], pattern)))
        if not files:
            return None
        with open(files[-1]) as f:
            lines = f.read().splitlines()
        start = next(k for k, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS")) + 1
        return sorted([float(w) for w in ln.split()] for ln in lines[start:] if ln.strip())

    def compare(self, sd, lg):
        a, b = self.rows(sd, self.pattern), self.rows(lg, self.pattern)
        if a is None or b is None or len(a) != len(b):
            yield (f"atoms in {self.pattern}", len(a or []), len(b or []), math.inf, 0, False)
            return
        worst = 0.0
        for ra, rb in zip(a, b):
            if len(ra) != len(rb):
                worst = math.inf
                break
            for x, y in zip(ra, rb):
                worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1.0))
        yield (f"rows of {self.pattern} ({len(a)} atoms)", len(a), len(b), worst, self.rel,
               worst <= self.rel)


CASES = [
    # 729 fixed points: group counts of 4 cones (one side out, one with lo > hi: empty), 2
    # prisms, a plane, 2 unions and 2 intersections (parts with their own side), then velocity
    # set/ramp with sum yes and units box, set from atom- and equal-style variables, velocity
    # zero angular/linear, as sums and group means printed by both to 12 digits.
    Case("regions_groups_velocity", "in.groups", folder=SCENE,
         checks=[Lines(r"atoms in group"),
                 Series("v[1]", rel=1e-9), Series("v[2]", rel=1e-9), Series("v[3]", rel=1e-9),
                 Series("nc1", rel=0.0), Series("vu", rel=1e-9), Series("vi", rel=1e-9),
                 Series("vp", rel=1e-9)]),
    # group id|type with lists, A:B and A:B:C ranges and the comparisons (!= as 3.8 reads it).
    Case("regions_group_select", "in.group_select", folder=SCENE,
         checks=[Lines(r"atoms in group")]),
    # delete_atoms region, overlap within a group, between two groups and over all, with and
    # without compress: the same counts, and the same survivors with the same ids (LIGGGHTS
    # fills each hole with its last atom and numbers in that order). Which atom of a pair
    # goes depends on the storage order, which -np 2 changes: serial only.
    Case("regions_delete_atoms", "in.delete", folder=SCENE,
         checks=[Lines(r"^Deleted \d+ atoms", mpi=False), Last("Atoms", rel=0.0, mpi=False),
                 DumpRows("survivors*.dump", rel=1e-6, mpi=False)]),
    # The same across periodic faces (pairs with a ghost: only the smaller id may go).
    Case("regions_delete_atoms_periodic", "in.delete_periodic", folder=SCENE,
         checks=[Lines(r"^Deleted \d+ atoms", mpi=False), Last("Atoms", rel=0.0, mpi=False),
                 DumpRows("survivors*.dump", rel=1e-6, mpi=False)]),
    # create_atoms random into a cone and a prism: LIGGGHTS 3.8 seeds Park-Miller with N,
    # as servodem does, so the points (and group counts over them) are the same.
    Case("regions_create_atoms_random", "in.random", folder=SCENE,
         checks=[Lines(r"atoms in group|^Created \d+ atoms"), Last("Atoms", rel=0.0),
                 Series("xc", rel=1e-9), Series("zc", rel=1e-9)]),
    # insert/pack all_in yes into a cone and a tilted prism, insert/rate/region all_in yes into
    # a union of two balls: the target counts are reached, and the particles are where asked.
    Case("regions_insert_cone_prism", "in.insert", folder=SCENE,
         checks=[Last("Atoms", rel=0.0), Lines(r"atoms in group")]),
]
