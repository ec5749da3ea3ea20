# Soft glass-like spheres for the hertz cases (E 50 MPa).
fix		m1 all property/global youngsModulus peratomtype 5e7
fix		m2 all property/global poissonsRatio peratomtype 0.3
fix		m3 all property/global coefficientRestitution peratomtypepair 1 0.7
fix		m4 all property/global coefficientFriction peratomtypepair 1 0.4
