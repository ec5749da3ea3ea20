// The style commands: pair_style, pair_coeff, fix, unfix, fix_modify, compute, compute_modify,
// uncompute.

#include <fmt/format.h>

#include "core/lookup.h"
#include "fix/mesh_surface.h"
#include "fix/wall_gran.h"
#include "interp/sim_session.h"
#include "pair/pair_styles.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

void SimulationSession::cmd_pair_style(Command& c) {
  const pair::PairFactory& make = script::read_style(c.args, "a pair style", "pair", pair_styles_,
                                                     pair::liggghts_only_pair_styles());
  std::unique_ptr<core::PairStyle> p = make(c.args);
  if (!p) {  // pair_style none
    sim_.pair.reset();
    return;
  }
  p->defined_at = c.name.span;
  sim_.pair = std::move(p);
  sim_.request_rebuild();
}

void SimulationSession::cmd_pair_coeff(Command& c) {
  if (!sim_.pair) c.args.fail(c.name, "pair_coeff before pair_style");
  for (int k = 0; k < 2; ++k) {
    const script::Word& w = c.args.next("an atom type or range (*, n*, *n, m*n)");
    bool ok = !w.text.empty();
    for (char ch : w.text) ok = ok && (std::isdigit(static_cast<unsigned char>(ch)) || ch == '*');
    if (!ok) c.args.fail(w, fmt::format("expected an atom type or range, got '{}'", w.text));
  }
  if (!c.args.done())
    c.args.fail(c.args.peek(),
                "incorrect args for pair coefficients: pair gran takes no coefficients (use "
                "'pair_coeff * *')");
}

void SimulationSession::cmd_fix(Command& c) {
  require_box(c);
  const script::Word& id = c.args.next("a fix ID");
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t groupbit = fix::group_bit_or_error(sim_, group, c.args);
  const script::Word& style = c.args.next("a fix style");
  auto it = fix_styles_.find(style.text);
  if (it == fix_styles_.end())
    script::unknown_style(style, fmt::format("unknown fix style '{}'", style.text), "fix",
                          script::style_names(fix_styles_), fix::liggghts_only_fix_styles());
  // Redefining an ID replaces the old fix in place (LIGGGHTS); a different style is allowed
  // too, except that restart state only goes to the same style.
  std::size_t position = sim_.fixes.size();
  for (std::size_t k = 0; k < sim_.fixes.size(); ++k)
    if (sim_.fixes[k]->id == id.text) position = k;
  std::unique_ptr<core::Fix> old;
  if (position < sim_.fixes.size()) old = std::move(sim_.fixes[position]);
  sim_.fixes.erase(
      sim_.fixes.begin() + static_cast<std::ptrdiff_t>(std::min(position, sim_.fixes.size())),
      sim_.fixes.begin() +
          static_cast<std::ptrdiff_t>(std::min(position + (old ? 1 : 0), sim_.fixes.size())));
  old.reset();
  fix::FixArgs args{
      sim_,        id.text,
      group.text,  groupbit,
      style,       c.args,
      c.name.span, [this](const script::Word& w) { return interp_.substitute_word(w); }};
  std::unique_ptr<core::Fix> f = it->second(args);
  f->defined_at = c.name.span;
  if (pending_restart_) claim_restart_state(*f);
  sim_.fixes.insert(
      sim_.fixes.begin() + static_cast<std::ptrdiff_t>(std::min(position, sim_.fixes.size())),
      std::move(f));
  sim_.request_rebuild();
}

void SimulationSession::cmd_unfix(Command& c) {
  const script::Word& id = c.args.next("a fix ID");
  c.args.expect_end();
  core::fix_or_error(sim_, id.text, id.span,
                     fmt::format("could not find fix ID '{}' to delete", id.text));
  for (std::size_t k = 0; k < sim_.fixes.size(); ++k) {
    if (sim_.fixes[k]->id != id.text) continue;
    if (auto* m = dynamic_cast<fix::MeshSurface*>(sim_.fixes[k].get())) {
      for (const auto& f : sim_.fixes)
        if (f->id == m->used_by_wall)
          c.args.fail(
              id, fmt::format(
                      "cannot unfix mesh '{}' while fix {} wall/gran uses it; unfix the wall first",
                      id.text, f->id));
    }
    if (auto* w = dynamic_cast<fix::WallGran*>(sim_.fixes[k].get()))
      for (const auto& mid : w->params().mesh_ids)
        if (auto* m = dynamic_cast<fix::MeshSurface*>(sim_.find_fix(mid))) m->used_by_wall.clear();
    sim_.fixes.erase(sim_.fixes.begin() + static_cast<std::ptrdiff_t>(k));
    sim_.request_rebuild();
    return;
  }
}

