#include "io/dump_custom.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iterator>
#include <optional>

#include "compute/peratom_input.h"
#include "io/printf_number.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/strings.h"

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

namespace {

// Exact powers of ten (every one up to 1e22 is a double without rounding).
constexpr double exact_pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// std::to_chars with a precision is specified to print as printf does with that precision.
char* put_g_exact(char* p, double v) {
  return std::to_chars(p, p + 32, v, std::chars_format::general, 6).ptr;
}

}  // namespace

// printf's %g, fast: the six significant digits come from one correctly rounded scaling by an
// exact power of ten; when that lands within 1e-6 of a rounding tie (or the magnitude is out of
// the exact range) the exact formatter decides. A third of the time of to_chars, which
// dominates dump local's cost (25 columns of thousands of contacts).
char* put_g(char* p, double v) {
  const double a = std::fabs(v);
  if (!(a >= 1e-16 && a < 1e16)) return put_g_exact(p, v);
  // The binary exponent gives the decimal one to within one (a in [2^(e2-1), 2^e2)); exact
  // comparisons with powers of ten settle it.
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>((bits >> 52) & 0x7ffu) - 1022;
  int e10 = static_cast<int>(std::floor((e2 - 1) * 0.30102999566398120));
  if (e10 >= 0 ? a < exact_pow10[e10] : a * exact_pow10[-e10] < 1.0) --e10;
  if (e10 + 1 >= 0 ? a >= exact_pow10[e10 + 1] : a * exact_pow10[-(e10 + 1)] >= 1.0) ++e10;
  // a·10^(5-e10) in [1e5, 1e6), rounded once (multiplying or dividing by an exact power).
  const int shift = 5 - e10;
  const double scaled = shift >= 0 ? a * exact_pow10[shift] : a / exact_pow10[-shift];
  if (!(scaled >= 1e5 && scaled < 1e6)) return put_g_exact(p, v);  // e10 misjudged
  const double floor_scaled = std::floor(scaled);
  const double frac = scaled - floor_scaled;
  if (std::fabs(frac - 0.5) < 1e-6) return put_g_exact(p, v);
  auto digits = static_cast<std::uint32_t>(floor_scaled) + (frac > 0.5 ? 1u : 0u);
  if (digits >= 1000000u) {  // rounded up to the next power of ten
    digits /= 10u;
    ++e10;
  }
  char d[6];
  for (int k = 5; k >= 0; --k, digits /= 10u) d[k] = static_cast<char>('0' + digits % 10u);
  int last = 5;  // the last significant digit kept (%g drops trailing zeros)
  while (last > 0 && d[last] == '0') --last;
  if (v < 0) *p++ = '-';
  if (e10 < -4 || e10 >= 6) {
    *p++ = d[0];
    if (last > 0) {
      *p++ = '.';
      for (int k = 1; k <= last; ++k) *p++ = d[k];
    }
    *p++ = 'e';
    *p++ = e10 < 0 ? '-' : '+';
    const int e = e10 < 0 ? -e10 : e10;
    if (e >= 100) *p++ = static_cast<char>('0' + e / 100);
    *p++ = static_cast<char>('0' + (e / 10) % 10);
    *p++ = static_cast<char>('0' + e % 10);
  } else if (e10 >= 0) {
    for (int k = 0; k <= e10; ++k) *p++ = d[k];
    if (last > e10) {
      *p++ = '.';
      for (int k = e10 + 1; k <= last; ++k) *p++ = d[k];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int k = 0; k < -e10 - 1; ++k) *p++ = '0';
    for (int k = 0; k <= last; ++k) *p++ = d[k];
  }
  return p;
}

char* put_int(char* p, double v) { return std::to_chars(p, p + 24, static_cast<int>(v)).ptr; }

namespace {

// The element name of type `v` (1-based); a type beyond the list prints as its number.
char* put_label(char* p, double v, const std::vector<std::string>& names) {
  const int t = static_cast<int>(v);
  if (t < 1 || static_cast<std::size_t>(t) > names.size()) return put_int(p, v);
  const std::string& name = names[static_cast<std::size_t>(t) - 1];
  std::memcpy(p, name.data(), name.size());
  return p + name.size();
}

}  // namespace

void append_g(std::string& out, double v) {
  char buf[32];
  out.append(buf, put_g(buf, v));
}

