#include "fix/property_global.h"

#include <fmt/format.h>
#include <cmath>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

PropertyGlobalParams parse_property_global(FixArgs& a) {
  PropertyGlobalParams p;
  core::GlobalProperty& g = p.property;
  const script::Word& name = a.args.next("a property name");
  g.name = name.text;
  g.style = a.args.choice("a property style", {"scalar", "vector", "peratomtype", "atomtype",
                                               "peratomtypepair", "atomtypepair", "matrix"});
  if (g.style == "peratomtypepair" || g.style == "atomtypepair" || g.style == "matrix") {
    const long long n = a.args.integer("the number of columns");
    if (n < 1) a.args.fail(a.args.previous(), "the number of columns must be at least 1");
    g.columns = static_cast<int>(n);
  }
  while (!a.args.done()) g.values.push_back(a.args.number("a value"));
  if (g.values.empty()) a.args.fail_expected("at least one value");
  if (g.style == "scalar" && g.values.size() != 1)
    a.args.fail(a.args.previous(),
                fmt::format("a scalar property takes one value, got {}", g.values.size()));
  if (g.columns > 1 || g.style == "peratomtypepair" || g.style == "atomtypepair") {
    const std::size_t n = static_cast<std::size_t>(g.columns);
    if (g.values.size() != n * n && g.style != "matrix")
      a.args.fail(a.args.previous(),
                  fmt::format("property '{}' is a {}x{} matrix and needs {} values, got {}", g.name,
                              n, n, n * n, g.values.size()));
    if (g.style != "matrix") {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
          if (g.values[i * n + j] != g.values[j * n + i])
            a.args.fail(
                name,
                fmt::format(
                    "per-atomtype property matrix '{}' must be symmetric: entry ({},{}) = {} "
                    "but ({},{}) = {}",
                    g.name, i + 1, j + 1, g.values[i * n + j], j + 1, i + 1, g.values[j * n + i]));
    }
  }
  g.fix_id = a.id;
  g.defined_at = a.defined_at;
  return p;
}

PropertyGlobal::PropertyGlobal(FixArgs& a, PropertyGlobalParams params)
    : core::Fix(a.id, "property/global", a.groupbit),
      sim_(a.sim),
      property_(std::move(params.property)) {
  auto it = sim_.properties.find(property_.name);
  if (it != sim_.properties.end() && it->second.fix_id != id)
    setup_error(fmt::format("fix {}: there is already a fix ({}) that registers property '{}'", id,
                            it->second.fix_id, property_.name),
                a.defined_at);
  sim_.properties[property_.name] = property_;
}

PropertyGlobal::~PropertyGlobal() {
  auto it = sim_.properties.find(property_.name);
  if (it != sim_.properties.end() && it->second.fix_id == id) sim_.properties.erase(it);
}

std::unique_ptr<core::Fix> make_property_global(FixArgs& a) {
  auto params = parse_property_global(a);
  a.args.expect_end();
  return std::make_unique<PropertyGlobal>(a, std::move(params));
}

}  // namespace servodem::fix
