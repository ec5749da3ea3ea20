#pragma once
// The compute styles: `ke`, `erotate/sphere`, `property/atom`, `reduce`. Each parses its
// words into a params struct; the per-particle inputs of `reduce` are resolved once per run.

#include <functional>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "script/args.h"

namespace servodem::compute {

/// Per-particle field names usable in property/atom, reduce, dumps and atom formulas.
const std::vector<std::string>& particle_field_names();
/// The value of a per-particle field for local index i; false if `field` is not one.
bool particle_field(const core::Simulation& sim, const std::string& field, std::size_t i,
                    double& out);
/// A fast accessor for a field (nullptr if unknown).
std::function<double(const core::Simulation&, std::size_t)> particle_field_accessor(
    const std::string& field);

class ComputeKe : public core::Compute {
 public:
  using core::Compute::Compute;
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< ½ Σ m v² over the group [J]
  bool extensive() const override { return true; }
};

class ComputeErotateSphere : public core::Compute {
 public:
  using core::Compute::Compute;
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< ½ Σ (2/5) m r² ω² over the group [J]
  bool extensive() const override { return true; }
};

class ComputePropertyAtom : public core::Compute {
 public:
  ComputePropertyAtom(std::string id, std::uint32_t groupbit, std::vector<std::string> fields)
      : core::Compute(std::move(id), "property/atom", groupbit), fields_(std::move(fields)) {}
  int peratom_columns() const override { return static_cast<int>(fields_.size()); }
  void peratom(core::Simulation& sim, int column, std::vector<double>& out) override;

 private:
  std::vector<std::string> fields_;
};

/// One input of `compute reduce`: a field, c_ID[i] or v_name, read per particle.
using PeratomSource = std::function<void(core::Simulation&, std::vector<double>&)>;

class ComputeReduce : public core::Compute {
 public:
  enum class Mode { sum, min, max, ave };
  ComputeReduce(std::string id, std::uint32_t groupbit, Mode mode,
                std::vector<PeratomSource> inputs)
      : core::Compute(std::move(id), "reduce", groupbit), mode_(mode), inputs_(std::move(inputs)) {}
  bool has_scalar() const override { return inputs_.size() == 1; }
  double scalar(core::Simulation& sim) override { return reduce(sim, 0); }
  int vector_size() const override {
    return inputs_.size() > 1 ? static_cast<int>(inputs_.size()) : 0;
  }
  double vector(core::Simulation& sim, int i) override {
    return reduce(sim, static_cast<std::size_t>(i));
  }
  bool extensive() const override { return mode_ == Mode::sum; }

 private:
  double reduce(core::Simulation& sim, std::size_t input);
  Mode mode_;
  std::vector<PeratomSource> inputs_;
  std::vector<double> scratch_;
};

}  // namespace servodem::compute
