#include <doctest/doctest.h>

#include <cstdio>
#include <string>

#include "util/console.h"

using namespace servodem;

namespace {
// What a Console wrote to its screen, read back from a temporary file.
std::string screen_text(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  return out;
}
}  // namespace

TEST_CASE("a note prints once per kind, located, and is not a warning") {
  auto file = SourceFile::from_text("in.x", "fix s all mesh/surface/stress/servo mode adaptive\n");
  SourceSpan at;
  at.file = file;
  at.line = 1;
  at.column = 42;
  at.length = 4;
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  Console c;
  c.set_screen(f);
  CHECK(c.extension_note("mode adaptive", at));
  CHECK_FALSE(c.extension_note("mode adaptive", at));
  CHECK(c.note_once("other", SourceSpan{}, "plain"));
  CHECK(screen_text(f) ==
        "in.x:1:42: note: servodem extension: LIGGGHTS 3.8 rejects this (mode adaptive)\n"
        "note: plain\n");
  CHECK(c.warning_count() == 0);
  CHECK_FALSE(c.first_use("mode adaptive"));  // the kinds are shared
  CHECK(c.first_use("dump d stress floor"));
  CHECK_FALSE(c.first_use("dump d stress floor"));
  c.set_screen(nullptr);
  std::fclose(f);
}

TEST_CASE("a located warning carries the line and a caret") {
  auto file = SourceFile::from_text("in.x", "fix s all gravity 9.81\n");
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  Console c;
  c.set_screen(f);
  SourceSpan at;
  at.file = file;
  at.line = 1;
  at.column = 11;
  at.length = 7;
  c.warning_at(at, "look here");
  CHECK(screen_text(f) ==
        "WARNING: in.x:1:11: look here\nfix s all gravity 9.81\n          ^~~~~~~\n");
  CHECK(c.warning_count() == 1);
  CHECK(located_text(SourceSpan{}, "bare") == "bare");
  c.set_screen(nullptr);
  std::fclose(f);
}
