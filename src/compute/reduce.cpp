#include "compute/reduce.h"

#include <fmt/format.h>
#include <algorithm>
#include <limits>

#include "core/lookup.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::compute {

double ComputeReduce::reduce(core::Simulation& sim, std::size_t input) {
  inputs_[input](sim, scratch_);
  const core::Particles& p = sim.particles;
  double acc = 0;
  std::size_t count = 0;
  if (mode_ == Mode::min) acc = std::numeric_limits<double>::max();
  if (mode_ == Mode::max) acc = -std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size() && i < scratch_.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    if (region_ && !region_->inside(p.x[i])) continue;
    const double v = scratch_[i];
    switch (mode_) {
      case Mode::sum:
      case Mode::ave:
        acc += v;
        break;
      case Mode::min:
        acc = std::min(acc, v);
        break;
      case Mode::max:
        acc = std::max(acc, v);
        break;
    }
    ++count;
  }
  if (count == 0) return 0.0;
  return mode_ == Mode::ave ? acc / static_cast<double>(count) : acc;
}

namespace {

std::unique_ptr<core::Compute> reduce_over(ComputeArgs& a, const core::Region* region) {
  script::ArgReader& args = a.args;
  const std::string mode = args.choice("a reduce mode", {"sum", "min", "max", "ave"});
  const ComputeReduce::Mode m = mode == "sum"   ? ComputeReduce::Mode::sum
                                : mode == "min" ? ComputeReduce::Mode::min
                                : mode == "max" ? ComputeReduce::Mode::max
                                                : ComputeReduce::Mode::ave;
  std::vector<PeratomSource> inputs;
  while (!args.done()) {
    const script::Word& w = args.next("a per-particle input");
    const PeratomInput in = classify_peratom_input(w.text);
    if (in.kind == PeratomInput::Kind::field) {
      inputs.push_back(field_source(in.name));
    } else if (in.kind == PeratomInput::Kind::variable) {
      inputs.push_back(variable_source(a.variables, in.name, w.span));
    } else if (in.kind == PeratomInput::Kind::compute) {
      if (!in.well_formed) args.fail(w, fmt::format("bad compute reference '{}'", w.text));
      const int column = in.index == 0 ? 0 : in.index - 1;
      core::Compute* src = a.sim.find_compute(in.name);
      if (!src || src->peratom_columns() <= column)
        args.fail(w, fmt::format("compute '{}' does not exist or has no per-particle column {}",
                                 in.name, column + 1));
      inputs.push_back([src, column](core::Simulation& s, std::vector<double>& out) {
        src->peratom(s, column, out);
      });
    } else if (in.kind == PeratomInput::Kind::fix) {
      // f_ID / f_ID[i] of a fix with per-particle values (fix property/atom), looked up when
      // filled: the fix may be redefined after this compute.
      if (!in.well_formed) args.fail(w, fmt::format("bad fix reference '{}'", w.text));
      const int column = in.index == 0 ? 0 : in.index - 1;
      core::Fix* src = a.sim.find_fix(in.name);
      if (!src || src->peratom_columns() <= column)
        args.fail(w, fmt::format("fix '{}' does not exist or has no per-particle column {}",
                                 in.name, column + 1));
      const std::string fid = in.name;
      const std::string cid = a.id;
      inputs.push_back([fid, cid, column](core::Simulation& s, std::vector<double>& out) {
        core::Fix* f = s.find_fix(fid);
        if (!f || f->peratom_columns() <= column)
          setup_error(fmt::format("compute {} reduce: fix '{}' no longer exists or lost column {}",
                                  cid, fid, column + 1));
        f->peratom(s, column, out);
      });
    } else {
      args.fail(w, fmt::format("expected a per-particle field, c_ID, f_ID or v_name, got '{}'{}",
                               w.text, did_you_mean(w.text, particle_field_names())));
    }
  }
  if (inputs.empty()) args.fail_expected("a per-particle input");
  return std::make_unique<ComputeReduce>(a.id, a.groupbit, m, std::move(inputs), region);
}

}  // namespace

std::unique_ptr<core::Compute> make_reduce(ComputeArgs& a) { return reduce_over(a, nullptr); }

std::unique_ptr<core::Compute> make_reduce_region(ComputeArgs& a) {
  const script::Word& w = a.args.next("a region ID");
  const core::Region& region = core::region_or_error(
      a.sim, w.text, w.span, fmt::format("region '{}' does not exist", w.text));
  return reduce_over(a, &region);
}

}  // namespace servodem::compute
