"""Frictionless contacts (issue 22): with tangential off and no rolling friction no model makes
a torque, and servodem adds none (the pair and wall passes skip the torque sums). The four
spheres of scenes/contact, integrated by both programs from the same state: deterministic and
few-body, so the series are compared to 1e-8 relative as in cases_contact.py; the spins
(rot, wy) must stay as set in both.
"""

from cases_contact import impact_case

CASES = [
    impact_case("contact_hertz_frictionless", "in.frictionless",
                folder="tests/liggghts/scenes/frictionless"),
]
