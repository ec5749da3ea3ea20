"""Compatibility cases of fix property/global values read in formulas."""

from checks import Case, Lines

CASES = [
    # f_ID (scalar), f_ID[i] (peratomtype) and f_ID[i][j] (peratomtypepair, matrix: row i)
    # in variables and $(...), printed before and after a run: the same lines as LIGGGHTS.
    Case("property_global_formulas", "in.property_global",
         folder="tests/liggghts/scenes/property_global", checks=[Lines(r"^property ")]),
]
