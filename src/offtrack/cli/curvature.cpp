// offtrack curvature — the instantaneous curvature invariants of a drawbar AB on a linear or
// circular tractrix (Figliolini 2023): A, B, the instant centre I, the tractrix's radius and
// centre of curvature, the centre of curvature of the fixed centrode, the inflection and return
// (Bresse) circles and their poles (geom/theory/bresse.hpp, geom/theory/tractrix_curves.hpp).
//
// Frames (metres; angles counter-clockwise):
//   linear: Figliolini's: A moves along +Y from the origin, B starts at (a, 0); --s is the distance
//           travelled by A (metres, any finite value; s < 0 is the mirror branch).
//   inner/outer: O the centre of A's circle of radius --ra, A starts at (r_A, 0), B at
//           (r_A - a, 0) (inner) or (r_A + a, 0) (outer); --phi is the angle swept by A, in
//           DEGREES (counter-clockwise). The closed forms need r_A > a.
// Points are printed as [x, y] in metres; rho is signed (> 0: B's path turns left), 0 at a cusp.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "offtrack/base/error.hpp"
#include "offtrack/base/number.hpp"
#include "offtrack/cli/checks.hpp"
#include "offtrack/cli/commands.hpp"
#include "offtrack/cli/options.hpp"
#include "offtrack/geom/theory/bresse.hpp"
#include "offtrack/geom/theory/tractrix_curves.hpp"
#include "offtrack/io/json_writer.hpp"

