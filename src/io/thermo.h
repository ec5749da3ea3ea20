#pragma once
// Thermo output: the header, numeric rows every N steps and the run summary, in the
// LIGGGHTS log layout that lammps-logfile and pizza.py parse (see shared/spec/output.md).

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/simulation.h"

namespace servodem::io {

/// One thermo column: how to get the value and how to print it.
struct ThermoColumn {
  std::string keyword;  ///< as written, e.g. "step", "f_servo[3]"
  std::string header;   ///< column name in the header line
  bool integer = false;
  std::function<double(core::Simulation&)> value;
  bool extensive = false;  ///< divided by the atom count with `thermo_modify norm yes`
};

/// Builds a column for one keyword or throws with `error(message)`; `variable` evaluates v_name.
ThermoColumn make_thermo_column(core::Simulation& sim, const std::string& keyword,
                                const std::function<void(const std::string&)>& error);

/// Names of the built-in keywords (for "did you mean").
const std::vector<std::string>& thermo_keyword_names();

/// The value of a built-in thermo keyword (for equal-style formulas), nullopt if unknown.
std::optional<double> thermo_keyword_value(core::Simulation& sim, const std::string& keyword);

/// The thermo settings a `thermo_style` starts afresh (LIGGGHTS drops every `thermo_modify`
/// setting at a new thermo_style) and `thermo_modify` changes.
struct ThermoSettings {
  std::int64_t every = 0;      ///< print every N steps; 0: first and last only
  std::string every_variable;  ///< `thermo v_name`
  std::vector<std::string> keywords{"step", "atoms", "ke", "cpu"};  ///< LIGGGHTS' style `one`
  bool multi = false;  ///< LIGGGHTS' multi-line layout (`thermo_style multi`, `line multi`)
  bool norm = false;
  bool flush = false;
  std::string format_float;                  ///< `format float`; empty: the layout's default
  std::string format_int;                    ///< `format int`; empty: the layout's default
  std::map<int, std::string> format_column;  ///< 1-based column → printf format
  bool modified = false;                     ///< a thermo_modify since the last thermo_style
  std::string csv_path;                      ///< also write the table as CSV (servodem extension)
};

/// Wall-clock time of the current run so far [s]; 0 on its first step, as LIGGGHTS prints it
/// (the `cpu` keyword and the multi layout's dashed line).
double thermo_cpu_seconds(const core::Simulation& sim);

/// The header name LIGGGHTS 3.8 gives a c_/f_/v_ keyword: at most 8 characters after the
/// prefix (`f_servo[3]` → `servo[3]`, `c_zmax` → `zmax`, `f_servo[10]` → `servo[10`).
std::string thermo_reference_header(const std::string& keyword);

/// Checks a `thermo_modify format` string: exactly one printf conversion (`%%` aside), of an
/// integer kind (d i u o x X) when `integer` or of any number kind. Returns "" or the error.
std::string check_thermo_format(const std::string& format, bool integer);

/// The header line of the one-line layout (names right-aligned, `%8s` for integers, `%14s` for
/// floats, each followed by a space), or the CSV header; without newline.
std::string format_thermo_header(const std::vector<ThermoColumn>& columns, bool csv);

/// One thermo row as the log prints it, without the final newline. The multi-line layout
/// (settings.multi, not for CSV) starts with LIGGGHTS' dashed `Step … CPU = …` line and puts
/// three `name = value` fields on a line; `cpu` is the value for that dashed line [s].
std::string format_thermo_row(core::Simulation& sim, const ThermoSettings& settings,
                              const std::vector<ThermoColumn>& columns, bool csv, double cpu = 0);

class Thermo : public core::StepObserver {
 public:
  Thermo(ThermoSettings& settings) : settings_(settings) {}
  /// Rebuilds the columns (after thermo_style / thermo_modify); errors via `error`, with the
  /// index of the keyword they are about.
  void configure(core::Simulation& sim,
                 const std::function<void(std::size_t, const std::string&)>& error);
  void run_setup(core::Simulation& sim) override;
  void after_step(core::Simulation& sim) override;
  void run_end(core::Simulation& sim) override;
  /// Whether a run is printing a block now (warnings must wait).
  bool in_block() const { return in_block_; }

 private:
  std::string row(core::Simulation& sim);
  std::int64_t next_print(core::Simulation& sim) const;

  ThermoSettings& settings_;
  std::vector<ThermoColumn> columns_;
  std::int64_t next_step_ = 0;
  std::int64_t last_printed_ = -1;
  bool in_block_ = false;
};

/// Peak resident memory of this process [bytes] (VmHWM), 0 where unknown.
std::size_t peak_memory_bytes();
/// Bytes held by the simulation's own arrays.
std::size_t simulation_memory_bytes(const core::Simulation& sim);

}  // namespace servodem::io
