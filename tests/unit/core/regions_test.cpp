// Region geometry: inside tests, whole-sphere fits (insertion's all_in) on both sides,
// bounding boxes and volumes of cone, prism, plane, union and intersect, and the style
// factories' argument checks.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/region_styles.h"
#include "util/error.h"

using servodem::Vec3;
using namespace servodem::core;

namespace {

std::unique_ptr<Region> make(
    const std::string& line,
    const std::map<std::string, std::unique_ptr<Region>>* regions = nullptr,
    const Box* box = nullptr) {
  // "STYLE arg …" as a script line after `region ID`.
  std::vector<servodem::script::Word> words;
  std::size_t start = 0;
  while (start < line.size()) {
    std::size_t end = line.find(' ', start);
    if (end == std::string::npos) end = line.size();
    words.push_back({line.substr(start, end - start), {}, false});
    start = end + 1;
  }
  servodem::script::Word command{"region", {}, false};
  servodem::script::ArgReader args(command, words);
  RegionStyles styles = region_styles();
  const std::string style = args.next("a style").text;
  Box none;
  RegionArgs a{box ? *box : none, args, regions};
  auto r = styles.find(style)->second(a);
  read_region_keywords(*r, args);
  return r;
}

std::string error_of(const std::string& line,
                     const std::map<std::string, std::unique_ptr<Region>>* regions = nullptr) {
  try {
    make(line, regions);
  } catch (const servodem::Error& e) {
    return e.message();
  }
  return "no error";
}

}  // namespace

TEST_CASE("region cone: inside, fits, box and volume") {
  auto c = make("cone z 1 2 0.5 0.1 0 2");  // radius 0.5 at z 0 narrowing to 0.1 at z 2
  CHECK(c->inside({1, 2, 0}));
  CHECK(c->inside({1.5, 2, 0}));  // on the rim of the base
  CHECK_FALSE(c->inside({1.51, 2, 0}));
  CHECK(c->inside({1.29, 2, 1}));  // radius 0.3 at mid height
  CHECK_FALSE(c->inside({1.31, 2, 1}));
  CHECK_FALSE(c->inside({1, 2, 2.01}));
  CHECK(c->contains_sphere({1, 2, 1}, 0.2));
  // Mid height: the slanted side is 0.3 cos(atan(0.2)) = 0.2942 m from the axis.
  CHECK(c->contains_sphere({1, 2, 1}, 0.29));
  CHECK_FALSE(c->contains_sphere({1, 2, 1}, 0.295));
  CHECK_FALSE(c->contains_sphere({1, 2, 0.1}, 0.2));  // through the base
  CHECK(c->avoids_sphere({1, 2, -0.3}, 0.29));
  CHECK_FALSE(c->avoids_sphere({1, 2, -0.3}, 0.31));
  CHECK(c->avoids_sphere({2, 2, 0}, 0.49));
  CHECK_FALSE(c->avoids_sphere({2, 2, 0}, 0.51));
  Vec3 lo, hi;
  REQUIRE(c->bounding_box(lo, hi));
  CHECK(lo == Vec3{0.5, 1.5, 0});
  CHECK(hi == Vec3{1.5, 2.5, 2});
  CHECK(c->volume() == doctest::Approx(std::numbers::pi * 2 * (0.25 + 0.05 + 0.01) / 3));

  // Axis x: the centre is (y, z); axis y: (x, z).
  CHECK(make("cone x 1 2 0.5 0.5 0 1")->inside({0.5, 1.4, 2}));
  CHECK(make("cone y 1 2 0.5 0.5 0 1")->inside({1.4, 0.5, 2}));
  CHECK_FALSE(make("cone y 1 2 0.5 0.5 0 1")->inside({0.5, 1.4, 2}));
  // lo > hi: accepted as by LIGGGHTS, and empty.
  auto empty = make("cone z 0 0 1 1 1 -1");
  CHECK_FALSE(empty->inside({0, 0, 0}));
  CHECK(empty->volume() == 0.0);

  auto out = make("cone z 1 2 0.5 0.1 0 2 side out");
  CHECK_FALSE(out->inside({1, 2, 1}));
  CHECK(out->inside({3, 2, 1}));
  CHECK_FALSE(out->bounding_box(lo, hi));
  CHECK(out->contains_sphere({2, 2, 0}, 0.49));
}

