#include "io/dump_local.h"

#include <sys/stat.h>
#include <unistd.h>
#include <optional>

#include "compute/peratom_input.h"
#include "io/dump_custom.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace servodem::io {

void write_dump_text(const DumpSettings& settings, OutputFile& file, const std::string& path,
                     const fmt::memory_buffer& text) {
  check_writable(path, "dump file");
  if (is_multifile(settings.pattern)) {
    AtomicFile snapshot(path, "dump file", Sync::rename_only);
    snapshot.write(text.data(), text.size());
    snapshot.commit();
    return;
  }
  if (!file.is_open()) file = OutputFile(path, settings.append, "dump file");
  file.flush();
  off_t start = 0;
  struct stat st {};
  if (::fstat(::fileno(file.handle()), &st) == 0) start = st.st_size;
  try {
    file.write(text.data(), text.size());
    if (settings.flush) file.flush();
  } catch (const Error&) {
    file.close_quietly();
    (void)::truncate(path.c_str(), start);
    throw;
  }
}

void DumpLocal::run_end(core::Simulation&) {
  if (file_.is_open()) file_.flush();
}

void DumpLocal::write_snapshot(core::Simulation& sim, const std::string& path) {
  // Each compute once, whatever the number of its columns.
  std::vector<const std::vector<double>*> rows(columns_.size(), nullptr);
  std::vector<int> width(columns_.size(), 0);
  std::size_t count = 0;
  bool counted = false;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c].compute_id.empty()) continue;
    core::Compute* comp = sim.find_compute(columns_[c].compute_id);
    if (!comp || comp->local_columns() <= columns_[c].column)
      setup_error(fmt::format("dump {}: compute '{}' no longer exists or lost column {}",
                              settings_.id, columns_[c].compute_id, columns_[c].column + 1));
    rows[c] = &comp->local_rows(sim);
    width[c] = comp->local_columns();
    const std::size_t n = rows[c]->size() / static_cast<std::size_t>(width[c]);
    if (counted && n != count)
      runtime_error(fmt::format("dump {} local: the computes give {} and {} rows at step {}",
                                settings_.id, count, n, sim.step));
    count = n;
    counted = true;
  }
  text_.clear();
  fmt::format_to(std::back_inserter(text_), "ITEM: TIMESTEP\n{}\n", sim.step);
  if (!settings_.label.empty())
    fmt::format_to(std::back_inserter(text_), "ITEM: LABEL\n{}\n", settings_.label);
  fmt::format_to(std::back_inserter(text_), "ITEM: NUMBER OF ENTRIES\n{}\nITEM: BOX BOUNDS {}\n",
                 count, sim.box.boundary_text());
  char buf[40];
  for (int d = 0; d < 3; ++d) {
    char* p = put_g(buf, sim.box.lo[d]);
    *p++ = ' ';
    p = put_g(p, sim.box.hi[d]);
    *p++ = '\n';
    text_.append(buf, p);
  }
  fmt::format_to(std::back_inserter(text_), "ITEM: ENTRIES ");
  for (const LocalColumn& c : columns_) fmt::format_to(std::back_inserter(text_), "{} ", c.name);
  text_.push_back('\n');
  const std::size_t row_max = 32 * columns_.size() + 1;
  for (std::size_t r = 0; r < count; ++r) {
    const std::size_t at = text_.size();
    text_.resize(at + row_max);
    char* const start = text_.data() + at;
    char* p = start;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (!rows[c])
        p = put_int(p, static_cast<double>(r + 1));
      else
        p = put_g(p, (*rows[c])[r * static_cast<std::size_t>(width[c]) +
                                static_cast<std::size_t>(columns_[c].column)]);
      *p++ = ' ';
    }
    *p++ = '\n';
    text_.resize(at + static_cast<std::size_t>(p - start));
  }
  write_dump_text(settings_, file_, path, text_);
}

std::unique_ptr<Dump> make_dump_local(DumpArgs& a) {
  script::ArgReader& args = a.args;
  std::vector<LocalColumn> columns;
  while (!args.done()) {
    const script::Word& w = args.next("a dump local field");
    LocalColumn col;
    col.name = w.text;
    if (w.text == "index") {
      columns.push_back(col);
      continue;
    }
    const compute::PeratomInput in = compute::classify_peratom_input(w.text);
    if (in.kind != compute::PeratomInput::Kind::compute)
      args.fail(w, fmt::format("invalid dump local field '{}' (expected c_ID[i] of a local "
                               "compute or 'index'; servodem has no local fix output)",
                               w.text));
    if (!in.well_formed || in.name.empty())
      args.fail(w, fmt::format("bad compute reference '{}'", w.text));
    core::Compute* comp = a.sim.find_compute(in.name);
    if (!comp) args.fail(w, fmt::format("could not find dump local compute ID '{}'", in.name));
    if (comp->local_columns() == 0)
      args.fail(w, fmt::format("dump local compute '{}' does not compute local values", in.name));
    if (in.index > comp->local_columns() || (in.index == 0 && comp->local_columns() > 1))
      args.fail(w, fmt::format("dump local compute vector is accessed out-of-range: '{}' has "
                               "{} column(s)",
                               in.name, comp->local_columns()));
    col.compute_id = in.name;
    col.column = in.index == 0 ? 0 : in.index - 1;
    columns.push_back(col);
  }
  if (columns.empty()) args.fail_expected("at least one dump local field");
  return std::make_unique<DumpLocal>(a.settings, std::move(columns));
}

}  // namespace servodem::io
