# A few 1 mm spheres (two atom types) in a small box with a floor, Hertz contacts with
# tangential history, gravity; each script adds the fixes it compares. Positions are chosen so
# that spheres hit the floor and one another within the first steps of the run.
atom_style	granular
atom_modify	map array
boundary	f f f
newton		off
communicate	single vel yes
units		si
region		box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box	2 box
neighbor	0.0002 bin
neigh_modify	delay 0
create_atoms	1 single 0.0 0.0 0.001
create_atoms	1 single 0.0004 0.0 0.0031
create_atoms	2 single 0.005 0.0 0.003
create_atoms	2 single -0.005 0.002 0.004
create_atoms	1 single 0.0 -0.005 0.006
create_atoms	2 single 0.003 0.005 0.0012
set		group all diameter 0.002 density 2500
include		physics.inc