TEST_CASE("region prism: tilted faces, fits, box and volume") {
  // The unit cube sheared by xy = 0.5: the top face (y = 1) starts at x = 0.5.
  auto p = make("prism 0 1 0 1 0 1 0.5 0 0");
  CHECK(p->inside({0.5, 0.5, 0.5}));
  CHECK(p->inside({1.4, 0.9, 0.5}));
  CHECK_FALSE(p->inside({0.1, 0.9, 0.5}));
  CHECK_FALSE(p->inside({1.1, 0.1, 0.5}));
  // The slanted face x = 0.5 y: from (0.6, 0.5) it is 0.35 cos(atan 0.5) = 0.3130 m away.
  CHECK(p->contains_sphere({0.6, 0.5, 0.5}, 0.3));
  CHECK_FALSE(p->contains_sphere({0.6, 0.5, 0.5}, 0.32));
  CHECK_FALSE(p->contains_sphere({0.75, 0.5, 0.05}, 0.1));  // through the bottom
  CHECK(p->avoids_sphere({0.75, 0.5, 1.2}, 0.19));
  CHECK_FALSE(p->avoids_sphere({0.75, 0.5, 1.2}, 0.21));
  // Off a corner: (2, 1, 1) is the corner (1.5, 1, 1) plus 0.5 in x.
  CHECK(p->avoids_sphere({2, 1, 1}, 0.49));
  CHECK_FALSE(p->avoids_sphere({2, 1, 1}, 0.51));
  Vec3 lo, hi;
  REQUIRE(p->bounding_box(lo, hi));
  CHECK(lo == Vec3{0, 0, 0});
  CHECK(hi == Vec3{1.5, 1, 1});
  CHECK(p->volume() == doctest::Approx(1.0));

  // Negative tilts widen the box downwards.
  auto q = make("prism 0 2 0 1 0 1 -0.5 0.3 -0.2");
  REQUIRE(q->bounding_box(lo, hi));
  CHECK(lo.x == doctest::Approx(-0.5));
  CHECK(hi.x == doctest::Approx(2.3));
  CHECK(lo.y == doctest::Approx(-0.2));
  CHECK(q->volume() == doctest::Approx(2.0));
}

TEST_CASE("region plane: the normal's side, unbounded") {
  auto p = make("plane 0 0 1 0 0 -2");  // z <= 1
  CHECK(p->inside({5, 5, 1}));
  CHECK(p->inside({5, 5, 0}));
  CHECK_FALSE(p->inside({5, 5, 1.01}));
  CHECK(p->contains_sphere({0, 0, 0.5}, 0.5));
  CHECK_FALSE(p->contains_sphere({0, 0, 0.5}, 0.51));
  CHECK(p->avoids_sphere({0, 0, 1.5}, 0.5));
  Vec3 lo, hi;
  CHECK_FALSE(p->bounding_box(lo, hi));
  CHECK(std::isinf(p->volume()));
}

TEST_CASE("region union and intersect: sides of the parts, boxes, volumes") {
  std::map<std::string, std::unique_ptr<Region>> regions;
  regions["a"] = make("sphere 0 0 0 1");
  regions["b"] = make("sphere 1.5 0 0 1");
  regions["h"] = make("plane 0 0 0 0 0 1");                      // z >= 0
  regions["o"] = make("block -0.5 0.5 -0.5 0.5 -5 5 side out");  // |x| or |y| > 0.5
  auto u = make("union 2 a b", &regions);
  auto i = make("intersect 2 a b", &regions);
  CHECK(u->inside({-0.9, 0, 0}));
  CHECK(u->inside({2.4, 0, 0}));
  CHECK_FALSE(u->inside({0.75, 0.9, 0}));
  CHECK(i->inside({0.75, 0, 0}));
  CHECK_FALSE(i->inside({-0.9, 0, 0}));
  Vec3 lo, hi;
  REQUIRE(u->bounding_box(lo, hi));
  CHECK(lo == Vec3{-1, -1, -1});
  CHECK(hi == Vec3{2.5, 1, 1});
  REQUIRE(i->bounding_box(lo, hi));
  CHECK(lo == Vec3{0.5, -1, -1});
  CHECK(hi == Vec3{1, 1, 1});
  // The lens of two unit balls 1.5 apart: 2 pi (2 - d/2)^2 (4 + d/2) / 12 ... = pi/12 (4+d)(2-d)^2.
  const double lens = std::numbers::pi / 12 * (4 + 1.5) * 0.25;
  CHECK(i->volume() == doctest::Approx(lens).epsilon(1e-3));
  CHECK(u->volume() == doctest::Approx(2 * 4.0 / 3 * std::numbers::pi - lens).epsilon(1e-3));
  // Whole spheres: in one part of a union; in every part of an intersection.
  CHECK(u->contains_sphere({0, 0, 0}, 0.9));
  CHECK_FALSE(u->contains_sphere({0, 0, 0}, 1.1));
  CHECK(i->contains_sphere({0.75, 0, 0}, 0.2));
  CHECK_FALSE(i->contains_sphere({0.75, 0, 0}, 0.3));
  CHECK(u->avoids_sphere({0.75, 2, 0}, 0.3));
  CHECK_FALSE(u->avoids_sphere({0.75, 2, 0}, 1.5));

  // A part's own side counts; an unbounded part leaves the intersection bounded by the rest.
  auto half = make("intersect 3 a h o", &regions);
  CHECK(half->inside({0.7, 0, 0.1}));
  CHECK_FALSE(half->inside({0.7, 0, -0.1}));
  CHECK_FALSE(half->inside({0.2, 0.2, 0.1}));
  REQUIRE(half->bounding_box(lo, hi));
  CHECK(lo == Vec3{-1, -1, -1});
  auto unbounded = make("union 2 a h", &regions);
  CHECK_FALSE(unbounded->bounding_box(lo, hi));
  CHECK(std::isinf(unbounded->volume()));
  auto outside = make("union 2 a b side out", &regions);
  CHECK(outside->inside({0.75, 0.9, 0}));
  CHECK_FALSE(outside->bounding_box(lo, hi));
  CHECK(outside->contains_sphere({0.75, 2, 0}, 0.3));
}

