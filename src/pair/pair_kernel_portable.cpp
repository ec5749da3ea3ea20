// The pair force pass with two lanes (SSE2): the build for any x86-64 (pair_kernel.h).
#define SERVODEM_PAIR_KERNEL_BODY
#include "pair/pair_kernel.h"

namespace servodem::pair {

bool pair_pass_portable(core::Simulation& sim, const PairPass& pass) {
  return run_pair_pass<Pd2>(sim, pass);
}

}  // namespace servodem::pair