namespace offtrack::cli::curvature_command {

namespace {

struct CurvatureOptions {
  std::string tractrix;
  double a = 0, ra = 0, s = 0, phi = 0;
  bool has_ra = false, has_s = false, has_phi = false, json = false;
};

[[noreturn]] void bad(const std::string& key, const std::string& message) {
  throw InputError({}, key, message);
}

geom::DrawbarInvariants compute(const CurvatureOptions& o) {
  // The ranges of lengths in files (io/limits.hpp): 1 mm to 100 km.
  const double a = require_length(o.a, 1.0, io::limits::radius, "--a");
  if (o.tractrix == "linear") {
    if (o.has_ra) bad("--ra", "applies to the inner and outer tractrices only");
    if (o.has_phi) bad("--phi", "applies to the inner and outer tractrices only; use --s");
    if (!o.has_s) bad("--s", "required for --tractrix linear (distance travelled by A, metres)");
    if (!std::isfinite(o.s)) bad("--s", fmt::format("must be finite (got {})", o.s));
    // cosh(s/a) overflows beyond |s|/a ~ 710: the instant centre is at infinity.
    if (std::abs(o.s) / a > 700)
      bad("--s", fmt::format("outside the domain: |s|/a = {} > 700, where B is on the asymptote "
                             "and the instant centre is at infinity",
                             format_number(std::abs(o.s) / a)));
    return geom::linear_drawbar(a, o.s);
  }
  if (o.has_s) bad("--s", "applies to the linear tractrix only; use --phi");
  if (!o.has_ra) bad("--ra", "required for --tractrix " + o.tractrix + " (radius of A's circle)");
  if (!o.has_phi) bad("--phi", "required for --tractrix " + o.tractrix + " (degrees swept by A)");
  require_length(o.ra, 1.0, io::limits::radius, "--ra");
  if (!(o.ra > a))
    bad("--ra", fmt::format("the closed forms need r_A > a (got r_A = {}, a = {})",
                            format_number(o.ra), format_number(a)));
  if (!(std::isfinite(o.phi) && std::abs(o.phi) <= 1e6))
    bad("--phi", fmt::format("must be a finite angle in degrees, |phi| <= 1e6 (got {})", o.phi));
  const geom::tractrix::CircularTractrix c(
      a, o.ra,
      o.tractrix == "inner" ? geom::tractrix::Branch::inner : geom::tractrix::Branch::outer);
  return geom::circular_drawbar(c, geom::rad(o.phi));
}

bool finite(const geom::Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

void point(io::JsonWriter& w, const char* key, const geom::Vec2& p) {
  w.key(key);
  w.begin_array(true);
  w.value(p.x());
  w.value(p.y());
  w.end_array();
}

void circle(io::JsonWriter& w, const char* key, const geom::Vec2& c, double d) {
  w.key(key);
  w.begin_object(true);
  point(w, "center", c);
  w.key("diameter");
  w.value(d);
  w.end_object();
}

int run(const CurvatureOptions& o) {
  const geom::DrawbarInvariants r = compute(o);
  if (!(finite(r.instant_center) && finite(r.centrode_center) && finite(r.inflection_pole)))
    bad(o.tractrix == "linear" ? "--s" : "--phi",
        "outside the domain: the instant centre or the centre of curvature of the fixed "
        "centrode is at infinity here (the normals at A and B are parallel or the centrode "
        "inflects)");
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_object();
    w.key("tractrix");
    w.value(o.tractrix);
    w.key("a");
    w.value(o.a);
    if (o.tractrix == "linear") {
      w.key("s");
      w.value(o.s);
    } else {
      w.key("ra");
      w.value(o.ra);
      w.key("phi_deg");
      w.value(o.phi);
    }
    point(w, "A", r.A);
    point(w, "B", r.B);
    point(w, "instant_center", r.instant_center);
    w.key("rho");
    w.value(r.rho_T);
    point(w, "center_of_curvature", r.tractrix_center);
    point(w, "evolute_point", r.centrode_center);
    w.key("rho_lambda");
    w.value(r.rho_lambda);
    circle(w, "inflection_circle", r.inflection_center, r.inflection_diameter);
    circle(w, "return_circle", r.return_center, r.return_diameter);
    point(w, "inflection_pole", r.inflection_pole);
    point(w, "cuspidal_pole", r.cuspidal_pole);
    point(w, "inflection_point_of_A", r.inflection_point_A);
    w.end_object();
    w.finish();
    return exit_ok;
  }
  const auto p = [](const geom::Vec2& v) {
    return fmt::format("[{}, {}]", format_number(v.x()), format_number(v.y()));
  };
  fmt::print("tractrix: {}\n", o.tractrix);
  fmt::print("A: {}\nB: {}\ninstant centre I: {}\n", p(r.A), p(r.B), p(r.instant_center));
  fmt::print("rho (tractrix, signed): {} m\ncentre of curvature: {}\n", format_number(r.rho_T),
             p(r.tractrix_center));
  fmt::print("evolute point (centre of curvature of the fixed centrode): {}\n",
             p(r.centrode_center));
  fmt::print("inflection circle: centre {}, diameter {} m\n", p(r.inflection_center),
             format_number(r.inflection_diameter));
  fmt::print("return circle: centre {}, diameter {} m\n", p(r.return_center),
             format_number(r.return_diameter));
  fmt::print("inflection pole W: {}\ncuspidal pole R: {}\ninflection point of A: {}\n",
             p(r.inflection_pole), p(r.cuspidal_pole), p(r.inflection_point_A));
  return exit_ok;
}

Command add_curvature(CLI::App& parent) {
  auto o = std::make_shared<CurvatureOptions>();
  CLI::App* app = parent.add_subcommand(
      "curvature",
      "Curvature invariants of a drawbar on a linear or circular tractrix (Figliolini 2023): "
      "instant centre, evolutes, inflection and return circles.");
  app->add_option("--tractrix", o->tractrix, "linear, inner or outer")
      ->required()
      ->check(CLI::IsMember({"linear", "inner", "outer"}));
  app->add_option("--a", o->a, "drawbar length a, metres (> 0)")->required();
  app->add_option("--ra", o->ra, "radius r_A of A's circle, metres (> a; inner/outer only)");
  app->add_option("--s", o->s, "distance travelled by A along +Y, metres (linear only)");
  app->add_option("--phi", o->phi,
                  "angle swept by A from (r_A, 0), DEGREES counter-clockwise (inner/outer only)");
  app->add_flag("--json", o->json, "print JSON instead of text");
  return {app, [o, app] {
            o->has_ra = app->count("--ra") > 0;
            o->has_s = app->count("--s") > 0;
            o->has_phi = app->count("--phi") > 0;
            return run(*o);
          }};
}

const Registration registration{60, add_curvature};

}  // namespace

}  // namespace offtrack::cli::curvature_command
