#pragma once
// `compute ID group property/atom field…`: per-particle columns of fields (0 outside the group).

#include <memory>
#include <string>
#include <vector>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputePropertyAtom : public core::Compute {
 public:
  ComputePropertyAtom(std::string id, std::uint32_t groupbit, std::vector<std::string> fields)
      : core::Compute(std::move(id), "property/atom", groupbit), fields_(std::move(fields)) {}
  int peratom_columns() const override { return static_cast<int>(fields_.size()); }
  void peratom(core::Simulation& sim, int column, std::vector<double>& out) override;

 private:
  std::vector<std::string> fields_;
};

std::unique_ptr<core::Compute> make_property_atom(ComputeArgs& a);

}  // namespace servodem::compute
