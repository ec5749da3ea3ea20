#pragma once
// `compute ID group pair/gran/local [keywords…]` and `… wall/gran/local [keywords…]`: one row
// per touching contact, evaluated again at output time (core/contact_report.h), as LIGGGHTS 3.8
// lays them out. Keywords pos vel id force force_normal force_tangential torque history
// contactArea delta heatFlux; none given means pos vel id force torque history contactArea.
// The columns follow that keyword order whatever order the script lists them in:
//   pairs: pos x_i x_j (6), vel v_i v_j (6), id id_i id_j periodic (3), force on i (3),
//          force_normal / force_tangential on i (3 each), torque on i (3), history (the
//          model's history values), contactArea π/4·… of the two spheres (1), delta (1) [SI];
//   walls: pos contact point, x_i (6), vel wall at the contact, v_i (6), id mesh index,
//          triangle id, particle id (3), force on i (3), …, contactArea π(r² - d²) (1),
//          delta r - d (1), with d the centre-to-contact distance [m].
// wall/gran/local reports the last mesh wall/gran fix defined before it. The same wall_gran_local
// style shares this class (one row layout, one flag).

#include <memory>
#include <vector>

#include "compute/compute_args.h"

namespace servodem::compute {

/// Where each group of columns starts in a row (0-based; -1 when not written).
struct GranLocalOffsets {
  int pos = -1, vel = -1, id = -1, force = -1, force_normal = -1, force_tangential = -1,
      torque = -1, history = -1, contact_area = -1, delta = -1;
};

/// Which groups of columns a local compute writes (LIGGGHTS' keyword flags).
struct GranLocalParams {
  bool wall = false;  ///< wall/gran/local
  bool pos = true, vel = true, id = true, force = true, force_normal = false,
       force_tangential = false, torque = true, history = true, contact_area = true, delta = false;
  int history_size = 0;  ///< doubles of history per contact (the model's)
  std::string wall_fix;  ///< wall/gran/local: the mesh wall's fix ID
  /// Columns per row.
  int columns() const;
  /// The first column of each group.
  GranLocalOffsets offsets() const;
};

class ComputeGranLocal : public core::Compute {
 public:
  ComputeGranLocal(std::string id, std::uint32_t groupbit, GranLocalParams params)
      : core::Compute(std::move(id), params.wall ? "wall/gran/local" : "pair/gran/local", groupbit),
        params_(std::move(params)) {}
  void init(core::Simulation& sim) override;
  int local_columns() const override { return params_.columns(); }
  /// The rows of this step: evaluated at the first request of each step, kept for the others.
  const std::vector<double>& local_rows(core::Simulation& sim) override;
  const GranLocalParams& params() const { return params_; }

 private:
  void add_pair(const core::Simulation& sim, const core::PairContactReport& c);
  void add_wall(const core::Simulation& sim, const core::WallContactReport& c);
  GranLocalParams params_;
  std::vector<double> rows_;
  std::int64_t rows_step_ = -1;  // step the rows belong to (-1: none)
  std::size_t rows_particles_ = 0;
};

/// Reads the keywords of pair/gran/local or wall/gran/local (`wall` selects the style).
GranLocalParams parse_gran_local(ComputeArgs& a, bool wall);
std::unique_ptr<core::Compute> make_pair_gran_local(ComputeArgs& a);

}  // namespace servodem::compute
