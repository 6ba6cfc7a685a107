// draw --support-region: the exact geometry behind the picture (the region
// cut to the frame, where the centre of mass lies) against hand-derived
// regions (docs/derivations.md), and the command: valid PNG and SVG for
// polygon, interval, unbounded, empty and everywhere regions, bad output
// paths refused (exit 64) before anything is computed.
#include "draw/region_view.h"
#include "test_support.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/draw.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <unistd.h>

using namespace wrenchcert;
using internal::Placement;
namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/";

Rational Q(const char* s) { return *parse_rational(s); }
RVec P(const char* x) { return {Q(x)}; }
RVec P(const char* x, const char* y) { return {Q(x), Q(y)}; }

SupportRegion region_of(const Model& m) {
  AnalyzeOptions o;
  o.quality = true;
  Analysis a = analyze(m, o);
  EXPECT_TRUE(a.quality && a.quality->support_region.available());
  return *a.quality->support_region.value;
}

SupportRegion region_of(const std::string& rel) { return region_of(load_case(kCases + rel)); }

Rational twice_area(const std::vector<RVec>& poly) {
  Rational s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const RVec& a = poly[i];
    const RVec& b = poly[(i + 1) % poly.size()];
    s += a[0] * b[1] - a[1] * b[0];
  }
  return s;
}

TEST(SupportRegionView, TableSquareCutAndPlacement) {
  // spatial_table_four_legs: the square |x|, |y| <= 1 (docs/derivations.md#spatial_table_four_legs).
  SupportRegion r = region_of("quality/spatial_table_four_legs.json");
  auto cut = internal::clip_region(r, P("-5", "-5"), P("5", "5"));
  EXPECT_EQ(std::set<RVec>(cut.begin(), cut.end()),
            (std::set<RVec>{P("-1", "-1"), P("1", "-1"), P("1", "1"), P("-1", "1")}));
  EXPECT_EQ(twice_area(cut), 8);  // counter-clockwise, area 4
  // A frame that cuts the square: [0, 3] x [-1/2, 1/2].
  cut = internal::clip_region(r, P("0", "-1/2"), P("3", "1/2"));
  EXPECT_EQ(std::set<RVec>(cut.begin(), cut.end()),
            (std::set<RVec>{P("0", "-1/2"), P("1", "-1/2"), P("1", "1/2"), P("0", "1/2")}));
  EXPECT_EQ(internal::place_in_region(r, P("0", "0")), Placement::inside);
  EXPECT_EQ(internal::place_in_region(r, P("1", "1/3")), Placement::boundary);
  EXPECT_EQ(internal::place_in_region(r, P("-1", "-1")), Placement::boundary);
  EXPECT_EQ(internal::place_in_region(r, P("1.0000000000000000000001", "0")), Placement::outside);
}

TEST(SupportRegionView, CantileverUnboundedCut) {
  // spatial_cantilever: conv{(0,1), (0,-1)} + cone{(1,1), (1,-1)}, i.e.
  // x >= 0, -1 - x <= y <= 1 + x (docs/derivations.md#spatial_cantilever).
  SupportRegion r = region_of("quality/spatial_cantilever.json");
  ASSERT_EQ(r.kind, RegionKind::unbounded);
  auto cut = internal::clip_region(r, P("-1", "-2"), P("2", "2"));
  EXPECT_EQ(std::set<RVec>(cut.begin(), cut.end()),
            (std::set<RVec>{P("0", "-1"), P("1", "-2"), P("2", "-2"), P("2", "2"), P("1", "2"), P("0", "1")}));
  EXPECT_GT(twice_area(cut), 0);
  EXPECT_EQ(internal::place_in_region(r, P("1", "0")), Placement::inside);
  EXPECT_EQ(internal::place_in_region(r, P("0", "0")), Placement::boundary);
  EXPECT_EQ(internal::place_in_region(r, P("1", "2")), Placement::boundary);
  EXPECT_EQ(internal::place_in_region(r, P("1", "5/2")), Placement::outside);
  EXPECT_EQ(internal::place_in_region(r, P("-1", "0")), Placement::outside);
}

