// The paper figures (render/figures.hpp, render/plot.hpp) and `offtrack figure`: every figure
// renders to PNG and SVG, byte-reproducibly; --list lists them; unknown names and bad parameters
// exit 2.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <string>

#include "cli/run.hpp"
#include "offtrack/compose/figures.hpp"
#include "offtrack/compose/style_file.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "offtrack/render/render.hpp"

using namespace offtrack::render;
using namespace offtrack::compose;
using Catch::Matchers::Contains;

namespace {

const std::string styles_dir = std::string(OFFTRACK_SOURCE_DIR) + "/styles";

const Style& report_style() {
  static const Style s = read_style(find_style("report", styles_dir));
  return s;
}

std::string render_figure(const std::string& name, Format format, double dpi = 60) {
  const FigureDef* def = find_figure(name);
  REQUIRE(def != nullptr);
  std::optional<offtrack::io::VehicleFile> vehicle;
  FigureInputs in;
  if (!def->vehicle.empty()) {
    vehicle = offtrack::io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/" +
                                         def->vehicle + ".toml");
    in.vehicle = &vehicle->vehicle;
  }
  const Figure f = make_figure(*def, {}, in);
  RenderOptions ro;
  ro.dpi = dpi;
  ro.title = f.title;
  return render_to_memory(f.scene, report_style(), f.page, f.placement, format, ro);
}

}  // namespace

TEST_CASE("compose.figures.nice_ticks") {
  CHECK(nice_ticks(0, 10, 5) == std::vector<double>{0, 2, 4, 6, 8, 10});
  CHECK(nice_ticks(-1.05, 1.05, 4) == std::vector<double>{-1, -0.5, 0, 0.5, 1});
  const auto t = nice_ticks(0.013, 0.0871, 4);
  REQUIRE(t.size() >= 3);
  CHECK(t.front() >= 0.013);
  CHECK(t.back() <= 0.0871);
  CHECK(tick_label(-2.5, 0.5) == "\u22122.5");
  CHECK(tick_label(-1e-17, 0.5) == "0");
  CHECK(tick_label(20, 5) == "20");
  CHECK_THROWS_AS(nice_ticks(1, 1, 5), std::invalid_argument);
}

TEST_CASE("compose.figures.plot_layout") {
  PlotOptions o;
  o.width_mm = 85;
  o.height_mm = 70;
  o.caption = "A caption long enough to need wrapping onto a second line at eighty-five mm wide";
  Plot plot(o);
  plot.view(0, 10, 0, 2);  // equal aspect: the y range widens to the box's shape
  const PaperRect b = plot.box();
  CHECK(b.x > 0);
  CHECK(b.x + b.width < 85);
  CHECK(b.y > 0);
  CHECK(b.y + b.height < 70);
  const Vec2 p0 = plot.to_paper({0, 0}), p1 = plot.to_paper({1, 1});
  CHECK(p1.x() - p0.x() == Approx(p1.y() - p0.y()));
  // A curve crossing the box is clipped to it.
  plot.curve({{-5, 1}, {15, 1}}, "curve");
  const Figure f = plot.finish();
  CHECK(f.page.width_mm() == Approx(85));
  CHECK(f.page.height_mm() == Approx(70));
  const Layer* data = f.scene.find("data");
  REQUIRE(data != nullptr);
  REQUIRE(data->items.size() == 1);
  const auto& line = std::get<Polyline>(data->items[0].shape);
  CHECK(line.points.front().x() == Approx(b.x));
  CHECK(line.points.back().x() == Approx(b.x + b.width));
  const Layer* caption = f.scene.find("caption");
  REQUIRE(caption != nullptr);
  CHECK_THAT(std::get<Text>(caption->items[0].shape).text, Contains("\n"));
}

