"""The cases of the LIGGGHTS compatibility suite (compat.py runs them).

A case is a scene folder (a LIGGGHTS tutorial from Debian's liggghts-doc, copied at test time,
or a folder of this repository), the script to run unchanged in both programs, `-var` values
that shorten it where it offers them, and the comparisons with their tolerances.

How the tolerances are chosen:
- Deterministic and short (the same state integrated by both, before chaos separates them):
  relative 1e-6 on printed values; the two programs sum forces in different orders, so the
  last digits of a 10-digit print may differ, nothing more.
- insert/pack draws LIGGGHTS' own positions: a serial tutorial built on it runs the same
  particles in both programs, equal to 1e-6 until chaos (round-off doubling every few hundred
  steps in a dense bed) separates them; each such tutorial checks its early phase so (serial
  only) and, after it, counts within 3 %, kinetic energy in the active phase (a mean over
  many thermo rows) within 5 % and the same number of dump files, as for insert/stream, whose
  positions are still servodem's own.
- MPI (-np 2): LIGGGHTS inserts per processor and sums in another order; exact-digit checks
  are compared with the serial run only (mpi=False).
- A statistical check (`spread=True`, the default for means) allows at least twice what
  LIGGGHTS' own serial and MPI runs differ by on the same script: they are two random draws
  of the same bed (e.g. the servo compaction's settling energy differs by 6 % between them),
  and servodem's draw is a third.
"""

import glob
import importlib
import os

from checks import Case, FirstStep, Files, Last, Lines, Mean, Series  # noqa: F401


