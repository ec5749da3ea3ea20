"""Contact models with their constants from the script (hooke/stiffness, hertz/stiffness),
rolling friction epsd/epsd3 and cohesion sjkr2: four spheres thrown at each other and at a
floor (scenes/contact), integrated by both programs from the same state.

Deterministic and few-body: servodem prints LIGGGHTS' serial digits (12 significant) at every
row, so the series are compared to 1e-8 relative (against at least 1e-3 rad/s on the spin
sum, which can pass through zero). With -np 2 LIGGGHTS sums the same few forces on two processors; that run
is held to 1e-6.
"""

from checks import Case, Files, Last, Lines, Series

_FOLDER = "tests/liggghts/scenes/contact"


def impact_case(name, script, folder=_FOLDER):
    """A few-body impact scene integrated by both programs from the same state: its series to
    1e-8 serial, 1e-6 with -np 2."""
    return Case(name, script, folder=folder, vars={"nsteps": 6000, "every": 100},
                checks=[Series("KinEng", rel=1e-8, mpi=False),
                        Series("rot", rel=1e-8, mpi=False),
                        Series("zmax", rel=1e-8, mpi=False),
                        Series("wy", rel=1e-8, floor=1e-3, mpi=False),
                        Series("cm[1]", rel=1e-8, mpi=False),
                        Series("cm[3]", rel=1e-8, mpi=False),
                        Series("KinEng", rel=1e-6),
                        Series("cm[3]", rel=1e-6),
                        Last("Atoms", rel=0.0)])


CASES = [
    impact_case("contact_hooke_stiffness", "in.hooke_stiffness"),
    impact_case("contact_hooke_stiffness_absolute_damping", "in.hooke_stiffness_absolute"),
    impact_case("contact_hertz_stiffness", "in.hertz_stiffness"),
    impact_case("contact_rolling_epsd", "in.epsd"),
    impact_case("contact_rolling_epsd3", "in.epsd3"),
    impact_case("contact_cohesion_sjkr2", "in.sjkr2"),
]

# shell mkdir/cd and compute_modify: the same files land in the same folders, the run agrees.
CASES.append(
    Case("shell_cd_mkdir_compute_modify", "in.shell", folder=_FOLDER,
         vars={"nsteps": 2000, "every": 100},
         checks=[Series("KinEng", rel=1e-8, mpi=False), Series("KinEng", rel=1e-6),
                 Files("post/dumps/d*.txt"), Files("post/printed.txt"),
                 Files("back.txt"), Lines(r"^(in post|back)$")]))
