"""Compatibility cases of fix property/global values read in formulas."""

from checks import Case, Lines, Series

CASES = [
    # f_ID (scalar), f_ID[i] (peratomtype) and f_ID[i][j] (peratomtypepair, matrix: row i)
    # in variables and $(...), printed before and after a run: the same lines as LIGGGHTS.
    Case("property_global_formulas", "in.property_global",
         folder="tests/liggghts/scenes/property_global", checks=[Lines(r"^property ")]),
]

from cases_thermo import FileText  # noqa: E402

CASES += [
    # fix property/atom scalar and vector: set property/atom on one particle and on a group,
    # a particle created afterwards starts with the fix's values, dumps and compute reduce
    # read f_ID / f_ID[i] and an atom variable of them: the same dump and sums as LIGGGHTS.
    Case("property_atom_values", "in.property_atom",
         folder="tests/liggghts/scenes/property_atom",
         checks=[FileText("property.dump"), Series("sum[1]", rel=0.0),
                 Series("sum[2]", rel=0.0), Series("sum[3]", rel=0.0)]),
]
