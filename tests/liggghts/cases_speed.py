"""Frictionless contacts (issue 22): with tangential off and no rolling friction no model makes
a torque, and servodem adds none (the pair and wall passes skip the torque sums). The four
spheres of scenes/contact, integrated by both programs from the same state: deterministic and
few-body, so the series are compared to 1e-8 relative as in cases_contact.py; the spins
(rot, wy) must stay as set in both.
"""

from checks import Case, Last, Series

CASES = [
    Case("contact_hertz_frictionless", "in.frictionless",
         folder="tests/liggghts/scenes/frictionless", vars={"nsteps": 6000, "every": 100},
         checks=[Series("KinEng", rel=1e-8, mpi=False),
                 Series("rot", rel=1e-8, mpi=False),
                 Series("zmax", rel=1e-8, mpi=False),
                 Series("wy", rel=1e-8, floor=1e-3, mpi=False),
                 Series("cm[1]", rel=1e-8, mpi=False),
                 Series("cm[3]", rel=1e-8, mpi=False),
                 Series("KinEng", rel=1e-6),
                 Series("cm[3]", rel=1e-6),
                 Last("Atoms", rel=0.0)]),
]
