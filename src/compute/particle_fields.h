#pragma once
// The per-particle fields scripts name (`x`, `vx`, `radius`, …) in compute property/atom and
// reduce, dumps and atom formulas: one table, read by index.

#include <functional>
#include <string>
#include <vector>

#include "core/simulation.h"

namespace servodem::compute {

/// Fills `out` with one value per local particle (out.size() becomes particles.size()).
using PeratomSource = std::function<void(core::Simulation&, std::vector<double>&)>;

/// Per-particle field names usable in property/atom, reduce, dumps and atom formulas.
const std::vector<std::string>& particle_field_names();
/// The value of a per-particle field for local index i; false if `field` is not one.
bool particle_field(const core::Simulation& sim, const std::string& field, std::size_t i,
                    double& out);
/// A fast accessor for a field (nullptr if unknown).
std::function<double(const core::Simulation&, std::size_t)> particle_field_accessor(
    const std::string& field);
/// Whether a field is written as an integer (id, type, image flags).
bool is_integer_field(const std::string& name);
/// Every particle's value of `field` (precondition: it is one of particle_field_names()).
PeratomSource field_source(const std::string& field);

}  // namespace servodem::compute