TEST(SupportRegionView, IntervalsEmptyAndEverywhere) {
  // planar_cantilever: x >= 0; planar_box_on_floor_quality: [-1, 1];
  // planar_frictionless_slope_quality: empty; planar_four_frictionless_force_closure: everywhere.
  SupportRegion half = region_of("quality/planar_cantilever.json");
  EXPECT_EQ(internal::clip_region(half, P("-1"), P("2")), (std::vector<RVec>{P("0"), P("2")}));
  EXPECT_EQ(internal::place_in_region(half, P("0")), Placement::boundary);
  SupportRegion box = region_of("quality/planar_box_on_floor_quality.json");
  EXPECT_EQ(internal::clip_region(box, P("-2"), P("2")), (std::vector<RVec>{P("-1"), P("1")}));
  EXPECT_TRUE(internal::clip_region(box, P("2"), P("3")).empty());
  SupportRegion none = region_of("quality/planar_frictionless_slope_quality.json");
  EXPECT_TRUE(internal::clip_region(none, P("-1"), P("1")).empty());
  EXPECT_EQ(internal::place_in_region(none, P("0")), Placement::outside);
  SupportRegion all = region_of("quality/planar_four_frictionless_force_closure.json");
  EXPECT_EQ(internal::clip_region(all, P("-1"), P("1")), (std::vector<RVec>{P("-1"), P("1")}));
  EXPECT_EQ(internal::place_in_region(all, P("1000")), Placement::inside);
}

TEST(SupportRegionView, CentreOfMassDecidedExactlyNotInDouble) {
  // The box on its floor corners x = -1, 1, centre of mass 10^-22 beyond the
  // right corner: outside, though in double it is the corner itself.
  Model m = parse_case(R"J({"dimension": 2,
      "object": {"center_of_mass": ["1.0000000000000000000001", 0], "weight": 1, "gravity_direction": [0, -1]},
      "friction": {"mu": "1/2"},
      "contacts": [{"kind": "environment", "position": [-1, -1], "normal": [0, 1]},
                   {"kind": "environment", "position": [1, -1], "normal": [0, 1]}]})J",
                       "beyond.json");
  SupportRegion r = region_of(m);
  ASSERT_EQ(r.kind, RegionKind::interval);
  ASSERT_EQ(r.vertices.back(), P("1"));
  const RVec com = internal::project(m.center_of_mass, r.axes);
  EXPECT_EQ(to_double(com[0]), to_double(r.vertices.back()[0]));
  EXPECT_EQ(internal::place_in_region(r, com), Placement::outside);
}

TEST(SupportRegionView, FrameHoldsEverythingInTheAspect) {
  Model m = load_case(kCases + "quality/spatial_cantilever.json");
  SupportRegion r = region_of(m);
  const auto f = internal::region_frame(m, r, Rational(3, 2));
  EXPECT_EQ((f.hi[0] - f.lo[0]) / (f.hi[1] - f.lo[1]), Rational(3, 2));
  for (const auto& c : m.contacts) {
    const RVec u = internal::project(c.position, r.axes);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LT(f.lo[i], u[i]);
      EXPECT_GT(f.hi[i], u[i]);
    }
  }
}

struct ShellRun {
  int status;
  std::string out, err;
};

class DrawCli : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("wrenchcert_region_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "work");
    fs::create_directories(dir / "scratch");
  }
  void TearDown() override { fs::remove_all(dir); }
  ShellRun sh(const std::string& cmd) {
    auto r = testing_support::run_shell(dir / "work", dir / "scratch", cmd);
    return {r.status, r.out, r.err};
  }
  std::string file(const std::string& name) { return testing_support::read_file((dir / "work" / name).string()); }
};

