# Four 1 mm spheres and a floor: one resting on the floor, two falling onto it and onto each
# other with spin, one thrown sideways along the floor with backspin. Every pair and wall
# contact opens and closes within the first few thousand steps. Needs nothing defined.
atom_style	granular
atom_modify	map array
boundary	f f f
newton		off
communicate	single vel yes
units		si
region		box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box	1 box
neighbor	0.0002 bin
neigh_modify	delay 0
create_atoms	1 single 0 0 0.001
create_atoms	1 single 0.0012 0.0003 0.0034
create_atoms	1 single -0.0011 -0.0002 0.0036
create_atoms	1 single 0.0040 0.0010 0.00105
set		group all diameter 0.002 density 2500
velocity	all set 0 0 0
set		atom 2 vz -0.5 omegax 30 omegay -10
set		atom 3 vx 0.05 vz -0.3 omegay 40 omegaz 15
set		atom 4 vx -0.4 omegay 60
