#pragma once
// `thermo_log FILE` and `-thermo FILE`: the thermo table alone in a file (the header line and
// the rows of every run, with the log's formats), or, for a FILE ending in `.csv`, a CSV table
// (one header line per change of columns, values in the log's digits) for plotting tools.

#include <cstdio>
#include <string>
#include <vector>

#include "io/thermo.h"
#include "util/output_file.h"

namespace servodem::io {

class ThermoLog : public core::StepObserver {
 public:
  /// Opens (or appends to) `path`; throws Error(io) naming it. `settings` are the session's.
  ThermoLog(const ThermoSettings& settings, const std::string& path, bool append);
  ~ThermoLog() override;
  ThermoLog(const ThermoLog&) = delete;
  ThermoLog& operator=(const ThermoLog&) = delete;

  void run_setup(core::Simulation& sim) override;
  void after_step(core::Simulation& sim) override;
  void run_end(core::Simulation& sim) override;
  bool csv() const { return csv_; }
  /// The `thermo_log` file word (write errors point at it); without one, `-thermo`.
  void set_opened_at(const SourceSpan& span) { file_.set_origin(span, "-thermo"); }

 private:
  void print_row(core::Simulation& sim);
  std::int64_t next_print(core::Simulation& sim) const;

  const ThermoSettings& settings_;
  OutputFile file_;
  bool csv_ = false;
  std::vector<ThermoColumn> columns_;
  std::string last_header_;
  std::int64_t next_step_ = 0;
};

}  // namespace servodem::io
