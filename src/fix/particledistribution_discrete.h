#pragma once
// `fix ID group particledistribution/discrete SEED N T1 W1 … TN WN` (and `/numberbased`): a
// mix of particle templates by mass fraction (or number fraction), larger particles first.

#include <cstdint>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "fix/random_park.h"

namespace servodem::fix {

/// One template of the mix, copied from its particletemplate/sphere fix.
struct DistributionEntry {
  std::string template_id;
  int type = 1;
  double radius = 0;            ///< [m]
  double density = 0;           ///< [kg/m^3]
  double mass = 0;              ///< [kg]
  double volume = 0;            ///< [m^3]
  double weight = 0;            ///< normalised weight as given (mass or number fraction) [-]
  double fraction = 0;          ///< number fraction [-]
  std::size_t given_index = 0;  ///< position on the command line (LIGGGHTS' template order)
};

struct DistributionParams {
  std::int64_t seed = 0;
  bool number_based = false;
  /// Sorted by radius, largest first (the insertion order).
  std::vector<DistributionEntry> entries;
};

DistributionParams parse_particledistribution_discrete(FixArgs& a, bool number_based);

/// Number fractions from the weights (mass fractions unless number_based); entries sorted
/// largest first. Exposed for unit tests.
void finish_distribution(DistributionParams& p);

class ParticleDistributionDiscrete : public core::Fix {
 public:
  ParticleDistributionDiscrete(std::string fix_id, std::uint32_t group_bit, DistributionParams p);
  const std::vector<DistributionEntry>& entries() const { return params_.entries; }
  std::int64_t seed() const { return params_.seed; }
  double max_radius() const;   ///< [m]
  double mean_mass() const;    ///< number-weighted [kg]
  double mean_volume() const;  ///< number-weighted [m^3]
  /// Splits `n` new particles among the entries as LIGGGHTS 3.8 does: each template gets the
  /// whole part of n times its number fraction, and each particle left over goes to a template
  /// drawn with the probability of its fractional part (this fix's generator, seeded with its
  /// seed). `done` (one per entry) adds up what each got.
  std::vector<std::int64_t> split(std::int64_t n, std::vector<std::int64_t>& done);
  /// The generator's state travels in restart files, so a continued run splits as the
  /// uninterrupted one.
  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;
  /// Checks the template types against the box's type count (setup error otherwise).
  void check_types(const core::Simulation& sim, const std::string& user) const;

 private:
  DistributionParams params_;
  RandomPark rng_;
};

std::unique_ptr<core::Fix> make_particledistribution_discrete(FixArgs& a);
std::unique_ptr<core::Fix> make_particledistribution_discrete_numberbased(FixArgs& a);

}  // namespace servodem::fix