void SimulationSession::cmd_fix_modify(Command& c) {
  const script::Word& id = c.args.next("a fix ID");
  core::Fix* f = &core::fix_or_error(sim_, id.text, id.span,
                                     fmt::format("could not find fix_modify ID '{}'", id.text));
  auto* modifiable = dynamic_cast<fix::ModifiableFix*>(f);
  if (c.args.done()) c.args.fail_expected("a fix_modify option");
  while (!c.args.done()) {
    const script::Word& option = c.args.peek();
    if (option.text == "energy") {
      c.args.next("energy");
      f->thermo_energy = c.args.yes_no();
      continue;
    }
    if (modifiable && modifiable->modify_option(c.args)) continue;
    std::vector<std::string> names{"energy"};
    if (modifiable)
      for (const auto& n : modifiable->modify_option_names()) names.push_back(n);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    c.args.fail(option,
                fmt::format("unknown fix_modify option '{}' for fix {} ({}){}; valid options: {}",
                            option.text, f->id, f->style, did_you_mean(option.text, names), list));
  }
}

void SimulationSession::cmd_compute(Command& c) {
  require_box(c);
  const script::Word& id = c.args.next("a compute ID");
  if (sim_.find_compute(id.text)) c.args.fail(id, fmt::format("reuse of compute ID '{}'", id.text));
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t groupbit = fix::group_bit_or_error(sim_, group, c.args);
  const compute::ComputeFactory& make =
      script::read_style(c.args, "a compute style", "compute", compute_styles_,
                         compute::liggghts_only_compute_styles());
  compute::ComputeArgs args{sim_, id.text, groupbit, c.args.previous(), c.args, *bridge_};
  auto comp = make(args);
  comp->defined_at = c.name.span;
  sim_.computes.push_back(std::move(comp));
}

void SimulationSession::cmd_uncompute(Command& c) {
  const script::Word& id = c.args.next("a compute ID");
  c.args.expect_end();
  for (std::size_t k = 0; k < sim_.computes.size(); ++k)
    if (sim_.computes[k]->id == id.text) {
      sim_.computes.erase(sim_.computes.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
  c.args.fail(id, fmt::format("could not find compute ID '{}' to delete", id.text));
}

// LIGGGHTS 3.8's compute_modify keywords are `extra N` and `dynamic yes|no`; they set the
// degrees of freedom of a temperature compute, and servodem has none (no thermo temp), so
// they are checked and otherwise change nothing. `thermo_temp` is the compute LIGGGHTS makes
// for thermo output: changing it warns there, and here.
void SimulationSession::cmd_compute_modify(Command& c) {
  const script::Word& id = c.args.next("a compute ID");
  bool found = id.text == "thermo_temp";
  std::vector<std::string> ids{"thermo_temp"};
  for (const auto& compute : sim_.computes) {
    found = found || compute->id == id.text;
    ids.push_back(compute->id);
  }
  if (!found)
    c.args.fail(id, fmt::format("could not find compute ID '{}' to modify{}", id.text,
                                did_you_mean(id.text, ids)));
  if (id.text == "thermo_temp")
    console_.warning_at(id.span,
                        "thermo_temp, the temperature compute of LIGGGHTS' thermo output, is "
                        "deprecated there and due to be removed; servodem prints no temperature, "
                        "so this changes nothing");
  if (c.args.done()) c.args.fail_expected("a compute_modify keyword (extra, dynamic)");
  while (!c.args.done()) {
    const script::Word& key = c.args.next("a compute_modify keyword (extra, dynamic)");
    if (key.text == "extra") {
      c.args.number("the number of extra degrees of freedom");
    } else if (key.text == "dynamic" || key.text == "dynamic/dof") {
      c.args.yes_no();
      if (key.text == "dynamic/dof")
        console_.warning_at(key.span,
                            "servodem extension: LIGGGHTS 3.8 rejects 'dynamic/dof' (a later "
                            "LAMMPS name); write 'dynamic', which both programs read");
    } else {
      c.args.fail(key, fmt::format("unknown compute_modify keyword '{}'{}", key.text,
                                   did_you_mean(key.text, {"extra", "dynamic", "dynamic/dof"})));
    }
  }
}

}  // namespace servodem::interp