TEST_CASE("region block, cylinder, sphere: whole spheres outside (side out) are exact") {
  auto b = make("block 0 1 0 1 0 1 side out");
  CHECK(b->contains_sphere({1.5, 0.5, 0.5}, 0.5));
  CHECK_FALSE(b->contains_sphere({1.5, 0.5, 0.5}, 0.51));
  // Off an edge: (1.3, 1.4) is 0.5 from the edge (1, 1).
  CHECK(b->contains_sphere({1.3, 1.4, 0.5}, 0.49));
  CHECK_FALSE(b->contains_sphere({1.3, 1.4, 0.5}, 0.51));
  CHECK_FALSE(b->contains_sphere({0.5, 0.5, 0.5}, 0.01));
  auto c = make("cylinder z 0 0 1 0 1 side out");
  CHECK(c->contains_sphere({1.5, 0, 0.5}, 0.5));
  CHECK_FALSE(c->contains_sphere({1.5, 0, 0.5}, 0.51));
  CHECK(c->contains_sphere({0, 0, 1.5}, 0.5));
  CHECK_FALSE(c->contains_sphere({0, 0, 1.5}, 0.51));
  // Off the rim: (1.3, 0, 1.4) is 0.5 from the rim point (1, 0, 1).
  CHECK(c->contains_sphere({1.3, 0, 1.4}, 0.49));
  CHECK_FALSE(c->contains_sphere({1.3, 0, 1.4}, 0.51));
  auto s = make("sphere 0 0 0 1 side out");
  CHECK(s->contains_sphere({2, 0, 0}, 1));
  CHECK_FALSE(s->contains_sphere({2, 0, 0}, 1.01));
}

TEST_CASE("region factories: LIGGGHTS' argument rules") {
  std::map<std::string, std::unique_ptr<Region>> regions;
  regions["a"] = make("sphere 0 0 0 1");
  CHECK(error_of("cone z 0 0 -1 1 0 1") == "illegal radius in region cone: must be >= 0");
  CHECK(error_of("cone z 0 0 0 0 0 1") == "illegal radius in region cone: both radii are 0");
  CHECK(error_of("cone z 0 0 1 1 1 1") == "illegal cone length in region cone: lo = hi");
  CHECK(error_of("prism 0 1 0 0 0 1 0 0 0") == "illegal region prism: ylo >= yhi");
  CHECK(error_of("plane 0 0 0 0 0 0") == "illegal region plane: the normal is zero");
  CHECK(error_of("union 1 a", &regions) == "region union needs at least 2 sub-regions");
  CHECK(error_of("intersect 2 a b", &regions) == "region intersect: region 'b' does not exist");
  CHECK(error_of("cone z 0 0 1 1 0 1 units lattice").find("units lattice") == 0);
  Box box;
  box.defined = true;
  box.lo = {-1, -1, -1};
  box.hi = {1, 1, 1};
  // LIGGGHTS 3.8's cone: the high end is the box face after lo EDGE, and for INF on y.
  Vec3 lo, hi;
  REQUIRE(make("cone y 0 0 0.2 0.9 EDGE 0", nullptr, &box)->bounding_box(lo, hi));
  CHECK(hi.y == 1.0);
  REQUIRE(make("cone y 0 0 0.2 0.9 -0.5 INF", nullptr, &box)->bounding_box(lo, hi));
  CHECK(hi.y == 1.0);
  REQUIRE(make("cone z 0 0 0.2 0.9 -0.5 INF", nullptr, &box)->bounding_box(lo, hi));
  CHECK(hi.z == 1e300);
  CHECK_THROWS(make("cone z 0 0 0.2 0.9 -0.5 EDGE", nullptr, &box));
  // Tilts need each sheared dimension bounded at one end at least.
  CHECK_NOTHROW(make("prism -1 1 INF 1 -1 1 0.1 0.2 0.3", nullptr, &box));
  // An INF bound is LIGGGHTS' 1e20 m: faces and distances stay finite (its round-off at
  // the far end, where yhi - 1e20 is lost, is LIGGGHTS' too).
  auto tall = make("prism -1 1 INF 1 -1 1 0.1 0 0", nullptr, &box);
  CHECK(tall->inside({0, -1e6, 0}));
  CHECK(tall->contains_sphere({0, -5, 0}, 0.5));
  CHECK_FALSE(tall->contains_sphere({0, -5, 0}, 1.01));
  CHECK(tall->avoids_sphere({0, -5, 1.6}, 0.5));
  CHECK_FALSE(tall->avoids_sphere({0, -5, 1.6}, 0.7));
  try {
    make("prism INF INF 0 1 0 1 0.1 0 0", nullptr, &box);
    CHECK(false);
  } catch (const servodem::Error& e) {
    CHECK(std::string(e.message()).find("xy tilt needs x bounded") != std::string::npos);
  }
}
