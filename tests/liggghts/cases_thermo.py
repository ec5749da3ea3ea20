"""Compatibility cases of the thermo output: the text LIGGGHTS 3.8 prints, line for line."""

import os
import re

from checks import Case, Check


def thermo_text(run):
    """Every line of every thermo block (after each 'Memory usage' line, up to 'Loop time'),
    with the CPU seconds of the multi-line layout replaced by X: they are the only values two
    runs of one script cannot share."""
    lines, inside = [], False
    with open(os.path.join(run["dir"], "log.run"), errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("Memory usage per processor"):
                inside = True
                continue
            if line.startswith("Loop time"):
                inside = False
            if inside:
                lines.append(re.sub(r"CPU( +)= +[0-9.eE+-]+", r"CPU\1= X", line))
    return lines


class ThermoText(Check):
    """The thermo blocks are the same text: header names, widths, formats and digits."""

    def __init__(self, mpi=True):
        self.mpi = mpi

    def describe_tol(self):
        return "exact"

    def compare(self, sd, lg):
        a, b = thermo_text(sd), thermo_text(lg)
        first = next((k for k in range(max(len(a), len(b)))
                      if k >= len(a) or k >= len(b) or a[k] != b[k]), None)
        what = f"thermo text, {len(b)} lines"
        if first is not None:
            what += (f", line {first + 1} differs: {a[first] if first < len(a) else '-'!r}"
                     f" vs {b[first] if first < len(b) else '-'!r}")
        yield (what, len(a), len(b), 0 if first is None else 1, 0, first is None and len(a) > 0)


class FileText(Check):
    """A text file both programs write (a dump) is the same, byte for byte."""

    def __init__(self, name, mpi=True):
        self.name, self.mpi = name, mpi

    def describe_tol(self):
        return "exact"

    def compare(self, sd, lg):
        def lines(run):
            path = os.path.join(run["dir"], self.name)
            if not os.path.exists(path):
                return None
            with open(path, errors="replace") as f:
                return f.read().splitlines()
        a, b = lines(sd), lines(lg)
        if a is None or b is None:
            yield (f"file {self.name} (missing)", a is not None, b is not None, 1, 0, False)
            return
        first = next((k for k in range(max(len(a), len(b)))
                      if k >= len(a) or k >= len(b) or a[k] != b[k]), None)
        what = f"file {self.name}, {len(b)} lines"
        if first is not None:
            what += (f", line {first + 1} differs: {a[first] if first < len(a) else '-'!r}"
                     f" vs {b[first] if first < len(b) else '-'!r}")
        yield (what, len(a), len(b), 0 if first is None else 1, 0, first is None and len(a) > 0)


CASES = [
    # Four spheres falling onto a floor, printed through six runs that change the layout:
    # custom keywords with c_/v_ names longer than 8 characters, format float / N, norm yes,
    # line multi, a new thermo_style (which drops the formats), thermo_style multi; a dump
    # custom with dump_modify format. Both programs print the same text, serial and with
    # -np 2 (checked 2026-12-17).
    Case("thermo_text", "in.thermo", folder="tests/liggghts/scenes/thermo",
         checks=[ThermoText(), FileText("thermo.dump")]),
]
