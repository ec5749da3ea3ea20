#pragma once
// `fix ID group print N "text" [file F | append F] [screen yes|no] [title "…"]`: every N steps
// (at the end of the step) the text, with its `$` references substituted then, goes to the
// file (flushed, so a servo trace can be watched while it grows) and, with `screen yes` (the
// default), to the screen. servodem keeps these lines out of the log file, so thermo blocks
// stay numeric for log parsers.

#include <cstdio>

#include "fix/fix_args.h"
#include "util/output_file.h"

namespace servodem::fix {

struct PrintParams {
  long long every = 1;  ///< N [steps]
  script::Word text;    ///< the quoted text, substituted at each print
  std::string file;     ///< "" = no file
  SourceSpan file_span;
  bool append = false;
  bool screen = true;
  bool has_title = false;
  std::string title;  ///< first line of the file; default "# Fix print output for fix ID"
};

PrintParams parse_print(FixArgs& a);

class FixPrint : public core::Fix {
 public:
  /// Opens the file (Error(io) at the file word when it cannot be written).
  FixPrint(FixArgs& a, PrintParams params);
  ~FixPrint() override;
  unsigned stages() const override { return core::stage_end_of_step; }
  void end_of_step(core::Simulation& sim) override;
  const PrintParams& params() const { return params_; }
  /// Whether this fix prints to the screen at `step`.
  bool prints_to_screen_at(std::int64_t step) const {
    return params_.screen && step % params_.every == 0;
  }

 private:
  PrintParams params_;
  std::function<std::string(const script::Word&)> substitute_;
  OutputFile file_;
};

std::unique_ptr<core::Fix> make_print(FixArgs& a);

}  // namespace servodem::fix
