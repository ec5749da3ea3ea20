"""Whole scripted scenes of the kind users write (issue #17): each runs unchanged in both programs.

Random insertion makes the two beds different draws of one distribution, so they are compared
by counts and by means over the settled part of the run (spread: at least twice what LIGGGHTS'
own serial and MPI runs differ by).
"""

from checks import Case, Last, Mean

CASES = [
    # Hard spheres (E 5 GPa, `hard_particles yes`) fed by insert/rate/region, pressed by a servo
    # plate to 40 N: the plate's force and height once the servo has settled (steps 200000 on).
    Case("scene_pressing_plate", "in.pressing_plate", folder="tests/liggghts/scenes/pressing_plate",
         # LIGGGHTS with -np 2 inserts per processor and feeds fewer (369 of 400 once).
         checks=[Last("Atoms", rel=0.0, mpi=False), Last("Atoms", rel=0.01, spread=True),
                 Mean("servo[3]", rel=0.03, steps=(200000, 210000)),
                 Mean("servo[9]", rel=0.003, steps=(200000, 210000))]),
]
