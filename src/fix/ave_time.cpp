#include "fix/ave_time.h"

#include <fmt/format.h>
#include <cstdio>
#include <filesystem>

#include "script/reference.h"
#include "util/error.h"

namespace servodem::fix {

namespace {

/// A value as LAMMPS' " %g" writes it.
std::string g_format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " %g", v);
  return buffer;
}

bool is_keyword(const std::string& w) {
  return w == "mode" || w == "ave" || w == "start" || w == "file" || w == "title1" ||
         w == "title2" || w == "title3";
}

/// The reader of one value word; `rows` gets its length (1 unless a whole vector).
std::function<std::vector<double>(core::Simulation&)> value_input(FixArgs& a, const script::Word& w,
                                                                  bool vector_mode, long long every,
                                                                  int& rows) {
  const auto ref = script::parse_reference(w.text);
  if (!ref || !ref->well_formed || ref->id.empty())
    a.args.fail(w, fmt::format("expected a value c_ID, c_ID[i], f_ID, f_ID[i] or v_name for "
                               "fix ave/time, got '{}'",
                               w.text));
  const int index = ref->index;
  rows = 1;
  if (ref->prefix == 'v') {
    if (index != 0) a.args.fail(w, "fix ave/time: a variable cannot be indexed");
    if (vector_mode) a.args.fail(w, "fix ave/time mode vector takes c_ID or f_ID vectors");
    const std::string name = ref->id;
    if (!a.sim.variables || !a.sim.variables->is_equal_style(name))
      a.args.fail(w,
                  fmt::format("fix ave/time: variable '{}' is not an equal-style variable", name));
    return [name](core::Simulation& s) {
      return std::vector<double>{s.variables->evaluate_equal(name)};
    };
  }
  const bool is_compute = ref->prefix == 'c';
  int size = 0;
  bool scalar = false;
  if (is_compute) {
    core::Compute* c = a.sim.find_compute(ref->id);
    if (!c) a.args.fail(w, fmt::format("fix ave/time: there is no compute '{}'", ref->id));
    size = c->vector_size();
    scalar = c->has_scalar();
  } else {
    core::Fix* f = a.sim.find_fix(ref->id);
    if (!f) a.args.fail(w, fmt::format("fix ave/time: there is no fix '{}'", ref->id));
    if (every % f->global_freq() != 0)
      a.args.fail(w, fmt::format("fix ave/time: fix '{}' is not computed at compatible times "
                                 "(its output is valid every {} steps, Nevery is {})",
                                 ref->id, f->global_freq(), every));
    size = f->vector_size();
    scalar = f->has_scalar();
  }
  const char* kind = is_compute ? "compute" : "fix";
  if (vector_mode) {
    if (index != 0 || size == 0)
      a.args.fail(w, fmt::format("fix ave/time mode vector needs a whole global vector; {} '{}' "
                                 "{}",
                                 kind, ref->id, size == 0 ? "has none" : "is indexed"));
    rows = size;
  } else if (index == 0 && !scalar) {
    a.args.fail(w, fmt::format("fix ave/time: {} '{}' does not compute a scalar", kind, ref->id));
  } else if (index > size) {
    a.args.fail(w, fmt::format("fix ave/time: {} vector '{}' is accessed out of range ([{}] of {})",
                               kind, w.text, index, size));
  }
  const std::string id = ref->id;
  return [is_compute, id, index, rows](core::Simulation& s) {
    std::vector<double> out(static_cast<std::size_t>(rows));
    // Looked up at each sample: a compute or fix may be redefined between runs.
    if (is_compute) {
      core::Compute* c = s.find_compute(id);
      if (!c) setup_error(fmt::format("fix ave/time: compute '{}' no longer exists", id));
      for (int r = 0; r < rows; ++r)
        out[static_cast<std::size_t>(r)] =
            rows > 1 || index > 0 ? c->vector(s, index > 0 ? index - 1 : r) : c->scalar(s);
    } else {
      core::Fix* f = s.find_fix(id);
      if (!f) setup_error(fmt::format("fix ave/time: fix '{}' no longer exists", id));
      for (int r = 0; r < rows; ++r)
        out[static_cast<std::size_t>(r)] =
            rows > 1 || index > 0 ? f->vector(s, index > 0 ? index - 1 : r) : f->scalar(s);
    }
    return out;
  };
}

}  // namespace

