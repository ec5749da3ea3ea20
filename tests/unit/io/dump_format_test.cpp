// Dump formatting pieces: %g digits as printf prints them, file names, time-series index
// names, the VTK array layout LIGGGHTS uses, the progress text.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "io/dump_base.h"
#include "io/dump_custom.h"
#include "io/dump_custom_vtk.h"
#include "io/progress.h"

using namespace servodem;

namespace {
std::string printf_g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
io::DumpColumn col(const std::string& name, bool integer = false) {
  return {name, integer, nullptr};
}
}  // namespace

TEST_CASE("append_g prints exactly what printf %g prints") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> expo(-320, 308);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const double v = mant(rng) * std::pow(10.0, expo(rng));
    if (!std::isfinite(v)) continue;
    std::string out;
    io::append_g(out, v);
    REQUIRE(out == printf_g(v));
    ++checked;
  }
  for (double v : {0.0, -0.0, 1.0, 0.1, 1e-5, 1e-4, 123456.0, 1234567.0, 0.00012345678, 5e-324,
                   1.7976931348623157e308, 0.05, -0.05, 0.12, 2.5e3, 999999.5, 9.9999995e-5}) {
    std::string out;
    io::append_g(out, v);
    CHECK(out == printf_g(v));
  }
  std::string inf;
  io::append_g(inf, std::numeric_limits<double>::infinity());
  CHECK(inf == printf_g(std::numeric_limits<double>::infinity()));
  CHECK(checked > 190000);
}

TEST_CASE("snapshot file names replace * by the step, optionally zero-padded") {
  CHECK(io::snapshot_path("post/dump*.liggghts", 2400) == "post/dump2400.liggghts");
  CHECK(io::snapshot_path("post/dump*.liggghts", 24, 6) == "post/dump000024.liggghts");
  CHECK(io::snapshot_path("one.txt", 24) == "one.txt");
  CHECK(io::is_multifile("a*.vtk"));
  CHECK_FALSE(io::is_multifile("a.vtk"));
}

TEST_CASE("time-series index names: .vtk.series for legacy VTK, .pvd for XML") {
  CHECK(io::TimeSeriesIndex("post/x_*.vtk").path() == "post/x.vtk.series");
  CHECK(io::TimeSeriesIndex("post/particles*.vtp").path() == "post/particles.pvd");
  CHECK(io::TimeSeriesIndex("mesh-*.vtu").path() == "mesh.pvd");
  CHECK(io::TimeSeriesIndex("*.vtk").path() == "series.vtk.series");
  CHECK(io::TimeSeriesIndex("post/x.vtk").path().empty());      // one file: no series
  CHECK(io::TimeSeriesIndex("post/dump*.txt").path().empty());  // not VTK
}

TEST_CASE("time-series index files list the snapshots relative to the index") {
  const auto dir = std::filesystem::temp_directory_path() / "servodem_series_test";
  std::filesystem::create_directories(dir);
  io::TimeSeriesIndex json((dir / "x_*.vtk").string());
  json.add((dir / "x_0.vtk").string(), 0.0);
  json.add((dir / "x_100.vtk").string(), 0.002);
  std::ifstream in(json.path());
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() ==
        "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n    { \"name\" : \"x_0.vtk\", "
        "\"time\" : 0 },\n"
        "    { \"name\" : \"x_100.vtk\", \"time\" : 0.002 }\n  ]\n}\n");
  io::TimeSeriesIndex pvd((dir / "p*.vtp").string());
  pvd.add((dir / "p5.vtp").string(), 1e-4);
  std::ifstream in2(pvd.path());
  std::stringstream s2;
  s2 << in2.rdbuf();
  CHECK(s2.str().find("<DataSet timestep=\"0.0001\" group=\"\" part=\"0\" file=\"p5.vtp\"/>") !=
        std::string::npos);
  CHECK(s2.str().rfind("<VTKFile type=\"Collection\"", std::string::npos) != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the time-series index is rewritten at powers of two and brought up to date by flush") {
  const auto dir = std::filesystem::temp_directory_path() / "servodem_series_flush_test";
  std::filesystem::create_directories(dir);
  const auto entries = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::size_t n = 0;
    for (std::size_t at = text.find("\"name\""); at != std::string::npos;
         at = text.find("\"name\"", at + 1))
      ++n;
    return n;
  };
  std::string path;
  {
    io::TimeSeriesIndex index((dir / "x_*.vtk").string());
    path = index.path();
    const int written_after[] = {1, 2, 2, 4, 4, 4, 4, 8, 8};  // the file after each add
    for (int k = 0; k < 9; ++k) {
      index.add((dir / ("x_" + std::to_string(100 * k) + ".vtk")).string(), 0.001 * k);
      CHECK(entries(path) == static_cast<std::size_t>(written_after[k]));
    }
    index.flush();
    CHECK(entries(path) == 9);
    index.add((dir / "x_900.vtk").string(), 0.009);
    CHECK(entries(path) == 9);
  }  // the destructor flushes what a run that ended early had not written
  CHECK(entries(path) == 10);
  std::filesystem::remove_all(dir);
}

TEST_CASE("custom/vtk arrays follow LIGGGHTS' order and merge x/y/z triples") {
  // The LIGGGHTS tutorial line: id type type x y z ix iy iz vx vy vz fx fy fz omegax omegay omegaz
  // radius
  std::vector<io::DumpColumn> cols = {
      col("radius"), col("id", true), col("type", true), col("x"),        col("y"),
      col("z"),      col("ix", true), col("iy", true),   col("iz", true), col("vx"),
      col("vy"),     col("vz"),       col("fx"),         col("fy"),       col("fz"),
      col("omegax"), col("omegay"),   col("omegaz"),     col("v_ke"),     col("c_n")};
  const auto arrays = io::vtk_arrays_for(cols);
  std::vector<std::string> names;
  for (const auto& a : arrays) names.push_back(a.name);
  CHECK(names ==
        std::vector<std::string>{"id", "type", "i", "v", "f", "radius", "omega", "ke", "c_n"});
  CHECK(arrays[2].integer);
  CHECK(arrays[2].columns.size() == 3);
  CHECK(arrays[5].columns.size() == 1);
  // An incomplete triple stays scalar under its own name.
  const auto partial = io::vtk_arrays_for({col("x"), col("y"), col("z"), col("vx"), col("vz")});
  REQUIRE(partial.size() == 2);
  CHECK(partial[0].name == "vx");
  CHECK(partial[1].name == "vz");
}

TEST_CASE("progress text: steps, rate, time left") {
  CHECK(io::ProgressLine::text(500, 2000, 10.0, 1000) ==
        "step 500/2000 (25.0%)  5e+04 particle-steps/s  0:00:30 left");
  CHECK(io::ProgressLine::text(0, 10, 0.0, 5) ==
        "step 0/10 (0.0%)  0 particle-steps/s  0:00:00 left");
}
