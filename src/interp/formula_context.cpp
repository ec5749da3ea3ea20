// The formula context: what `${...}`, `v_` and `if` formulas read from the simulation (thermo
// keywords, c_/f_ references, per-particle values, group functions, ramp()).

#include "interp/formula_context.h"

#include <fmt/format.h>
#include <algorithm>
#include <functional>
#include <type_traits>

#include "compute/particle_fields.h"
#include "core/lookup.h"
#include "fix/property_global.h"
#include "io/thermo.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

namespace {

class FormulaContext : public script::ExpressionContext {
 public:
  explicit FormulaContext(core::Simulation& sim) : sim_(sim) {}

  std::optional<double> thermo_keyword(std::string_view name, const SourceSpan&) override {
    return io::thermo_keyword_value(sim_, std::string(name));
  }
  double compute_value(std::string_view id, int index, const SourceSpan& where) override {
    return global_value(sim_.find_compute(std::string(id)), "compute", id, index, where);
  }
  double fix_value(std::string_view id, int index, const SourceSpan& where) override {
    core::Fix* f = sim_.find_fix(std::string(id));
    if (f && sim_.step % f->global_freq() != 0)
      script_error(where, fmt::format("fix '{}' in a variable is not computed at a compatible "
                                      "time: its output is valid every {} steps, this is step {}",
                                      id, f->global_freq(), sim_.step));
    if (const auto* p = dynamic_cast<const fix::PropertyGlobal*>(f); p && is_matrix(*p))
      script_error(where, fmt::format("fix '{}' holds a matrix: give f_{}[i][j] (LIGGGHTS: "
                                      "mismatched fix in variable formula)",
                                      id, id));
    return global_value(f, "fix", id, index, where);
  }
  // f_ID[i][j] of a property/global matrix (matrix, peratomtypepair): row i, column j, as
  // LIGGGHTS 3.8 reads them in formulas.
  double fix_array_value(std::string_view id, int row, int column,
                         const SourceSpan& where) override {
    core::Fix* f = sim_.find_fix(std::string(id));
    if (!f) script_error(where, fmt::format("unknown fix ID '{}'", id));
    const auto* p = dynamic_cast<const fix::PropertyGlobal*>(f);
    if (!p || !is_matrix(*p))
      script_error(where, fmt::format("fix '{}' has no global array: f_{}[i][j] needs a "
                                      "property/global matrix or peratomtypepair",
                                      id, id));
    const core::GlobalProperty& g = p->property();
    const int columns = std::max(g.columns, 1);
    const int rows = static_cast<int>(g.values.size()) / columns;
    if (row > rows || column > columns)
      script_error(where, fmt::format("fix '{}' array is accessed out of range ([{}][{}] of "
                                      "{} x {})",
                                      id, row, column, rows, columns));
    return g.values[static_cast<std::size_t>((row - 1) * columns + (column - 1))];
  }
  double atom_value_by_id(std::string_view field, long long id, const SourceSpan& where) override {
    const std::int64_t i = sim_.particles.index_of(id);
    if (i < 0) script_error(where, fmt::format("there is no particle with id {}", id));
    double v = 0;
    if (!compute::particle_field(sim_, std::string(field), static_cast<std::size_t>(i), v))
      script_error(where, fmt::format("unknown per-particle field '{}'{}", field,
                                      did_you_mean(field, compute::particle_field_names())));
    return v;
  }
  int resolve_atom_field(std::string_view field, const SourceSpan&) override {
    if (!compute::particle_field_accessor(std::string(field))) return -1;
    columns_.emplace_back();
    compute::field_source(std::string(field))(sim_, columns_.back());
    return static_cast<int>(columns_.size() - 1);
  }
  int resolve_atom_compute(std::string_view id, int column, const SourceSpan& where) override {
    core::Compute* c = sim_.find_compute(std::string(id));
    if (!c) script_error(where, fmt::format("unknown compute ID '{}'", id));
    if (c->peratom_columns() == 0) return -1;
    const int col = column == 0 ? 0 : column - 1;
    if (col >= c->peratom_columns())
      script_error(where, fmt::format("compute '{}' has {} per-particle column(s), not {}", id,
                                      c->peratom_columns(), column));
    columns_.emplace_back();
    c->peratom(sim_, col, columns_.back());
    return static_cast<int>(columns_.size() - 1);
  }
  int resolve_atom_fix(std::string_view id, int column, const SourceSpan& where) override {
    core::Fix* f = sim_.find_fix(std::string(id));
    if (!f || f->peratom_columns() == 0) return -1;
    const int col = column == 0 ? 0 : column - 1;
    if (col >= f->peratom_columns() || (column == 0 && f->peratom_columns() > 1))
      script_error(where, fmt::format("fix '{}' has {} per-particle column(s), not {}", id,
                                      f->peratom_columns(), column));
    columns_.emplace_back();
    f->peratom(sim_, col, columns_.back());
    return static_cast<int>(columns_.size() - 1);
  }
  // A handle is a column of per-particle values, filled when the formula is bound.
  double atom_value(int handle, std::size_t index) override {
    return columns_[static_cast<std::size_t>(handle)][index];
  }
  std::size_t atom_count() override {
    // A new atom-style evaluation starts: drop handles of the previous one.
    columns_.clear();
    return sim_.particles.size();
  }
  double group_value(const script::GroupQuery& q, const SourceSpan& where) override {
    const std::uint32_t bit = sim_.groups.bit(q.group);
    if (!bit)
      script_error(where, fmt::format("unknown group '{}' in {}(){}", q.group, q.function,
                                      did_you_mean(q.group, sim_.groups.names())));
    const core::Region* region = nullptr;
    if (!q.region.empty())
      region = &core::region_or_error(
          sim_, q.region, where, fmt::format("unknown region '{}' in {}()", q.region, q.function));
    const core::Particles& p = sim_.particles;
    const int dim = q.detail.empty() ? 0 : q.detail[0] - 'x';
    const bool lowest = q.detail.size() == 4 && q.detail.compare(1, 3, "min") == 0;
    // Resolved once, not per particle.
    enum class Kind { count, mass, xcm, vcm, fcm, ke, bound };
    const std::string& f = q.function;
    const Kind kind = f == "count"  ? Kind::count
                      : f == "mass" ? Kind::mass
                      : f == "xcm"  ? Kind::xcm
                      : f == "vcm"  ? Kind::vcm
                      : f == "fcm"  ? Kind::fcm
                      : f == "ke"   ? Kind::ke
                                    : Kind::bound;
    // Sums in particle order, as thermo's: the same digits every run.
    double count = 0, mass = 0, weighted = 0, sum = 0;
    // An empty group's bound is ±1e20, as LAMMPS' group bounds start.
    double bound = lowest ? 1e20 : -1e20;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!(p.mask[i] & bit) || (region && !region->inside(p.x[i]))) continue;
      count += 1;
      mass += p.mass[i];
      switch (kind) {
        case Kind::xcm:  // unwrapped across periodic boundaries
          weighted += p.mass[i] * (p.x[i][dim] + p.image[i][dim] * sim_.box.length(dim));
          break;
        case Kind::vcm:
          weighted += p.mass[i] * p.v[i][dim];
          break;
        case Kind::fcm:
          sum += p.f[i][dim];
          break;
        case Kind::ke:
          sum += p.mass[i] * norm2(p.v[i]);
          break;
        case Kind::bound:
          bound = lowest ? std::min(bound, p.x[i][dim]) : std::max(bound, p.x[i][dim]);
          break;
        case Kind::count:
        case Kind::mass:
          break;
      }
    }
    switch (kind) {
      case Kind::count:
        return count;
      case Kind::mass:
        return mass;
      case Kind::xcm:
      case Kind::vcm:
        return mass > 0 ? weighted / mass : 0.0;
      case Kind::fcm:
        return sum;
      case Kind::ke:
        return 0.5 * sum;
      case Kind::bound:
        break;
    }
    return bound;
  }
  double ramp_fraction(const SourceSpan& where) override {
    if (!sim_.running) script_error(where, "ramp() can only be used during a run");
    const double span = static_cast<double>(sim_.ramp_end - sim_.ramp_begin);
    return span > 0 ? static_cast<double>(sim_.step - sim_.ramp_begin) / span : 0.0;
  }

 private:
  // c_ID / f_ID: the scalar; c_ID[i] / f_ID[i]: the i-th (1-based) vector element.
  template <class Source>
  double global_value(Source* source, std::string_view kind, std::string_view id, int index,
                      const SourceSpan& where) {
    if (!source) script_error(where, fmt::format("unknown {} ID '{}'", kind, id));
    if (index == 0) {
      if (!source->has_scalar())
        script_error(where, fmt::format("{} '{}' does not compute a scalar", kind, id));
      return source->scalar(sim_);
    }
    if (index > source->vector_size()) {
      std::string hint;
      if constexpr (std::is_same_v<Source, core::Fix>) hint = source->vector_hint();
      script_error(where,
                   fmt::format("{} '{}' vector is accessed out of range ([{}] of {}){}", kind, id,
                               index, source->vector_size(), hint.empty() ? "" : "; " + hint));
    }
    if constexpr (std::is_same_v<Source, core::Fix>)
      if (source->is_extension_column(index - 1))
        sim_.console.extension_note(fmt::format("f_ID[13..16] of {}", source->style), where);
    return source->vector(sim_, index - 1);
  }

  static bool is_matrix(const fix::PropertyGlobal& p) {
    const std::string& s = p.property().style;
    return s == "matrix" || s == "peratomtypepair" || s == "atomtypepair";
  }

  core::Simulation& sim_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace

std::unique_ptr<script::ExpressionContext> make_formula_context(core::Simulation& sim) {
  return std::make_unique<FormulaContext>(sim);
}

}  // namespace servodem::interp
