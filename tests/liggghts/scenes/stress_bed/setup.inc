# The settled bed of in.bed, read by both programs.
atom_style	granular
atom_modify	map array
boundary	f f f
newton		off
communicate	single vel yes
units		si
read_data	bed.data
neighbor	0.0005 bin
neigh_modify	delay 0
include		materials.inc
fix		integr all nve/sphere