DumpCustom::DumpCustom(DumpSettings settings, std::vector<DumpColumn> columns)
    : ParticleDump(std::move(settings), std::move(columns)) {}

DumpCustom::~DumpCustom() = default;

void DumpCustom::open(core::Simulation& sim) {
  // Only checked here: the file is created at the first snapshot, so `dump_modify append`
  // given after the dump line still appends.
  Dump::open(sim);
}

void DumpCustom::run_end(core::Simulation&) { file_.flush(); }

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
  // One file per snapshot: written beside and renamed, so a failure leaves no half file. The
  // single file: cut back to its last whole snapshot when this one fails.
  const bool single = !is_multifile(settings_.pattern);
  std::optional<AtomicFile> snapshot;
  off_t start = 0;
  if (single) {
    if (!file_.is_open()) {
      check_writable(path, "dump file");
      file_ = OutputFile(path, settings_.append, "dump file");
    }
    file_.flush();
    struct stat st {};
    if (::fstat(::fileno(file_.handle()), &st) == 0) start = st.st_size;
  } else {
    check_writable(path, "dump file");
    snapshot.emplace(path, "dump file", Sync::rename_only);
  }
  const auto put = [&](const char* data, std::size_t n) {
    if (snapshot)
      snapshot->write(data, n);
    else
      file_.write(data, n);
  };
  try {
    const std::string head = header(sim, selected_.size());
    text_.clear();
    text_.append(head.data(), head.data() + head.size());
    const std::size_t ncol = columns_.size();
    std::vector<const double*> column(ncol);
    // How each column prints: 0 %g, 1 integer, 2 the type's element name (xyz).
    std::vector<char> kind(ncol);
    const std::vector<std::string>& elements = settings_.elements;
    for (std::size_t c = 0; c < ncol; ++c) {
      column[c] = values_[c].data();
      kind[c] = !elements.empty() && columns_[c].name == "type" ? 2 : columns_[c].integer ? 1 : 0;
    }
    // Each row goes straight into the buffer: room for the longest row first, then the real end.
    std::size_t longest_name = 0;
    for (const std::string& e : elements) longest_name = std::max(longest_name, e.size());
    const std::size_t row_max = (32 + longest_name) * ncol + 1;
    const std::vector<std::string>& formats = settings_.column_formats;
    for (std::uint32_t i : selected_) {
      if (!formats.empty()) {
        // User formats: printf per value (the fast path below is for the default %d / %g).
        for (std::size_t c = 0; c < ncol; ++c) {
          const std::string v = printf_number(formats[c], column[c][i]);
          text_.append(v.data(), v.data() + v.size());
          text_.push_back(' ');
        }
        text_.push_back('\n');
        if (text_.size() > (1u << 20)) {
          put(text_.data(), text_.size());
          text_.clear();
        }
        continue;
      }
      const std::size_t at = text_.size();
      text_.resize(at + row_max);
      char* const start_of_row = text_.data() + at;
      char* p = start_of_row;
      for (std::size_t c = 0; c < ncol; ++c) {
        p = kind[c] == 0   ? put_g(p, column[c][i])
            : kind[c] == 1 ? put_int(p, column[c][i])
                           : put_label(p, column[c][i], elements);
        *p++ = ' ';
      }
      if (!trailing_space_ && ncol > 0) --p;
      *p++ = '\n';
      text_.resize(at + static_cast<std::size_t>(p - start_of_row));
      if (text_.size() > (1u << 20)) {
        put(text_.data(), text_.size());
        text_.clear();
      }
    }
    put(text_.data(), text_.size());
    if (snapshot)
      snapshot->commit();
    else if (settings_.flush)
      file_.flush();
  } catch (const Error&) {
    if (single) {
      file_.close_quietly();
      (void)::truncate(path.c_str(), start);
    }
    throw;
  }
}