CASES = [
    # ---- LIGGGHTS 3.8 tutorials (liggghts-doc), unchanged --------------------------------
    # Packing: the inserted count and the dumps agree, the kinetic energy to 1e-6 before the
    # particles grow (the same particles inserted). LIGGGHTS does not rebuild its neighbour
    # lists when particles grow, so pairs that grow into contact unlisted meet at the next
    # rebuild already deeply overlapped and spring apart: its mean KinEng over steps 1..50000
    # is 0.0050 (serial), 0.0027 (-np 2). servodem rebuilds after a quarter skin of growth
    # (fix adapt): 0.00102, where LIGGGHTS made to rebuild every step (neigh_modify delay 0
    # every 1 check no) gives 0.00100: a LIGGGHTS artefact, not a servodem error. The second
    # case compares the growth phase with that LIGGGHTS.
    Case("tutorial_packing", "in.packing", tutorial="packing",
         checks=[Series("KinEng", rel=1e-6, steps=(0, 6000), mpi=False),
                 Last("Atoms", rel=0.03, spread=True), Files("post/packing_[0-9]*.vtk")]),
    Case("tutorial_packing_growth", "in.packing", tutorial="packing", mpi=False,
         liggghts_edits=[("neigh_modify\tdelay 0", "neigh_modify\tdelay 0 every 1 check no")],
         # (Rebuilding every step changes which separated pairs keep their history: the two
         # part earlier, by step 6000.)
         checks=[Mean("KinEng", rel=0.05, steps=(1, 50000))]),
    Case("tutorial_meshGran", "in.meshGran", tutorial="meshGran",
         checks=[Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/meshGran_[0-9]*.vtk"), Files("post/dump*.stl")]),
    Case("tutorial_movingMeshGran", "in.movingMeshGran", tutorial="movingMeshGran",
         checks=[Series("KinEng", rel=1e-6, steps=(0, 8000), mpi=False),
                 Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/movingMesh_[0-9]*.vtk"), Files("post/dump*.stl")]),
    Case("tutorial_conveyor", "in.conveyor", tutorial="conveyor",
         checks=[Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/conveyor_[0-9]*.vtk")]),
    Case("tutorial_insert_stream", "in.insert_stream", tutorial="insert_stream",
         checks=[Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/stream_[0-9]*.vtk")]),
    Case("tutorial_insert_stream_reset_timestep", "in.insert_stream_reset_timestep",
         tutorial="insert_stream", before=["in.insert_stream"],
         checks=[Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/stream_[0-9]*.vtk")]),
    Case("tutorial_cohesion", "in.cohesion", tutorial="cohesion",
         checks=[Series("KinEng", rel=1e-6, steps=(0, 10000), mpi=False),
                 Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/cohesion_[0-9]*.vtk")]),
    Case("tutorial_noCohesion", "in.noCohesion", tutorial="cohesion",
         checks=[Series("KinEng", rel=1e-6, steps=(0, 8000), mpi=False),
                 Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/noCohesion_[0-9]*.vtk")]),
    Case("tutorial_newModels", "in.newModels", tutorial="contactModels",
         checks=[Series("KinEng", rel=1e-6, steps=(0, 5000), mpi=False),
                 Last("Atoms", rel=0.03, spread=True), Mean("KinEng", rel=0.05),
                 Files("post/newModels_[0-9]*.vtk")]),

    # ---- deterministic scenes: both programs start from one bed made by servodem ---------
    # servodem and LIGGGHTS integrate the same state to round-off (contact history kept until
    # the next rebuild, the mesh trigger one step late): 1e-12 up to step 3000, growing to
    # ~1e-8 by 4000 as round-off does in a dense bed. Checked to 1e-8 through the first
    # contact (step 2300) and past it; the settled state by means.
    Case("servo_plate", "in.servo_plate", folder="tests/liggghts/scenes/servo_plate",
         prepare=("in.bed", {}), vars={"nservo": 8000},
         checks=[Series("KinEng", rel=1e-8, steps=(0, 3000), mpi=False),
                 Series("servo[3]", rel=1e-8, floor=1e-3, steps=(0, 3000), mpi=False),
                 Series("servo[9]", rel=1e-8, steps=(0, 3000), mpi=False),
                 FirstStep("servo[3]", 0.0, tol_steps=100),
                 Mean("servo[9]", rel=0.002, steps=(6000, 8000)),
                 Mean("servo[3]", rel=0.01, steps=(6000, 8000))]),

    # Materials outside LIGGGHTS' default range, allowed by its top-level commands: 27
    # spheres stacked and thrown at a floor, integrated by both to the last printed digit.
    Case("glass_beads_hard_particles", "in.glass", folder="tests/liggghts/scenes/impacts",
         vars={"nsteps": 60000, "every": 250},
         checks=[Series("KinEng", rel=1e-9, mpi=False), Series("zmax", rel=1e-9, mpi=False),
                 Series("cm[3]", rel=1e-9, mpi=False), Series("cm[1]", rel=1e-9, floor=1e-6),
                 Series("KinEng", rel=1e-6, steps=(0, 30000)), Last("Atoms", rel=0.0)]),
    Case("soft_spheres_soft_particles", "in.soft", folder="tests/liggghts/scenes/impacts",
         vars={"nsteps": 20000, "every": 250},
         checks=[Series("KinEng", rel=1e-9, floor=1e-12, mpi=False),
                 Series("zmax", rel=1e-9, mpi=False),
                 Series("KinEng", rel=1e-6, floor=1e-9, steps=(0, 10000)),
                 Last("Atoms", rel=0.0)]),

    # ---- this repository's examples, shortened with -var ---------------------------------
    Case("example_script_language", "in.loops", folder="examples/script_language",
         checks=[Lines(r"^(included|step \d|immediate|single)")]),
    Case("example_servo_staged", "in.servo_staged", folder="examples/servo_staged",
         vars={"nsettle": 6000, "nstage": 3000},
         checks=[Last("Atoms", rel=0.0), Mean("KinEng", rel=0.05, steps=(1, 6001))]),
    # With its measurement stage (steps 12001..14001 here): coordination, the bed's mean
    # stress from stress/atom and the plate's pressure, and the contact files.
    Case("example_servo_compaction", "in.servo_compaction", folder="examples/servo_compaction",
         vars={"nsettle": 6000, "nservo": 6000},
         checks=[Last("Atoms", rel=0.0), Mean("KinEng", rel=0.05, steps=(1, 6001)),
                 Mean("zave", rel=0.02, steps=(12001, 14001)),
                 Mean("pbed", rel=0.03, steps=(12001, 14001)),
                 # Not the block's first row: there LIGGGHTS prints twice the servo force.
                 Mean("pplate", rel=0.01, steps=(12002, 14001)),
                 Files("post/contacts_*.local"), Files("post/chains_*.vtk")]),
]

# Each area of commands keeps its cases in a file of its own (cases_regions.py, …) with a
# CASES list of the same form; they follow this table in the order of their file names.
for _path in sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases_*.py"))):
    CASES += importlib.import_module(os.path.basename(_path)[:-3]).CASES
