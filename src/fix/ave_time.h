#pragma once
// `fix ID group ave/time Nevery Nrepeat Nfreq value… [mode scalar|vector]
// [ave one|running|window M] [start S] [file F] [title1|title2|title3 "text"]`: LIGGGHTS 3.8's
// time average of global values (c_ID, c_ID[i], f_ID, f_ID[i], v_name). On each multiple of
// Nfreq (from `start` on) it averages the Nrepeat samples taken Nevery steps apart that end
// there, then combines these averages (ave one: the latest; running: all; window M: the last
// M). Its output, f_ID (one value) or f_ID[i], is valid on multiples of Nfreq and holds the
// last average in between (0 before the first); the file gets one line per Nfreq step.

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "util/output_file.h"

namespace servodem::fix {

struct AveTimeParams {
  long long every = 1, repeat = 1, freq = 1;  ///< Nevery, Nrepeat, Nfreq [steps]
  /// One input per value: its global values (one in mode scalar; a whole vector in mode
  /// vector), read at a sampling step.
  std::vector<std::function<std::vector<double>(core::Simulation&)>> inputs;
  std::vector<std::string> names;  ///< the value words, for the file's header
  bool vector_mode = false;
  enum class Ave { one, running, window } ave = Ave::one;
  long long window = 1;  ///< M of `ave window M`
  long long start = 0;   ///< no averages end before this step
  std::string file;      ///< "" = no file
  SourceSpan file_span;
  std::string title1, title2, title3;  ///< "" = LIGGGHTS' default header line
  int rows = 1;                        ///< values per input (vector length in mode vector)
};

AveTimeParams parse_ave_time(FixArgs& a);

class FixAveTime : public core::Fix {
 public:
  /// Opens the file and writes its header (Error(io) at the file word when it cannot).
  FixAveTime(FixArgs& a, AveTimeParams params);
  unsigned stages() const override { return core::stage_end_of_step; }
  void init(core::Simulation& sim) override;
  void setup(core::Simulation& sim) override { end_of_step(sim); }
  void end_of_step(core::Simulation& sim) override;
  /// One value in mode scalar: the average; otherwise the vector.
  bool has_scalar() const override { return columns() == 1; }
  double scalar(core::Simulation&) override { return output(0); }
  int vector_size() const override { return columns() > 1 ? columns() : 0; }
  double vector(core::Simulation&, int i) override { return output(static_cast<std::size_t>(i)); }
  bool vector_extensive() const override { return false; }
  std::int64_t global_freq() const override { return params_.freq; }

 private:
  /// Values f_ID offers: the inputs (mode scalar) or the rows of a single input (mode vector);
  /// 0 for mode vector with several inputs (an array, which thermo cannot print).
  int columns() const;
  double output(std::size_t i) const;
  std::int64_t next_valid(std::int64_t step) const;
  void write_line(core::Simulation& sim);

  AveTimeParams params_;
  std::int64_t next_ = 0;                   // the next sampling step
  long long sampled_ = 0;                   // samples in the current Nrepeat block
  std::vector<double> block_;               // Σ of the samples of the current block
  std::vector<double> total_;               // the combined averages, ÷ norm_ when read
  std::deque<std::vector<double>> recent_;  // ave window: the last M block averages
  long long norm_ = 0;                      // averages in total_ (0: none yet)
  OutputFile file_;
};

std::unique_ptr<core::Fix> make_ave_time(FixArgs& a);

}  // namespace servodem::fix