TEST_F(DrawCli, EveryKindOfRegionGivesAPicture) {
  const std::vector<std::pair<std::string, RegionKind>> cases{
      {"quality/spatial_table_four_legs.json", RegionKind::polygon},
      {"quality/planar_box_on_floor_quality.json", RegionKind::interval},
      {"quality/spatial_cantilever.json", RegionKind::unbounded},
      {"quality/planar_cantilever.json", RegionKind::unbounded},
      {"spatial_pinch_with_rest.json", RegionKind::unbounded},  // a half-plane
      {"quality/planar_frictionless_slope_quality.json", RegionKind::empty},
      {"quality/planar_four_frictionless_force_closure.json", RegionKind::everywhere},
      {"spatial_four_finger_force_closure.json", RegionKind::everywhere}};
  for (const auto& [rel, kind] : cases) {
    EXPECT_EQ(region_of(rel).kind, kind) << rel;
    ShellRun r = sh("\"$W\" draw \"" + kCases + rel + "\" --support-region r.png");
    EXPECT_EQ(r.status, 0) << rel << ": " << r.err;
    EXPECT_EQ(r.out, "wrote r.png\n");
    EXPECT_EQ(file("r.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << rel;
    r = sh("\"$W\" draw \"" + kCases + rel + "\" --support-region r.svg --width 640 --height 480");
    EXPECT_EQ(r.status, 0) << rel << ": " << r.err;
    const std::string svg = file("r.svg");
    EXPECT_NE(svg.substr(0, 200).find("<svg"), std::string::npos) << rel;
    EXPECT_NE(svg.find("width=\"640\""), std::string::npos) << rel;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << rel;
  }
}

TEST_F(DrawCli, BothPicturesAndTheLibraryCall) {
  const std::string c = kCases + "quality/planar_cantilever.json";
  ShellRun r = sh("\"$W\" draw \"" + c + "\" --out p.svg --support-region s.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wrote p.svg\nwrote s.png\n");
  EXPECT_NE(file("p.svg").find("<svg"), std::string::npos);
  // The library call without quality measures computes the region itself.
  Model m = load_case(c);
  EXPECT_EQ(draw_support_region(m, analyze(m), PictureFormat::png).substr(0, 4), std::string("\x89PNG", 4));
}

TEST_F(DrawCli, BadPathsAreRefusedBeforeComputing) {
  // A matrix-mode case has no support region (exit 2 once drawing starts):
  // a bad path is exit 64 all the same, found before any computing.
  const std::string matrix = kCases + "peers/dexnet_single_point.json";
  const std::string table = kCases + "quality/spatial_table_four_legs.json";
  EXPECT_EQ(sh("\"$W\" draw \"" + matrix + "\" --support-region r.png").status, 2);
  for (const std::string& bad : {"nodir/r.png", "r.jpg", "r"}) {
    EXPECT_EQ(sh("\"$W\" draw \"" + matrix + "\" --support-region " + bad).status, 64) << bad;
    EXPECT_EQ(sh("\"$W\" draw \"" + table + "\" --support-region " + bad).status, 64) << bad;
  }
  EXPECT_EQ(sh("\"$W\" draw \"" + table + "\" --support-region x.png --out x.png").status, 64);  // one file twice
  EXPECT_EQ(sh("cp \"" + table + "\" c.json && \"$W\" draw c.json --support-region c.json").status, 64);  // the input
  ShellRun none = sh("\"$W\" draw \"" + table + "\"");
  EXPECT_EQ(none.status, 64);
  EXPECT_NE(none.err.find("--support-region"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir / "work" / "r.png"));
  // A spatial case still has no polyhedron picture (--out keeps its meaning).
  EXPECT_EQ(sh("\"$W\" draw \"" + table + "\" --out p.png").status, 2);
}

TEST_F(DrawCli, GravityOffTheAxesIsBadInputWithTheReason) {
  ShellRun r = sh(R"(printf '%s' '{"dimension": 2, "object": {"weight": 1, "gravity_direction": [3, -4]}, "friction": {"mu": "1/2"}, "contacts": [{"kind": "environment", "position": [0, -1], "normal": [0, 1]}]}' | "$W" draw - --support-region r.png)");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("coordinate axis"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "work" / "r.png"));
}

}  // namespace
