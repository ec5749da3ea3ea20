#include "core/box.h"

namespace servodem::core {

bool Box::any_shrink_wrapped() const {
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s)
      if (shrink_wrapped(d, s)) return true;
  return false;
}

std::string Box::boundary_text() const {
  std::string out;
  for (int d = 0; d < 3; ++d) {
    if (d) out += ' ';
    out += static_cast<char>(boundary[d][0]);
    out += static_cast<char>(boundary[d][1]);
  }
  return out;
}

}  // namespace servodem::core
