// `change_box group x|y|z final lo hi|delta dlo dhi|scale f|volume … boundary … set remap
// [units box]` for servodem's orthogonal boxes, as LIGGGHTS 3.8 applies it: the operations
// in order, each on the box left by the one before; positions change only at `remap`.

#include <fmt/format.h>
#include <cmath>
#include <vector>

#include "fix/fix_args.h"
#include "interp/sim_session.h"
#include "util/error.h"

namespace servodem::interp {

namespace {

struct BoxOperation {
  enum class Kind { size, boundary, set, remap } kind = Kind::size;
  enum class Flavor { final, delta, scale } flavor = Flavor::final;
  int dim = 0;
  double a = 0, b = 0;  ///< final: lo, hi [m]; delta: dlo, dhi [m]; scale: factor [-]
  int volume_dim1 = -1, volume_dim2 = -1;  ///< sides that keep the volume after this one
  std::array<std::array<core::BoundaryStyle, 2>, 3> boundary{};
};

// Rescales the volume-keeping sides about their middles so the box has `old_volume` [m^3].
void keep_volume(core::Box& box, int dim1, int dim2, double old_volume) {
  double new_volume = box.hi[0] - box.lo[0];
  new_volume *= box.hi[1] - box.lo[1];
  new_volume *= box.hi[2] - box.lo[2];
  const double scale = old_volume / new_volume;
  const double f = dim2 < 0 ? scale : std::sqrt(scale);
  for (int d : {dim1, dim2}) {
    if (d < 0) continue;
    const double mid = 0.5 * (box.lo[d] + box.hi[d]);
    double delta = box.lo[d] - mid;
    box.lo[d] = mid + f * delta;
    delta = box.hi[d] - mid;
    box.hi[d] = mid + f * delta;
  }
}

}  // namespace

void SimulationSession::cmd_change_box(Command& c) {
  require_box(c);
  script::ArgReader& args = c.args;
  const std::uint32_t groupbit = fix::group_bit_or_error(sim_, args.next("a group ID"), args);
  std::vector<BoxOperation> ops;
  while (!args.done()) {
    const std::string& word = args.peek().text;
    if (word == "x" || word == "y" || word == "z") {
      args.next("a dimension");
      const int dim = word[0] - 'x';
      const std::string flavor =
          args.choice("a change_box style", {"final", "delta", "scale", "volume"});
      if (flavor == "volume") {
        // Keeps the volume the previous size operation changed (LAMMPS' vdim1/vdim2).
        if (ops.empty() || ops.back().kind != BoxOperation::Kind::size || ops.back().dim == dim ||
            ops.back().volume_dim2 >= 0)
          args.fail(args.previous(),
                    "change_box volume used incorrectly: it must follow an x, y or z operation "
                    "on another dimension (at most two volume sides per operation)");
        (ops.back().volume_dim1 >= 0 ? ops.back().volume_dim2 : ops.back().volume_dim1) = dim;
        continue;
      }
      BoxOperation op;
      op.dim = dim;
      if (flavor == "final") {
        op.flavor = BoxOperation::Flavor::final;
        op.a = args.number("the new lo bound [m]");
        op.b = args.number("the new hi bound [m]");
      } else if (flavor == "delta") {
        op.flavor = BoxOperation::Flavor::delta;
        op.a = args.number("the change of the lo bound [m]");
        op.b = args.number("the change of the hi bound [m]");
      } else {
        op.flavor = BoxOperation::Flavor::scale;
        op.a = args.number("the scale factor");
      }
      ops.push_back(op);
    } else if (word == "xy" || word == "xz" || word == "yz" || word == "triclinic") {
      args.fail(args.peek(), fmt::format("cannot change box tilt factors for orthogonal box: "
                                         "servodem's boxes are orthogonal ('{}')",
                                         word));
    } else if (word == "ortho") {
      args.next("ortho");  // the box is orthogonal already
    } else if (word == "boundary") {
      args.next("boundary");
      BoxOperation op;
      op.kind = BoxOperation::Kind::boundary;
      op.boundary = read_boundary(args);
      ops.push_back(op);
    } else if (word == "set" || word == "remap") {
      args.next("an operation");
      BoxOperation op;
      op.kind = word == "set" ? BoxOperation::Kind::set : BoxOperation::Kind::remap;
      ops.push_back(op);
    } else {
      break;
    }
  }
  if (ops.empty())
    args.fail_expected("a change_box operation (x, y, z, boundary, ortho, set or remap)");
  while (!args.done()) {
    args.choice("a change_box keyword", {"units"});
    if (args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
      args.fail(args.previous(), "servodem has no lattice: use 'units box' (the default)");
  }
  args.expect_end();
  core::Box& box = sim_.box;
  core::Particles& p = sim_.particles;
  console_.to_screen("Changing box ...\n");
  // The box the next `remap` maps from: as it is now, shrink-wrapped to the particles.
  sim_.update_shrink_wrap();
  Vec3 saved_lo = box.lo, saved_len = box.lengths();
  const auto print_box = [&] {
    console_.to_both(fmt::format("  orthogonal box = ({:g} {:g} {:g}) to ({:g} {:g} {:g})\n",
                                 box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z));
  };
  for (const BoxOperation& op : ops) {
    switch (op.kind) {
      case BoxOperation::Kind::size: {
        const double volume = box.volume();
        const int d = op.dim;
        if (op.flavor == BoxOperation::Flavor::final) {
          box.lo[d] = op.a;
          box.hi[d] = op.b;
        } else if (op.flavor == BoxOperation::Flavor::delta) {
          box.lo[d] += op.a;
          box.hi[d] += op.b;
        } else {
          const double mid = 0.5 * (box.lo[d] + box.hi[d]);
          double delta = box.lo[d] - mid;
          box.lo[d] = mid + op.a * delta;
          delta = box.hi[d] - mid;
          box.hi[d] = mid + op.a * delta;
        }
        if (op.volume_dim1 >= 0) keep_volume(box, op.volume_dim1, op.volume_dim2, volume);
        for (int k = 0; k < 3; ++k)
          if (!(box.hi[k] > box.lo[k]))
            c.args.fail(c.name, fmt::format("change_box: the box's {} side would be {} m, not "
                                            "positive",
                                            char('x' + k), box.hi[k] - box.lo[k]));
        box.initial_lo = box.lo;  // the new minimum of 'm' sides, as LIGGGHTS resets it
        box.initial_hi = box.hi;
        print_box();
        break;
      }
      case BoxOperation::Kind::boundary:
        box.boundary = op.boundary;
        // A side no longer periodic forgets how often particles crossed it.
        for (int d = 0; d < 3; ++d)
          if (!box.periodic(d))
            for (std::size_t i = 0; i < p.size(); ++i) p.image[i][d] = 0;
        box.initial_lo = box.lo;
        box.initial_hi = box.hi;
        break;
      case BoxOperation::Kind::set:
        saved_lo = box.lo;
        saved_len = box.lengths();
        break;
      case BoxOperation::Kind::remap: {
        const Vec3 inv{1.0 / saved_len.x, 1.0 / saved_len.y, 1.0 / saved_len.z};
        const Vec3 len = box.lengths();
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (!(p.mask[i] & groupbit)) continue;
          for (int d = 0; d < 3; ++d)
            p.x[i][d] = len[d] * (inv[d] * (p.x[i][d] - saved_lo[d])) + box.lo[d];
        }
        saved_lo = box.lo;
        saved_len = len;
        break;
      }
    }
  }
  sim_.update_shrink_wrap();
  // Back into the periodic box however far it moved, counting the crossings.
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      if (!box.periodic(d)) continue;
      const double len = box.length(d);
      while (p.x[i][d] < box.lo[d]) {
        p.x[i][d] += len;
        p.image[i][d] -= 1;
      }
      while (p.x[i][d] >= box.hi[d]) {
        p.x[i][d] -= len;
        p.image[i][d] += 1;
      }
    }
  // Positions and the box moved under the neighbour list: the next run builds afresh.
  sim_.neighbor.x_at_build.clear();
  sim_.request_rebuild();
}

}  // namespace servodem::interp
