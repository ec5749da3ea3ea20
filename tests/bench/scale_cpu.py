#!/usr/bin/env python3
# CPU-time cost per particle-step of the dem_bench settling bed at several sizes, robust to a
# shared CPU: (CPU(run 10 + run 620) - CPU(run 10 + run 20)) / (600 N), so setup and reading
# are cancelled and every size runs the same 600 steps from the same physical state.
#   python3 tests/bench/scale_cpu.py build/release/src/app/servodem 10000,1000000,10000
# Writes its scenes under /tmp/scale_bed_<N>. Prints ns CPU per particle-step and peak memory.
import math, os, subprocess, sys, resource
binary = os.path.abspath(sys.argv[1])
sizes = [int(s) for s in sys.argv[2].split(',')]
def write(n, steps, d):
    os.makedirs(d, exist_ok=True)
    r=0.0025; dd=2*r; sp=0.999*dd
    side=math.ceil((n/2)**(1/3)); nx=ny=side; nz=(n+nx*ny-1)//(nx*ny)
    lx=nx*sp+0.5*r; ly=ny*sp+0.5*r; lz=2.0*nz*sp
    if not os.path.exists(f'{d}/bed.data'):
      with open(f'{d}/bed.data','w') as f:
        f.write(f"bench bed\n\n{n} atoms\n1 atom types\n\n0 {lx!r} xlo xhi\n0 {ly!r} ylo yhi\n0 {lz!r} zlo zhi\n\nAtoms\n\n")
        i=0; out=[]
        for k in range(nz):
            for j in range(ny):
                for ii in range(nx):
                    if i>=n: break
                    i+=1
                    out.append(f"{i} 1 {dd!r} 2500 {r+ii*sp!r} {r+j*sp!r} {r+k*sp!r}\n")
        f.write(''.join(out))
    walls = ''.join(f"fix {nm} all wall/gran model hertz tangential history primitive type 1 {pl} {pos!r}\n"
                    for nm, pl, pos in [('xw1','xplane',0.0),('xw2','xplane',lx),('yw1','yplane',0.0),('yw2','yplane',ly),('zw1','zplane',0.0)])
    with open(f'{d}/in.{steps}','w') as f:
        f.write(f"""atom_style granular
atom_modify map array
boundary f f f
newton off
units si
read_data bed.data
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
{walls}fix integr all nve/sphere
thermo_style custom step atoms ke
thermo_modify lost ignore norm no
thermo 1000
run 10
run {steps}
""")
def cpu(d, steps):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, '-in', f'in.{steps}', '-log', f'log.{steps}', '-screen', 'none'], cwd=d, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    peak = 0
    for line in open(f'{d}/log.{steps}'):
        if line.startswith('Peak memory'): peak = line.strip()
    return (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime), peak
for n in sizes:
    s1, s2 = 20, 620
    d = f'/tmp/scale_bed_{n}'
    write(n, s1, d); write(n, s2, d)
    c1, _ = cpu(d, s1); c2, peak = cpu(d, s2)
    print(f"N={n} steps {s2-s1}: {1e9*(c2-c1)/((s2-s1)*n):.1f} ns CPU per particle-step; {peak}", flush=True)