TEST_CASE("compose.figures.every_figure_renders_reproducibly") {
  REQUIRE(figures().size() >= 19);
  std::set<std::string> names;
  for (const auto& def : figures()) {
    INFO(def.name);
    CHECK(names.insert(def.name).second);
    const std::string png = render_figure(def.name, Format::png);
    REQUIRE(png.size() > 1000);
    CHECK(png.compare(1, 3, "PNG") == 0);
    CHECK(render_figure(def.name, Format::png) == png);
    const std::string svg = render_figure(def.name, Format::svg);
    CHECK_THAT(svg, Contains("<svg"));
    CHECK(render_figure(def.name, Format::svg) == svg);
  }
  for (const char* n :
       {"figliolini-3a", "figliolini-3b", "figliolini-4a", "figliolini-4b", "figliolini-9a",
        "figliolini-9b", "figliolini-10a", "figliolini-10b", "figliolini-11a", "figliolini-11b",
        "figliolini-12", "am-corner", "am-case-1", "am-case-2", "am-case-3", "am-mu",
        "am-feasibility", "am-optimal"})
    CHECK(names.count(n) == 1);
}

TEST_CASE("compose.figures.paper_parameters") {
  for (const char* n : {"figliolini-11a", "figliolini-11b", "figliolini-12"}) {
    const FigureDef* def = find_figure(n);
    REQUIRE(def != nullptr);
    for (const auto& p : def->params) {
      if (p.name == "a") CHECK(p.value == 2.85);
      if (p.name == "rA") CHECK(p.value == 5.0);
    }
  }
}

TEST_CASE("compose.figures.bad_parameters_throw") {
  const FigureDef* def = find_figure("figliolini-11a");
  REQUIRE(def != nullptr);
  CHECK_THROWS_WITH(make_figure(*def, {{"nope", 1.0}}), Contains("known: a, rA"));
  CHECK_THROWS_WITH(make_figure(*def, {{"a", 5.0}}), Contains("rA > a"));
  CHECK_THROWS_AS(make_figure(*def, {{"a", -1.0}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*def, {{"a", NAN}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("am-case-1"), {{"Lk", 1.5}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("figliolini-3b"), {{"n", 2.5}}), std::invalid_argument);
  CHECK(find_figure("figliolini-99") == nullptr);
}

#ifdef OFFTRACK_BINARY
TEST_CASE("compose.figures.cli") {
  using offtrack::test::run;
  using offtrack::test::slurp;
  offtrack::test::TempDir tmp;

  const auto list = run(tmp, {"figure", "--list"});
  CHECK(list.code == 0);
  for (const auto& def : figures()) CHECK_THAT(list.out, Contains(def.name));

  const std::string png = tmp.path("f.png");
  const auto ok =
      run(tmp, {"figure", "figliolini-3a", "-o", png, "--dpi", "60", "--param", "s=1.2"});
  CHECK(ok.code == 0);
  const std::string bytes = slurp(png);
  CHECK(bytes.compare(1, 3, "PNG") == 0);
  CHECK(run(tmp, {"figure", "figliolini-3a", "-o", png, "--dpi", "60", "--param", "s=1.2"}).code ==
        0);
  CHECK(slurp(png) == bytes);
  const std::string svg = tmp.path("f.svg");
  CHECK(run(tmp, {"figure", "am-mu", "-o", svg}).code == 0);
  CHECK_THAT(slurp(svg), Contains("<svg"));

  const auto unknown = run(tmp, {"figure", "figliolini-99", "-o", png});
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.err, Contains("figliolini-11a"));
  CHECK_THAT(unknown.err, Contains("am-optimal"));
  CHECK(run(tmp, {"figure", "-o", png}).code == 2);

  const std::string bad = tmp.path("bad.png");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"figure", "figliolini-11a", "--param", "a=6", "-o", bad},
        {"figure", "figliolini-11a", "--param", "a=x", "-o", bad},
        {"figure", "figliolini-11a", "--param", "a", "-o", bad},
        {"figure", "figliolini-11a", "--param", "zz=1", "-o", bad},
        {"figure", "figliolini-3a", "--param", "a=0", "-o", bad},
        {"figure", "figliolini-3a", "--dpi", "5", "-o", bad},
        {"figure", "figliolini-3a", "-o", tmp.path("x.txt")}}) {
    INFO(args[2] + " " + args[3]);
    const auto r = run(tmp, args);
    CHECK(r.code == 2);
    CHECK(!r.err.empty());
  }
  CHECK(!std::filesystem::exists(bad));
}
#endif
