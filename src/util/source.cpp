#include "util/source.h"

namespace servodem {

std::shared_ptr<const SourceFile> SourceFile::from_text(std::string name, const std::string& text) {
  auto file = std::make_shared<SourceFile>();
  file->name = std::move(name);
  std::string current;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      file->lines.push_back(std::move(current));
      current.clear();
    } else if (c == '\r') {
      // CRLF and lone CR both end a line: scripts written on Windows must still work.
      file->lines.push_back(std::move(current));
      current.clear();
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      current += c;
    }
  }
  if (!current.empty()) file->lines.push_back(std::move(current));
  return file;
}

}  // namespace servodem
