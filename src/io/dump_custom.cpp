#include "io/dump_custom.h"

#include <fmt/format.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>

#include "util/error.h"

namespace servodem::io {

void ParticleDump::gather(core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  selected_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (p.mask[i] & settings_.groupbit) selected_.push_back(static_cast<std::uint32_t>(i));
  if (settings_.sort_by_id)
    std::sort(selected_.begin(), selected_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  values_.resize(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    columns_[c].fill(sim, values_[c]);
    values_[c].resize(n, 0.0);
  }
}

void append_g(std::string& out, double v) {
  // fmt's 'g' follows printf's %g (precision 6, trailing zeros removed, e±XX exponents).
  fmt::format_to(std::back_inserter(out), "{:g}", v);
}

DumpCustom::DumpCustom(DumpSettings settings, std::vector<DumpColumn> columns)
    : ParticleDump(std::move(settings), std::move(columns)) {}

DumpCustom::~DumpCustom() {
  if (file_) std::fclose(file_);
}

void DumpCustom::open(core::Simulation& sim) {
  // Only checked here: the file is created at the first snapshot, so `dump_modify append`
  // given after the dump line still appends.
  Dump::open(sim);
}

void DumpCustom::run_end(core::Simulation&) {
  if (file_) std::fflush(file_);
}

std::string DumpCustom::header(const core::Simulation& sim, std::size_t count) const {
  std::string h = fmt::format("ITEM: TIMESTEP\n{}\n", sim.step);
  if (!settings_.label.empty()) h += fmt::format("ITEM: LABEL\n{}\n", settings_.label);
  h += fmt::format("ITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS {}\n", count,
                   sim.box.boundary_text());
  for (int d = 0; d < 3; ++d) {
    append_g(h, sim.box.lo[d]);
    h += ' ';
    append_g(h, sim.box.hi[d]);
    h += '\n';
  }
  h += "ITEM: ATOMS ";
  for (const DumpColumn& c : columns_) h += c.name + ' ';
  h += '\n';
  return h;
}

void DumpCustom::write_snapshot(core::Simulation& sim, const std::string& path) {
  gather(sim);
  const bool single = !is_multifile(settings_.pattern);
  if (single && !file_) file_ = open_output(path, settings_.append, "dump file");
  std::FILE* f = single ? file_ : open_output(path, false, "dump file");
  text_ = header(sim, selected_.size());
  const std::size_t ncol = columns_.size();
  for (std::uint32_t i : selected_) {
    for (std::size_t c = 0; c < ncol; ++c) {
      const double v = values_[c][i];
      if (columns_[c].integer)
        fmt::format_to(std::back_inserter(text_), "{}", static_cast<int>(v));
      else
        append_g(text_, v);
      text_ += ' ';
    }
    text_ += '\n';
    if (text_.size() > (1u << 20)) {
      std::fwrite(text_.data(), 1, text_.size(), f);
      text_.clear();
    }
  }
  const bool ok = std::fwrite(text_.data(), 1, text_.size(), f) == text_.size();
  if (f != file_) {
    if (std::fclose(f) != 0 || !ok)
      io_error(fmt::format("cannot write dump file '{}': {}", path, std::strerror(errno)));
  } else {
    if (settings_.flush) std::fflush(f);
    if (!ok || std::ferror(f))
      io_error(fmt::format("cannot write dump file '{}': {}", path, std::strerror(errno)));
  }
}

}  // namespace servodem::io
