#include "fix/print.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "util/error.h"

namespace servodem::fix {

PrintParams parse_print(FixArgs& a) {
  PrintParams p;
  p.every = a.args.integer("a print interval N");
  if (p.every < 1) a.args.fail(a.args.previous(), "fix print needs an interval N >= 1");
  p.text = a.args.next("the text to print (in quotes)");
  while (!a.args.done()) {
    const std::string kw =
        a.args.choice("a fix print keyword", {"file", "append", "screen", "title"});
    if (kw == "file" || kw == "append") {
      const script::Word& f = a.args.next("a file name");
      p.file = f.text;
      p.file_span = f.span;
      p.append = kw == "append";
    } else if (kw == "screen") {
      p.screen = a.args.yes_no();
    } else {
      p.title = a.args.next("a title (in quotes)").text;
      p.has_title = true;
    }
  }
  return p;
}

FixPrint::FixPrint(FixArgs& a, PrintParams params)
    : core::Fix(a.id, "print", a.groupbit), params_(std::move(params)), substitute_(a.substitute) {
  if (params_.file.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::path(params_.file).parent_path();
  if (!dir.empty() && !fs::exists(dir, ec)) fs::create_directories(dir, ec);
  file_ = std::fopen(params_.file.c_str(), params_.append ? "a" : "w");
  if (!file_)
    throw Error(ErrorKind::io,
                fmt::format("fix {} print: cannot open file '{}': {}", id, params_.file,
                            std::strerror(errno)),
                params_.file_span);
  if (params_.has_title)
    std::fprintf(file_, "%s\n", params_.title.c_str());
  else
    std::fprintf(file_, "# Fix print output for fix %s\n", id.c_str());
  std::fflush(file_);
}

FixPrint::~FixPrint() {
  if (file_) std::fclose(file_);
}

void FixPrint::end_of_step(core::Simulation& sim) {
  if (sim.step % params_.every != 0) return;
  const std::string text = substitute_ ? substitute_(params_.text) : params_.text.text;
  if (file_) {
    std::fprintf(file_, "%s\n", text.c_str());
    std::fflush(file_);
  }
  if (params_.screen) sim.console.to_screen(text + "\n");
}

std::unique_ptr<core::Fix> make_print(FixArgs& a) {
  return std::make_unique<FixPrint>(a, parse_print(a));
}

}  // namespace servodem::fix
