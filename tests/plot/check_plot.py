"""servodem-plot looks each thermo block's columns up by name (blocks of one log differ)."""
import importlib.machinery
import importlib.util
import math
import os
import sys
import tempfile

tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "plot",
                    "servodem-plot")
loader = importlib.machinery.SourceFileLoader("servodem_plot", tool)
spec = importlib.util.spec_from_loader("servodem_plot", loader)
plot = importlib.util.module_from_spec(spec)
loader.exec_module(plot)

log = """servodem 0.1.0
Memory usage per processor = 0.1 Mbytes
    Step    Atoms         KinEng           zmax
       0      100            1.0           0.5
      10      100            2.0           0.4
Loop time of 0.1 on 1 procs for 10 steps with 100 atoms
Memory usage per processor = 0.1 Mbytes
    Step    Atoms           zmax       servo[3]         KinEng
      10      100            0.4            7.0            2.0
      20      100            0.3            8.0            3.0
Loop time of 0.1 on 1 procs for 10 steps with 100 atoms
"""
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "log.servodem")
    with open(path, "w") as f:
        f.write(log)
    blocks = plot.read_blocks(path)
    assert [h[3] for h, _ in blocks] == ["zmax", "servo[3]"], blocks
    # KinEng is column 3 in the first block and 5 in the second: both rows read KinEng.
    rows = plot.gather(blocks, ["Step", "KinEng", "f_servo[3]"])
    assert [r[:2] for r in rows] == [[0, 1.0], [10, 2.0], [10, 2.0], [20, 3.0]], rows
    # servo[3] exists in the second block only: NaN (a gap) in the first.
    assert math.isnan(rows[0][2]) and math.isnan(rows[1][2]) and rows[3][2] == 8.0, rows
    try:
        plot.gather(blocks, ["Step", "nope"])
    except SystemExit as e:
        assert "no column 'nope' in any block" in str(e), e
    else:
        raise AssertionError("a column no block has must stop the tool")
    # Every plot has a title, both axes labelled and its legend below the data.
    class Args:
        file, columns, title, xlabel, ylabel, logy, size = path, ["KinEng"], None, None, None, \
            False, "900,600"
    script = plot.gnuplot_script(Args(), blocks, "Step", "out.png", "rows.dat")
    for line in ["set title 'KinEng against Step (log.servodem)' noenhanced",
                 "set xlabel 'Step' noenhanced", "set ylabel 'KinEng' noenhanced",
                 "set key below noenhanced"]:
        assert line in script.splitlines(), (line, script)
    Args.title, Args.ylabel = "energy", "kinetic energy [J]"
    script = plot.gnuplot_script(Args(), blocks, "Step", "out.png", "rows.dat")
    assert "set title 'energy' noenhanced" in script, script
    assert "set ylabel 'kinetic energy [J]' noenhanced" in script, script
print("servodem-plot: per-block columns, titles and labels ok")
sys.exit(0)
