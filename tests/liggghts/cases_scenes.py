"""Whole scripted scenes of the kind users write (issue #17): each runs unchanged in both programs.

Random insertion makes the two beds different draws of one distribution, so they are compared
by counts and by means over the settled part of the run (spread: at least twice what LIGGGHTS'
own serial and MPI runs differ by).
"""

from checks import Case, Files, Last, Lines, Mean, Series

CASES = [
    # Hard spheres (E 5 GPa, `hard_particles yes`) fed by insert/rate/region, pressed by a servo
    # plate to 40 N: the plate's force and height once the servo has settled (steps 200000 on).
    Case("scene_pressing_plate", "in.pressing_plate", folder="tests/liggghts/scenes/pressing_plate",
         # LIGGGHTS with -np 2 inserts per processor and feeds fewer (369 of 400 once).
         # Serial, both place the same particles (LIGGGHTS' draws): the feed phase equal.
         checks=[Lines(r"^INFO: Particle insertion .*: inserted \d+", mpi=False),
                 Series("KinEng", rel=1e-6, steps=(0, 20000), mpi=False),
                 Last("Atoms", rel=0.0, mpi=False), Last("Atoms", rel=0.01, spread=True),
                 Mean("servo[3]", rel=0.03, steps=(200000, 210000)),
                 Mean("servo[9]", rel=0.003, steps=(200000, 210000))]),

    # A uniaxial compaction in a cell of six servo walls (one wall/gran fix, n_meshes 6; PI
    # control on five), the poured bed trimmed by delete_atoms, STL files with comment lines,
    # and the measurement lines of such a script (contact/atom, stress/atom reduced to the
    # bed's sum of sigma_zz V, pair/gran/local written by dump local and local/gran/vtk): the
    # walls' forces and positions, the coordination and the bed stress once the walls hold
    # their targets (steps 30000 on), and the same contact files.
    Case("scene_six_wall", "in.six_wall", folder="tests/liggghts/scenes/six_wall",
         checks=[Last("Atoms", rel=0.01, spread=True),
                 Mean("szhi[3]", rel=0.03, steps=(30000, 37000)),
                 # The top wall's height: one bed's draw. Both programs start from the same
                 # poured bed now, which chaos (1e-8 at step 2500, 1e-4 at 3000) turns into
                 # two draws; over three insertion seeds servodem 0.024647/0.024167/0.024144 m,
                 # LIGGGHTS 0.024489/0.024210/0.024218 m (-np 2: 0.024498): pairs 0.2-0.6 %
                 # apart, beds 2 % apart.
                 Mean("szhi[9]", rel=0.01, steps=(30000, 37000)),
                 Mean("szlo[3]", rel=0.03, steps=(30000, 37000)),
                 Mean("sxlo[1]", rel=0.03, steps=(30000, 37000)),
                 Mean("sxhi[1]", rel=0.03, steps=(30000, 37000)),
                 Mean("sylo[2]", rel=0.03, steps=(30000, 37000)),
                 Mean("syhi[2]", rel=0.03, steps=(30000, 37000)),
                 Mean("sxlo[7]", rel=0.003, steps=(30000, 37000)),
                 Mean("zave", rel=0.02, steps=(30000, 37000)),
                 Mean("szz", rel=0.03, steps=(30000, 37000)),
                 Files("post/chains_*.vtk"), Files("post/contacts_*.local")]),
]
