"""Compatibility cases of the fixes that constrain or integrate particles (freeze, setforce,
addforce, viscous, nve, nve/limit, move): small deterministic scenes of tests/liggghts/scenes/
fixes, six spheres from create_atoms single, gravity and a floor, which both programs integrate
to the last printed digit (servodem and LIGGGHTS 3.8 agree bit for bit on them serially; the
MPI run sums in another order, so it is held to 1e-6 before the first contacts only)."""

import os
import re

from checks import Case, Check, Series


class Said(Check):
    """Both logs have a line matching `pattern` (a warning: LIGGGHTS appends its source line)."""

    def __init__(self, pattern, mpi=True):
        self.pattern, self.mpi = re.compile(pattern), mpi

    def describe_tol(self):
        return "-"

    def compare(self, sd, lg):
        def count(run):
            with open(os.path.join(run["dir"], "log.run"), errors="replace") as f:
                return sum(1 for ln in f if self.pattern.search(ln))
        a, b = count(sd), count(lg)
        yield (f"lines /{self.pattern.pattern}/", a, b, 0 if (a > 0) == (b > 0) else 1, 0,
               a > 0 and b > 0)

FOLDER = "tests/liggghts/scenes/fixes"

CASES = [
    # freeze (a sphere lands on a frozen one at step ~2800: the contact's effective mass is the
    # moving sphere's), setforce with NULL, equal- and atom-style variables and a region,
    # addforce constant and variable with its energy, viscous with a type scaled.
    Case("fixes_constrain", "in.constrain", folder=FOLDER,
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False)
                 for c in ("KinEng", "cm[1]", "cm[3]", "c2", "fr[3]", "sf[1]", "sf[2]", "sf[3]",
                           "af", "af[3]", "av", "av[1]")]
         + [Series("KinEng", rel=1e-6, floor=1e-12, steps=(0, 2600))]),
    # nve (spin kept), nve/limit absolute and radius_ratio with their capped-kick counts.
    Case("fixes_integrators", "in.integrators", folder=FOLDER,
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False)
                 for c in ("KinEng", "rot", "cm[1]", "cm[3]", "c2")]
         + [Series("lim", rel=0.0, mpi=False), Series("rat", rel=0.0, mpi=False),
            Series("KinEng", rel=1e-6, floor=1e-12, steps=(0, 2000))]),
    Case("fixes_freeze_drift", "in.freeze_drift", folder=FOLDER, mpi=False,
         checks=[Series(c, rel=1e-9, floor=1e-12) for c in ("KinEng", "cm[1]", "cm[3]", "fr[3]")]),
    # thermo_modify norm yes: the fixes' global values are extensive, as in LIGGGHTS (divided
    # by the atom count), nve/limit's count included.
    Case("fixes_constrain_norm", "in.constrain", folder=FOLDER, vars={"norm": "yes"}, mpi=False,
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False)
                 for c in ("KinEng", "fr[3]", "sf[3]", "af", "af[3]", "av")]),
    Case("fixes_integrators_norm", "in.integrators", folder=FOLDER, vars={"norm": "yes"}, mpi=False,
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False) for c in ("KinEng", "lim", "rat")]),
    # move linear (z NULL: gravity and the floor), wiggle, rotate (its sphere also in
    # nve/sphere's group: both act, and both programs warn), variable; contacts with the
    # nve/sphere spheres they push.
    Case("fixes_move", "in.move", folder=FOLDER,
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False)
                 for c in ("KinEng", "rot", "cm[1]", "cm[2]", "cm[3]", "c2")]
         + [Series("KinEng", rel=1e-6, floor=1e-12, steps=(0, 1000)),
            Said(r"WARNING: One or more atoms are time integrated more than once")]),
    # in.move continued from a restart file at step 3000 (in.move_first writes it): fix move
    # takes its definition step and origins from the file in both programs, and both continue
    # exactly (LIGGGHTS' continued rows are also its uninterrupted in.move's, digit for digit).
    Case("fixes_move_restart", "in.move_second", folder=FOLDER, before=["in.move_first"],
         checks=[Series(c, rel=1e-9, floor=1e-12, mpi=False)
                 for c in ("KinEng", "rot", "cm[1]", "cm[2]", "cm[3]", "c2")]
         + [Series("KinEng", rel=1e-6, floor=1e-12, steps=(3000, 3000))]),
]
