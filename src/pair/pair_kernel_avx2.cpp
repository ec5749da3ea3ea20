// The pair force pass with four lanes, built for AVX2 (src/pair/CMakeLists.txt gives this file
// -mavx2 -ffp-contract=off where the compiler targets x86-64) and run only on a processor that
// has it (PairGran::compute). Elsewhere it is the two-lane pass.
#if defined(__AVX2__)
#define SERVODEM_PAIR_KERNEL_BODY
#endif
#include "pair/pair_kernel.h"

namespace servodem::pair {

#if defined(__AVX2__)
bool pair_pass_avx2(core::Simulation& sim, const PairPass& pass) {
  return run_pair_pass<Pd4>(sim, pass);
}
bool pair_pass_avx2_built() { return true; }
#else
bool pair_pass_avx2(core::Simulation& sim, const PairPass& pass) {
  return pair_pass_portable(sim, pass);
}
bool pair_pass_avx2_built() { return false; }
#endif

}  // namespace servodem::pair
