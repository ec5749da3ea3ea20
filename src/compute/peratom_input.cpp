#include "compute/peratom_input.h"

#include "script/reference.h"

namespace servodem::compute {

PeratomInput classify_peratom_input(std::string_view word) {
  PeratomInput in;
  if (particle_field_accessor(std::string(word))) {
    in.kind = PeratomInput::Kind::field;
    in.name = std::string(word);
    return in;
  }
  const auto ref = script::parse_reference(word);
  if (!ref) return in;
  in.kind = ref->prefix == 'c'   ? PeratomInput::Kind::compute
            : ref->prefix == 'f' ? PeratomInput::Kind::fix
                                 : PeratomInput::Kind::variable;
  if (in.kind == PeratomInput::Kind::variable) {
    in.name = std::string(word.substr(2));  // a variable name is taken whole
    return in;
  }
  in.name = ref->id;
  in.index = ref->index;
  in.well_formed = ref->well_formed;
  return in;
}

PeratomSource variable_source(AtomVariables& variables, std::string name, SourceSpan at) {
  return [&variables, name = std::move(name), at](core::Simulation&, std::vector<double>& out) {
    variables.evaluate(name, at, out);
  };
}

}  // namespace servodem::compute
