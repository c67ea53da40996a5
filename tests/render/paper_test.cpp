#include <catch2/catch.hpp>

#include "offtrack/base/error.hpp"
#include "offtrack/render/paper.hpp"

using namespace offtrack::render;
using Catch::Matchers::Contains;

TEST_CASE("render.paper.iso_and_ansi_sizes_are_exact") {
  const Paper a4 = parse_paper("A4");
  CHECK(a4.short_mm == 210);
  CHECK(a4.long_mm == 297);
  CHECK(parse_paper("a0").long_mm == 1189);
  const Paper letter = parse_paper("letter");
  CHECK(letter.name == "Letter");
  CHECK(letter.short_mm == 215.9);
  CHECK(letter.long_mm == 279.4);
  const Paper tabloid = parse_paper("Tabloid");
  CHECK(tabloid.short_mm == 279.4);
  CHECK(tabloid.long_mm == 431.8);
  const Paper d = parse_paper("ansi-d");
  CHECK(d.name == "ANSI D");
  CHECK(d.short_mm == Approx(558.8).epsilon(1e-15));
  CHECK(d.long_mm == Approx(863.6).epsilon(1e-15));
  CHECK(parse_paper("ANSI E").long_mm == Approx(1117.6).epsilon(1e-15));
  CHECK(parse_paper("ansi_b").name == "ANSI B");
}

TEST_CASE("render.paper.orientation_and_drawable_area") {
  PageSetup page{parse_paper("A3"), Orientation::landscape, {10, 10, 15, 5}};
  CHECK(page.width_mm() == 420);
  CHECK(page.height_mm() == 297);
  const PaperRect d = page.drawable();
  CHECK(d.x == 10);
  CHECK(d.y == 15);
  CHECK(d.width == 400);
  CHECK(d.height == 277);
  page.orientation = parse_orientation("Portrait");
  CHECK(page.width_mm() == 297);
}

TEST_CASE("render.paper.unknown_name_lists_known_sizes") {
  try {
    parse_paper("A7", {"sheet.toml", 3, 9}, "page.paper");
    FAIL("no error");
  } catch (const offtrack::InputError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains("sheet.toml:3:9"));
    CHECK_THAT(msg, Contains("page.paper"));
    CHECK_THAT(msg, Contains("unknown paper size \"A7\""));
    CHECK_THAT(msg, Contains("A4"));
    CHECK_THAT(msg, Contains("ANSI D"));
    CHECK_THAT(msg, Contains("Tabloid"));
  }
  CHECK_THROWS_WITH(parse_paper("ansi-f"), Contains("did you mean"));
  CHECK_THROWS_AS(parse_orientation("sideways"), offtrack::InputError);
}

TEST_CASE("render.paper.margins_must_leave_room") {
  PageSetup page{parse_paper("A4"), Orientation::portrait, {150, 100, 10, 10}};
  CHECK_THROWS_WITH(validate(page), Contains("no drawable area"));
  page.margins = {-1, 10, 10, 10};
  CHECK_THROWS_WITH(validate(page), Contains(">= 0"));
  page.margins = {};
  CHECK_NOTHROW(validate(page));
}
