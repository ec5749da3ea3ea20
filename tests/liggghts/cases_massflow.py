"""Compatibility cases of fix massflow/mesh: counts and masses crossing a mesh face."""

from checks import Case, Series

from cases_thermo import FileText


_COLUMNS = ["once[1]", "once[2]", "once[3]", "once[4]", "multi[1]", "multi[2]", "up[2]",
            "pt[1]", "pt[2]", "pti[2]"]

CASES = [
    # 100 spheres in columns of their own (no contacts between them) fall from a data file
    # through a plane mesh, bounce on a floor and cross it again: count once, count
    # multiple, the reverse side, point_at_outlet. Deterministic: every printed count, mass
    # and rate agrees with LIGGGHTS to its 10 printed digits, and the file of counted
    # particles line for line (checked 2026-12-17).
    Case("massflow_mesh_plane", "in.massflow", folder="tests/liggghts/scenes/massflow",
         checks=[Series(c, rel=1e-9, floor=1e-12) for c in _COLUMNS] +
                [FileText("once.txt", mpi=False)]),
]