AveTimeParams parse_ave_time(FixArgs& a) {
  AveTimeParams p;
  p.every = a.args.integer("Nevery");
  p.repeat = a.args.integer("Nrepeat");
  p.freq = a.args.integer("Nfreq");
  if (p.every <= 0 || p.repeat <= 0 || p.freq <= 0)
    a.args.fail(a.args.previous(), "fix ave/time needs Nevery, Nrepeat and Nfreq >= 1");
  if (p.freq % p.every != 0 || (p.repeat - 1) * p.every >= p.freq)
    a.args.fail(a.args.previous(),
                fmt::format("fix ave/time: Nfreq ({}) must be a multiple of Nevery ({}) and "
                            "greater than (Nrepeat-1)*Nevery ({})",
                            p.freq, p.every, (p.repeat - 1) * p.every));
  // The value words first; the keywords after them (mode changes how values are read, so the
  // words are kept and resolved after the keywords).
  std::vector<const script::Word*> values;
  while (!a.args.done() && !is_keyword(a.args.peek().text))
    values.push_back(&a.args.next("a value"));
  if (values.empty()) a.args.fail_expected("a value c_ID, f_ID or v_name");
  while (!a.args.done()) {
    const std::string kw = a.args.choice(
        "a fix ave/time keyword", {"mode", "ave", "start", "file", "title1", "title2", "title3"});
    if (kw == "mode") {
      p.vector_mode = a.args.choice("scalar or vector", {"scalar", "vector"}) == "vector";
    } else if (kw == "ave") {
      const std::string m = a.args.choice("one, running or window", {"one", "running", "window"});
      p.ave = m == "one"       ? AveTimeParams::Ave::one
              : m == "running" ? AveTimeParams::Ave::running
                               : AveTimeParams::Ave::window;
      if (p.ave == AveTimeParams::Ave::window) {
        p.window = a.args.integer("the window length M");
        if (p.window <= 0) a.args.fail(a.args.previous(), "fix ave/time needs a window M >= 1");
      }
    } else if (kw == "start") {
      p.start = a.args.integer("a start step");
    } else if (kw == "file") {
      const script::Word& f = a.args.next("a file name");
      p.file = f.text;
      p.file_span = f.span;
    } else {
      std::string& title = kw == "title1" ? p.title1 : kw == "title2" ? p.title2 : p.title3;
      title = a.args.next("a title (in quotes)").text;
    }
  }
  for (const script::Word* w : values) {
    int rows = 1;
    p.inputs.push_back(value_input(a, *w, p.vector_mode, p.every, rows));
    if (p.vector_mode && p.inputs.size() > 1 && rows != p.rows)
      a.args.fail(*w, fmt::format("fix ave/time mode vector: '{}' has {} rows, the first value {}",
                                  w->text, rows, p.rows));
    p.rows = rows;
    p.names.push_back(w->text);
  }
  return p;
}

