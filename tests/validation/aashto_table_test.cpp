// validation.aashto_table: Offtrack's AASHTO design turns (templates/aashto/*.toml, computed
// exactly as `offtrack render` and `offtrack analyze TEMPLATE` compute them) against the turning
// radii AASHTO publishes: A Policy on Geometric Design of Highways and Streets, 6th ed. (2011),
// Table 2-2a (CTR, minimum design turning radius, minimum inside radius), as reproduced in the
// TxDOT Roadway Design Manual, Table 4-1 (minimum inside radii of P, CITY-BUS, WB-40 and WB-62
// also on the US Army SDDC "Turn Characteristics" page). templates/aashto/README.md tabulates the
// same numbers with the cause of every difference.
//
// Tolerance 0.5 ft: the published radii are printed to 0.1 ft and rest on vehicle dimensions
// given to 0.1 ft or coarser (a 0.1-ft change of a wheelbase moves an inside radius by up to
// 0.3 ft on these turns), so agreement to 0.5 ft is agreement within the data's own precision;
// Offtrack's own error here is the envelope tolerance, 0.005 m = 0.016 ft. Where a published
// value is not matched, the test asserts the documented cause instead of a looser tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>

#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/template_file.hpp"

namespace {

constexpr double ft = 0.3048;
constexpr double tolerance_ft = 0.5;

struct Turn {
  offtrack::io::TemplateFile t;
  offtrack::geom::ArcMetrics a;
};

/// The template's design turn, solved, swept and analysed as `offtrack render` does.
Turn compute(const std::string& name) {
  Turn r{offtrack::io::read_template(OFFTRACK_SOURCE_DIR "/templates/aashto/" + name), {}};
  offtrack::geom::SolveOptions so;
  so.initial_headings = r.t.unit_headings;
  const auto traj = offtrack::geom::solve(r.t.vehicle.vehicle, r.t.path, so);
  const auto swept = offtrack::geom::sweep(traj, {0.005});
  const auto m = offtrack::geom::analyze(traj, swept);
  REQUIRE(m.arc);
  r.a = *m.arc;
  return r;
}

struct Published {
  const char* file;
  double ctr;                        ///< ft
  double design_radius;              ///< ft: minimum design turning radius (outer front wheel)
  std::optional<double> min_inside;  ///< ft: minimum inside radius
  bool design_radius_matched;        ///< false: the documented residual (see the test below)
};

// 2011 Table 2-2a. Minimum inside radii: P, CITY-BUS, WB-40, WB-62 (both sources); SU-30,
// BUS-40, BUS-45, S-BUS-36, S-BUS-40, A-BUS (TxDOT).
const Published published[] = {
    {"p.toml", 21.0, 23.8, 14.4, true},
    {"su-30.toml", 38.0, 41.8, 28.4, true},
    {"bus-40.toml", 37.8, 41.7, 24.3, false},
    {"bus-45.toml", 40.2, 44.0, 24.7, false},
    {"city-bus.toml", 37.8, 41.6, 24.5, false},
    {"s-bus-36.toml", 34.9, 38.6, 23.8, true},
    {"s-bus-40.toml", 35.4, 39.1, 25.3, true},
    {"a-bus.toml", 35.5, 39.4, 21.3, true},
    {"wb-40.toml", 36.0, 39.9, 19.3, true},
    {"wb-62.toml", 41.0, 44.8, 7.4, true},
    {"wb-67.toml", 41.0, 44.8, std::nullopt, true},
};

}  // namespace

TEST_CASE("validation.aashto_table.built_on_the_published_ctr") {
  for (const Published& p : published) {
    INFO(p.file);
    const Turn r = compute(p.file);
    REQUIRE(r.t.design_turn);
    CHECK(r.t.design_turn->built_on_ctr);
    CHECK(r.a.ctr / ft == Approx(p.ctr).epsilon(1e-12));
    CHECK(r.t.design_turn->exit_rule == offtrack::geom::ExitRule::settled);
    // The design radius is the steady outer-front-wheel radius the CTR gives.
    CHECK(r.a.outer_front_wheel_steady == Approx(r.t.design_turn->outer_wheel_radius));
  }
}

TEST_CASE("validation.aashto_table.design_radius") {
  for (const Published& p : published) {
    INFO(p.file);
    const Turn r = compute(p.file);
    const double steady = r.a.outer_front_wheel_steady / ft;
    const auto& u1 = r.t.vehicle.vehicle.units.front();
    const double entry = p.ctr + 0.5 * u1.track / ft;  // the wheel's radius entering the arc
    INFO("steady " << steady << " ft, published " << p.design_radius << " ft, entry " << entry);
    if (p.design_radius_matched) {
      CHECK(std::abs(steady - p.design_radius) <= tolerance_ft);
    } else {
      // Not matched (BUS-40, BUS-45, CITY-BUS: 0.5-0.7 ft below). Evidence that no vehicle
      // dimension explains it: the track that would put the steady wheel on the published
      // radius exceeds the bus's 8.5-ft body width by more than 1 ft; and the published radius
      // lies between the steady radius and the entry radius CTR + t/2, which Offtrack reports
      // as the transient maximum.
      const double L = u1.wheelbase / ft;
      const double needed_track = 2 * (std::sqrt(p.design_radius * p.design_radius - L * L) -
                                       std::sqrt(p.ctr * p.ctr - L * L));
      CHECK(needed_track > u1.width / ft + 1.0);
      CHECK(steady < p.design_radius);
      CHECK(p.design_radius < entry);
      CHECK(std::abs(r.a.outer_front_wheel_radius / ft - entry) <= 0.02);
    }
  }
}

TEST_CASE("validation.aashto_table.min_inside_radius") {
  for (const Published& p : published) {
    if (!p.min_inside) continue;
    INFO(p.file);
    const Turn r = compute(p.file);
    const double wheel = r.a.min_inside_radius / ft, swept = r.a.swept_inner_radius / ft;
    INFO("inner rear wheel " << wheel << " ft, swept area " << swept << " ft, published "
                             << *p.min_inside << " ft");
    const auto& last = r.t.vehicle.vehicle.units.back();
    if (last.width > last.track) {
      // P: the 7.0-ft body is 1.0 ft wider than the 6.0-ft axle, so the tyre face runs 0.5 ft
      // outside the body's inner side. AASHTO's 14.4 ft is the inner side of the body:
      // sqrt(21.0^2 - 11.0^2) - 7.0/2 = 14.39 ft; the tyre face gives 14.89 ft.
      CHECK(std::abs(swept - *p.min_inside) <= tolerance_ft);
      CHECK(wheel - swept == Approx(0.5 * (last.width - last.track) / ft).margin(0.03));
    } else {
      CHECK(std::abs(wheel - *p.min_inside) <= tolerance_ft);
      CHECK(swept == Approx(wheel).margin(0.03));  // the body is no wider than the track
    }
  }
}
