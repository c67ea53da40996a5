#include <catch2/catch.hpp>

#include "offtrack/base/error.hpp"
#include "offtrack/render/scale.hpp"

using namespace offtrack::render;
using Catch::Matchers::Contains;

TEST_CASE("render.scale.parses_metric_and_us_engineering") {
  const Scale m = parse_scale("1:500");
  CHECK(m.system == Scale::System::metric);
  CHECK(m.ratio() == 500);
  CHECK(m.mm_per_m() == 2.0);
  CHECK(parse_scale(" 1 : 250 ").ratio() == 250);
  CHECK(parse_scale("1:1250.5").ratio() == 1250.5);

  for (const char* text : {"1in=40ft", "1 in = 40 ft", "1\"=40'", "1 inch = 40 feet", "1IN=40FT"}) {
    INFO(text);
    const Scale s = parse_scale(text);
    CHECK(s.system == Scale::System::us_engineering);
    CHECK(s.value == 40);
    CHECK(s.ratio() == 480);
  }
  CHECK(parse_scale("1in=40ft").label() == "1 in = 40 ft");
  CHECK(m.label() == "1:500");
  // 1 in = 20 ft: 20 ft (6.096 m) on the ground is 25.4 mm on paper.
  CHECK(parse_scale("1in=20ft").mm_per_m() * 6.096 == Approx(25.4).epsilon(1e-14));
}

TEST_CASE("render.scale.rejects_non_positive_and_garbage") {
  CHECK_THROWS_WITH(parse_scale("1:0"), Contains("positive"));
  CHECK_THROWS_WITH(parse_scale("1:-500"), Contains("positive"));
  CHECK_THROWS_WITH(parse_scale("1in=0ft"), Contains("positive"));
  CHECK_THROWS_WITH(parse_scale("1:inf"), Contains("positive"));
  CHECK_THROWS_WITH(parse_scale("500"), Contains("not a scale"));
  CHECK_THROWS_WITH(parse_scale("1in=40m"), Contains("not a scale"));
  try {
    parse_scale("2:500", {}, "--scale");
    FAIL("no error");
  } catch (const offtrack::InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("option '--scale'"));
    CHECK_THAT(e.hint(), Contains("1:500"));
  }
}

TEST_CASE("render.scale.placement_centres_at_exact_scale") {
  Box world;
  world.extend(Vec2(-10, 0));
  world.extend(Vec2(30, 20));
  const PaperRect area{10, 10, 277, 190};
  const Placement p = place_centred(world, Scale::metric(500), area);
  CHECK(p.to_paper(world.centre()).x() == Approx(148.5));
  CHECK(p.to_paper(world.centre()).y() == Approx(105));
  const Vec2 a = p.to_paper(Vec2(0, 0)), b = p.to_paper(Vec2(10, 0));
  CHECK((b - a).norm() == Approx(20.0).epsilon(1e-15));
}

TEST_CASE("render.scale.fit_reports_excess_and_alternatives") {
  Box world;  // 150 m x 80 m: 300 x 160 mm at 1:500
  world.extend(Vec2(0, 0));
  world.extend(Vec2(150, 80));
  const PageSetup a4{parse_paper("A4"), Orientation::landscape, {}};
  const FitReport r = check_fit(world, Scale::metric(500), a4);
  CHECK_FALSE(r.fits);
  CHECK(r.needed_width_mm == Approx(300));
  CHECK(r.over_width_mm == Approx(23));
  CHECK(r.over_height_mm == 0);
  REQUIRE(r.paper_that_fits);
  CHECK(r.paper_that_fits->paper.name == "A3");
  CHECK(r.paper_that_fits->orientation == Orientation::landscape);
  REQUIRE(r.scale_that_fits);
  CHECK(r.scale_that_fits->ratio() == 1000);
  const std::string msg = r.message(Scale::metric(500), a4);
  CHECK_THAT(msg, Contains("23 mm too wide"));
  CHECK_THAT(msg, Contains("A3 landscape"));
  CHECK_THAT(msg, Contains("1:1000"));

  CHECK(check_fit(world, Scale::metric(1000), a4).fits);

  // A tall drawing on landscape ANSI A: the other orientation of a larger ANSI sheet.
  Box tall;
  tall.extend(Vec2(0, 0));
  tall.extend(Vec2(10, 50));  // 1 in = 20 ft (1:240): 41.7 x 208.3 mm; letter landscape: 195.9 tall
  const PageSetup letter{parse_paper("letter"), Orientation::landscape, {}};
  const FitReport t = check_fit(tall, Scale::feet_per_inch(20), letter);
  CHECK_FALSE(t.fits);
  REQUIRE(t.paper_that_fits);
  CHECK(t.paper_that_fits->paper.name == "ANSI A");
  CHECK(t.paper_that_fits->orientation == Orientation::portrait);
  REQUIRE(t.scale_that_fits);
  CHECK(t.scale_that_fits->value == 30);
}
