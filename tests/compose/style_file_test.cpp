#include <catch2/catch.hpp>

#include "offtrack/base/error.hpp"
#include "offtrack/compose/style_file.hpp"
#include "offtrack/render/style.hpp"

using namespace offtrack::render;
using namespace offtrack::compose;
using Catch::Matchers::Contains;

namespace {

const std::string shipped_styles = std::string(OFFTRACK_SOURCE_DIR) + "/styles";

/// The message of the InputError that reading `text` (named "bad.toml") throws.
std::string error_of(const std::string& text) {
  try {
    read_style_string(text, "bad.toml");
  } catch (const offtrack::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("compose.style_file.shipped_styles_read_and_cover_every_role") {
  for (const char* name : {"aashto", "report", "draft"}) {
    INFO(name);
    const Style s = read_style(find_style(name, shipped_styles));
    CHECK(s.name == name);
    CHECK(s.roles.size() == known_roles().size());
    for (const std::string& r : known_roles()) CHECK_NOTHROW(s.role(r));
  }
  const Style aashto = read_style(find_style("aashto", shipped_styles));
  CHECK_FALSE(aashto.background);  // transparent, for film
  CHECK(aashto.role("vehicle_outline").stroke == Rgba{0, 0, 0, 255});
  CHECK(aashto.role("envelope_fill").fill);
  CHECK_FALSE(aashto.role("envelope_fill").stroke.visible());
  CHECK(aashto.role("outer_front_wheel_path").dash_mm == std::vector<double>{4.0, 1.5});
  CHECK(aashto.role("title_text").font == FontFace::bold);
  const Style report = read_style(find_style("report", shipped_styles));
  REQUIRE(report.background);
  CHECK(*report.background == Rgba{255, 255, 255, 255});
  const Style draft = read_style(find_style("draft", shipped_styles));
  CHECK(draft.grid);
  CHECK(draft.role("envelope_fill").hatch);
}

TEST_CASE("compose.style_file.defaults_table_applies_to_unlisted_roles") {
  const Style s = read_style_string(
      "[defaults]\nline_width_mm = 0.5\nstroke = \"#ff000080\"\n"
      "[role.curve]\nline_width_mm = 0.1\n",
      "t.toml");
  CHECK(s.name == "t");
  CHECK(s.role("grid").line_width_mm == 0.5);
  CHECK(s.role("grid").stroke == Rgba{255, 0, 0, 128});
  CHECK(s.role("curve").line_width_mm == 0.1);
  CHECK(s.role("curve").stroke == Rgba{255, 0, 0, 128});
  CHECK_THROWS_AS(s.role("no_such_role"), std::invalid_argument);
}

TEST_CASE("compose.style_file.unknown_role_names_file_line_column_and_suggests") {
  const std::string msg = error_of("name = \"x\"\n\n[role.vehicle_outlne]\nline_width_mm = 0.3\n");
  CHECK_THAT(msg, Contains("bad.toml:3:"));
  CHECK_THAT(msg, Contains("vehicle_outlne"));
  CHECK_THAT(msg, Contains("did you mean 'vehicle_outline'"));
}

TEST_CASE("compose.style_file.unknown_key_in_a_role_suggests") {
  const std::string msg = error_of("[role.curve]\nline_widht_mm = 0.3\n");
  CHECK_THAT(msg, Contains("bad.toml:2:1"));
  CHECK_THAT(msg, Contains("role.curve.line_widht_mm"));
  CHECK_THAT(msg, Contains("did you mean 'line_width_mm'"));
}

TEST_CASE("compose.style_file.bad_colour_names_key_and_position") {
  const std::string msg = error_of("[role.curve]\nstroke = \"#12345\"\n");
  CHECK_THAT(msg, Contains("bad.toml:2:10"));
  CHECK_THAT(msg, Contains("role.curve.stroke"));
  CHECK_THAT(msg, Contains("#RRGGBB"));
  CHECK_THAT(error_of("background = \"red\"\n"), Contains("key 'background'"));
  CHECK_THAT(error_of("[role.grid]\nfill = \"#gg0000\"\n"), Contains("not a colour"));
}

TEST_CASE("compose.style_file.widths_and_sizes_must_be_positive_and_finite") {
  const std::string msg = error_of("[role.axes]\nline_width_mm = -0.25\n");
  CHECK_THAT(msg, Contains("bad.toml:2:17"));
  CHECK_THAT(msg, Contains("role.axes.line_width_mm"));
  CHECK_THAT(msg, Contains("positive"));
  CHECK_THAT(error_of("[role.axes]\nline_width_mm = 0\n"), Contains("positive"));
  CHECK_THAT(error_of("[role.axes]\nline_width_mm = nan\n"), Contains("positive"));
  CHECK_THAT(error_of("[defaults]\nfont_size_pt = inf\n"), Contains("defaults.font_size_pt"));
  CHECK_THAT(error_of("[role.axes]\ndash_mm = [1, -1]\n"), Contains("role.axes.dash_mm"));
  CHECK_THAT(error_of("[role.axes]\ndash_mm = [0, 0]\n"), Contains("all be zero"));
  CHECK_THAT(error_of("[role.axes]\nfont = \"italic\"\n"), Contains("\"regular\""));
  CHECK_THAT(error_of("grid_spacing_m = -5\n"), Contains("grid_spacing_m"));
}

TEST_CASE("compose.style_file.finder_by_name_and_by_path") {
  CHECK(find_style("report", shipped_styles) == shipped_styles + "/report.toml");
  CHECK(find_style(shipped_styles + "/draft.toml", "/nonexistent") ==
        shipped_styles + "/draft.toml");
  try {
    find_style("ashto", shipped_styles);
    FAIL("no error");
  } catch (const offtrack::InputError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains("unknown style 'ashto'"));
    CHECK_THAT(msg, Contains("did you mean 'aashto'"));
    CHECK_THAT(msg, Contains("aashto, draft, report"));
  }
  CHECK_THROWS_WITH(find_style("nowhere/x.toml", shipped_styles), Contains("nowhere/x.toml"));
}

TEST_CASE("compose.style_file.colour_parsing") {
  CHECK(parse_colour("#FFa500") == Rgba{255, 165, 0, 255});
  CHECK(parse_colour("#00000080") == Rgba{0, 0, 0, 128});
  CHECK(parse_colour("none") == Rgba{0, 0, 0, 0});
  CHECK_FALSE(parse_colour("#fff"));
  CHECK_FALSE(parse_colour("000000"));
  CHECK_FALSE(parse_colour("#0000000"));
  CHECK(to_string(Rgba{1, 2, 255, 128}) == "#0102ff80");
}