FixAveTime::FixAveTime(FixArgs& a, AveTimeParams params)
    : core::Fix(a.id, "ave/time", a.groupbit), params_(std::move(params)) {
  const std::size_t n = params_.inputs.size() * static_cast<std::size_t>(params_.rows);
  block_.assign(n, 0.0);
  total_.assign(n, 0.0);
  next_ = next_valid(a.sim.step);
  if (params_.file.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::path(params_.file).parent_path();
  if (!dir.empty() && !fs::exists(dir, ec)) fs::create_directories(dir, ec);
  try {
    file_ = OutputFile(params_.file, false, "file");
  } catch (const Error& e) {
    throw Error(ErrorKind::io, fmt::format("fix {} ave/time: {}", id, e.message()),
                params_.file_span);
  }
  file_.set_what(fmt::format("fix {} ave/time file", id));
  file_.set_origin(params_.file_span);
  // The header of LIGGGHTS 3.8: a title, then the columns (mode vector: a row header more).
  std::string names;
  for (const auto& name : params_.names) names += " " + name;
  std::string header =
      (params_.title1.empty() ? "# Time-averaged data for fix " + id : params_.title1) + "\n";
  if (params_.vector_mode) {
    header += (params_.title2.empty() ? "# TimeStep Number-of-rows" : params_.title2) + "\n";
    header += (params_.title3.empty() ? "# Row" + names : params_.title3) + "\n";
  } else {
    header += (params_.title2.empty() ? "# TimeStep" + names : params_.title2) + "\n";
  }
  file_.write(header);
  file_.flush();
}

int FixAveTime::columns() const {
  if (!params_.vector_mode) return static_cast<int>(params_.inputs.size());
  return params_.inputs.size() == 1 ? params_.rows : 0;
}

double FixAveTime::output(std::size_t i) const {
  if (norm_ == 0 || i >= total_.size()) return 0.0;
  return total_[i] / static_cast<double>(norm_);
}

std::int64_t FixAveTime::next_valid(std::int64_t step) const {
  // The first multiple of Nfreq after `step` (at or after `start`) whose Nrepeat samples all
  // lie ahead; `step` itself when it is such a multiple and one sample is all it needs.
  const std::int64_t freq = params_.freq;
  std::int64_t valid = (step / freq) * freq + freq;
  while (valid < params_.start) valid += freq;
  if (valid - freq == step && params_.repeat == 1)
    valid = step;
  else
    valid -= (params_.repeat - 1) * params_.every;
  if (valid < step) valid += freq;
  return valid;
}

void FixAveTime::init(core::Simulation& sim) {
  // A run that starts past the pending sample (reset_timestep, a restart) begins a new block.
  if (next_ < sim.step) {
    sampled_ = 0;
    next_ = next_valid(sim.step);
  }
}

void FixAveTime::end_of_step(core::Simulation& sim) {
  if (sim.step != next_) return;
  if (sampled_ == 0) std::fill(block_.begin(), block_.end(), 0.0);
  std::size_t k = 0;
  for (auto& input : params_.inputs)
    for (double v : input(sim)) block_[k++] += v;
  if (++sampled_ < params_.repeat) {
    next_ += params_.every;
    return;
  }
  // A block is complete: its average joins the output.
  sampled_ = 0;
  next_ = sim.step + params_.freq - (params_.repeat - 1) * params_.every;
  for (double& v : block_) v /= static_cast<double>(params_.repeat);
  switch (params_.ave) {
    case AveTimeParams::Ave::one:
      total_ = block_;
      norm_ = 1;
      break;
    case AveTimeParams::Ave::running:
      for (std::size_t i = 0; i < total_.size(); ++i) total_[i] += block_[i];
      ++norm_;
      break;
    case AveTimeParams::Ave::window:
      recent_.push_back(block_);
      if (static_cast<long long>(recent_.size()) > params_.window) recent_.pop_front();
      // Summed afresh in window order, so the digits do not depend on what left it.
      std::fill(total_.begin(), total_.end(), 0.0);
      for (const auto& b : recent_)
        for (std::size_t i = 0; i < total_.size(); ++i) total_[i] += b[i];
      norm_ = static_cast<long long>(recent_.size());
      break;
  }
  if (file_.is_open()) write_line(sim);
}

void FixAveTime::write_line(core::Simulation& sim) {
  const std::int64_t step = sim.step;
  file_.set_step_source(&sim.step);
  std::string text;
  if (!params_.vector_mode) {
    text = fmt::format("{}", step);
    for (std::size_t i = 0; i < total_.size(); ++i) text += g_format(output(i));
  } else {
    const std::size_t n = params_.inputs.size(), rows = static_cast<std::size_t>(params_.rows);
    text = fmt::format("{} {}\n", step, rows);
    for (std::size_t r = 0; r < rows; ++r) {
      text += fmt::format("{}", r + 1);
      for (std::size_t v = 0; v < n; ++v) text += g_format(output(v * rows + r));
      if (r + 1 < rows) text += "\n";
    }
  }
  file_.write(text + "\n");
  file_.flush();
}

std::unique_ptr<core::Fix> make_ave_time(FixArgs& a) {
  return std::make_unique<FixAveTime>(a, parse_ave_time(a));
}

}  // namespace servodem::fix
