"""Compatibility cases of insert/pack: from one script both programs place the same particles
(LIGGGHTS 3.8's region generator, its Monte Carlo volume estimate, its attempt budget for a
partly filled region and its distribution split), so the dumps and the energies agree to the
printed digits while the beds settle (scenes/insert_pack). The -np 2 run draws per process:
there only the counts are statistical."""

from cases_regions import DumpRows
from checks import Case, Last, Lines, Series

SCENE = "tests/liggghts/scenes/insert_pack"

CASES = [
    # A lattice half filling one region topped up with all_in yes (counted by centres, a
    # budget divided by the fraction missing), a bidisperse volume fraction of a cylinder above
    # it (ntry_mc 20000), each every 500 steps while the beds settle for 2000 steps.
    Case("insert_pack_topup", "in.topup", folder=SCENE,
         checks=[Lines(r"^INFO: Particle insertion .*: inserted \d+", mpi=False),
                 DumpRows("first_*.dump", rel=1e-6, mpi=False),
                 DumpRows("last_*.dump", rel=1e-5, mpi=False),
                 Series("KinEng", rel=1e-6, mpi=False), Series("1", rel=1e-4, mpi=False),
                 Last("Atoms", rel=0.0, mpi=False), Last("Atoms", rel=0.05)]),
]
