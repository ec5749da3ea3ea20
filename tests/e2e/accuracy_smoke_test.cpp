// The speed-against-accuracy study (examples/accuracy/study.py) in its one-point version:
// one impact at 0.5 % and 20 % of the Rayleigh time and a 100-sphere servo at 10 % and 20 %,
// against the real binary, in a few seconds. Skipped where python3 is not installed.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "e2e_support.h"

TEST_CASE("accuracy study: the --quick run writes its tables") {
  if (std::system("python3 -c 'import sys' > /dev/null 2>&1") != 0) {
    MESSAGE("python3 not found: accuracy study smoke test skipped");
    return;
  }
  e2e::TempDir dir;
  const std::string cmd = "python3 '" + e2e::repo_root() + "/examples/accuracy/study.py' --quick " +
                          "--binary '" + e2e::binary() + "' --out '" + dir.path().string() +
                          "' > '" + (dir.path() / "study.log").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  INFO(dir.read("study.log"));
  REQUIRE(rc == 0);
  REQUIRE(dir.exists("results.md"));
  const std::string md = dir.read("results.md");
  CHECK(md.find("| 0.5 | 20 % |") != std::string::npos);
  CHECK(md.find("| dt / t_R | 20 % |") != std::string::npos);
  CHECK(md.find("nan") == std::string::npos);
}
