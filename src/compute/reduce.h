#pragma once
// `compute ID group reduce sum|min|max|ave input…`: one value per input over the group; the
// inputs are per-particle fields, compute columns or atom-style variables.
// `compute ID group reduce/region region-ID mode input…`: the same over the group's particles
// whose centre is in the region (tested when the value is asked for).

#include <memory>
#include <vector>

#include "compute/compute_args.h"
#include "compute/particle_fields.h"

namespace servodem::compute {

class ComputeReduce : public core::Compute {
 public:
  enum class Mode { sum, min, max, ave };
  /// `region` (may be null: plain reduce) restricts the particles to those centred in it.
  ComputeReduce(std::string id, std::uint32_t groupbit, Mode mode,
                std::vector<PeratomSource> inputs, const core::Region* region = nullptr)
      : core::Compute(std::move(id), region ? "reduce/region" : "reduce", groupbit),
        mode_(mode),
        inputs_(std::move(inputs)),
        region_(region) {}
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
  const core::Region* region_;
  std::vector<double> scratch_;
};

std::unique_ptr<core::Compute> make_reduce(ComputeArgs& a);
std::unique_ptr<core::Compute> make_reduce_region(ComputeArgs& a);

}  // namespace servodem::compute