std::vector<DumpColumn> read_dump_columns(DumpArgs& a, bool repeat_once,
                                          std::vector<std::string>& seen) {
  script::ArgReader& args = a.args;
  const std::string& style = a.settings.style;
  std::vector<DumpColumn> columns;
  while (!args.done()) {
    const script::Word& w = args.next("a dump field");
    const compute::PeratomInput in = compute::classify_peratom_input(w.text);
    DumpColumn col;
    col.name = w.text;
    if (in.kind == compute::PeratomInput::Kind::field) {
      col.integer = compute::is_integer_field(w.text);
      col.fill = compute::field_source(w.text);
    } else if (in.kind == compute::PeratomInput::Kind::compute) {
      const std::string& cid = in.name;
      const int index = in.index;
      if (!in.well_formed || cid.empty())
        args.fail(w, fmt::format("bad compute reference '{}'", w.text));
      core::Compute* comp = a.sim.find_compute(cid);
      if (!comp) args.fail(w, fmt::format("could not find dump {} compute ID '{}'", style, cid));
      if (comp->peratom_columns() == 0)
        args.fail(w, fmt::format("dump {} compute '{}' does not compute per-particle values", style,
                                 cid));
      if (index > comp->peratom_columns() || (index == 0 && comp->peratom_columns() > 1))
        args.fail(
            w, fmt::format("dump {} compute '{}' has {} per-particle column(s); {} is out of range",
                           style, cid, comp->peratom_columns(),
                           index == 0 ? std::string("no index") : w.text));
      const int column = index == 0 ? 0 : index - 1;
      const std::string dump_id = a.settings.id;
      col.fill = [cid, column, dump_id](core::Simulation& sim, std::vector<double>& out) {
        core::Compute* cc = sim.find_compute(cid);
        if (!cc || cc->peratom_columns() <= column)
          setup_error(fmt::format("dump {}: compute '{}' no longer exists or lost column {}",
                                  dump_id, cid, column + 1));
        cc->peratom(sim, column, out);
      };
    } else if (in.kind == compute::PeratomInput::Kind::variable) {
      const std::string& name = in.name;
      if (!a.variables.exists(name))
        args.fail(w, fmt::format("could not find dump {} variable name '{}'{}", style, name,
                                 did_you_mean(name, a.variables.names())));
      if (!a.variables.is_atom_style(name))
        args.fail(w,
                  fmt::format("dump {} variable '{}' is not an atom-style variable", style, name));
      col.fill = compute::variable_source(a.variables, name, w.span);
    } else if (in.kind == compute::PeratomInput::Kind::fix) {
      const std::string& fid = in.name;
      if (!in.well_formed || fid.empty())
        args.fail(w, fmt::format("bad fix reference '{}'", w.text));
      core::Fix* fx = a.sim.find_fix(fid);
      if (!fx) args.fail(w, fmt::format("could not find dump {} fix ID '{}'", style, fid));
      const int columns = fx->peratom_columns();
      if (columns == 0)
        args.fail(
            w, fmt::format("dump {}: fix '{}' has no per-particle values in servodem", style, fid));
      if (in.index > columns || (in.index == 0 && columns > 1))
        args.fail(
            w, fmt::format("dump {} fix '{}' has {} per-particle column(s); {} is out of "
                           "range",
                           style, fid, columns, in.index == 0 ? std::string("no index") : w.text));
      const int column = in.index == 0 ? 0 : in.index - 1;
      const std::string dump_id = a.settings.id;
      col.fill = [fid, column, dump_id](core::Simulation& sim, std::vector<double>& out) {
        core::Fix* ff = sim.find_fix(fid);
        if (!ff || ff->peratom_columns() <= column)
          setup_error(fmt::format("dump {}: fix '{}' no longer exists or lost column {}", dump_id,
                                  fid, column + 1));
        ff->peratom(sim, column, out);
      };
    } else {
      args.fail(w, fmt::format("unknown dump {} field '{}'{}", style, w.text,
                               did_you_mean(w.text, compute::particle_field_names())));
    }
    // custom/vtk writes a repeated field once (LIGGGHTS' `type type`); custom repeats it.
    if (repeat_once && std::find(seen.begin(), seen.end(), w.text) != seen.end()) continue;
    seen.push_back(w.text);
    columns.push_back(std::move(col));
  }
  if (columns.empty()) args.fail_expected("at least one dump field");
  return columns;
}

std::unique_ptr<Dump> make_dump_custom(DumpArgs& a) {
  std::vector<std::string> seen;
  std::vector<DumpColumn> columns = read_dump_columns(a, false, seen);
  return std::make_unique<DumpCustom>(a.settings, std::move(columns));
}

}  // namespace servodem::io
