#include "fix/print.h"

#include <fmt/format.h>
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
  try {
    file_ = OutputFile(params_.file, params_.append, "file");
  } catch (const Error& e) {
    throw Error(ErrorKind::io, fmt::format("fix {} print: {}", id, e.message()), params_.file_span);
  }
  file_.set_what(fmt::format("fix {} print file", id));
  file_.set_origin(params_.file_span);
  file_.write(params_.has_title ? params_.title + "\n"
                                : fmt::format("# Fix print output for fix {}\n", id));
  file_.flush();
}

FixPrint::~FixPrint() = default;

void FixPrint::end_of_step(core::Simulation& sim) {
  if (sim.step % params_.every != 0) return;
  const std::string text = substitute_ ? substitute_(params_.text) : params_.text.text;
  if (file_.is_open()) {
    file_.set_step_source(&sim.step);
    file_.write(text + "\n");
    file_.flush();
  }
  if (params_.screen) sim.console.to_screen(text + "\n");
}

std::unique_ptr<core::Fix> make_print(FixArgs& a) {
  return std::make_unique<FixPrint>(a, parse_print(a));
}

}  // namespace servodem::fix
