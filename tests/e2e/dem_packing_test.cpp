// A monodisperse bed (2000 spheres, r = 2 mm, e 0.4, μ 0.5, hertz with history) poured by
// insert/pack into a box periodic in x and y and settled on a zplane wall: the packing fraction
// of the bulk (centres three diameters from the wall and from the free surface) lies in the
// range real poured beds show, 0.56–0.64.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

TEST_CASE("settled monodisperse bed: bulk packing fraction in 0.56-0.64") {
  e2e::TempDir dir;
  dir.write("in.bed", R"(atom_style granular
atom_modify map array
boundary p p f
newton off
units si
region domain block 0 0.05 0 0.05 0 0.16 units box
create_box 1 domain
neighbor 0.001 bin
neigh_modify delay 0
)" + scenes::contact_block() +
                          R"(timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.002
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
region insreg block 0 0.05 0 0.05 0.002 0.15 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd maxattempt 200 insert_every once &
    overlapcheck yes all_in yes vel constant 0 0 -1 region insreg particles_in_region 2000
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo 2000
thermo_modify lost ignore norm no
run 25000
write_data bed.data
)");
  const auto r = e2e::run(dir, {"-in", "in.bed"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const double ke_end = blocks[0].rows.back()[2];
  const auto f = scenes::parse_data(dir.read("bed.data"));
  REQUIRE(f.atoms.size() == 2000);
  const double d = 0.004;
  std::vector<double> z;
  double m_total = 0;
  for (const auto& s : f.atoms) {
    z.push_back(s.x[2]);
    m_total += scenes::sphere_mass(s);
  }
  std::sort(z.begin(), z.end());
  // Settled: kinetic energy far below the potential energy of one diameter of height.
  CHECK(ke_end < 1e-3 * m_total * 9.81 * d);
  const double surface = z[static_cast<std::size_t>(0.98 * static_cast<double>(z.size()))];
  const double z_lo = 3 * d, z_hi = surface - 3 * d;
  REQUIRE(z_hi > z_lo + 2 * d);
  double solid = 0;
  for (const auto& s : f.atoms)
    if (s.x[2] >= z_lo && s.x[2] < z_hi) solid += M_PI / 6.0 * s.d * s.d * s.d;
  const double phi = solid / (0.05 * 0.05 * (z_hi - z_lo));
  MESSAGE("bulk packing fraction ", phi, " between z = ", z_lo, " and ", z_hi, " m");
  CHECK(phi > 0.56);
  CHECK(phi < 0.64);
}
