// Sayers' 1986 stepping method (geom/solve/sayers.hpp) through the interval in which his Table 1
// semitrailer is pushed backwards (his Fig. 13: a 41-ft right turn continued for 1080 degrees).
// Oracle: the adaptive solver at tolerance 1e-9 m, itself held against independent references in
// tests/validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <vector>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

// Sayers' Fig. 13 input: 60 ft north, then the 41-ft right arc for three full circles.
Path fig13_path() {
  return Path({{0, 0}, pi / 2}, {make_straight(60 * ft), make_arc(41 * ft, 6 * pi, false)});
}

std::vector<Event> pushed(const Trajectory& t) {
  std::vector<Event> out;
  for (const Event& e : t.events)
    if (e.kind == EventKind::pushed_backwards) out.push_back(e);
  return out;
}

// Largest distance (metres) between the semitrailer's rear axle in `a` and in `b`, at every foot
// of the lead path (a grid point of each step below, so no interpolation enters).
double worst_trailer_axle(const Trajectory& a, const Trajectory& b) {
  double worst = 0;
  for (double s = 0; s <= a.length(); s += ft)
    worst = std::max(worst, (a.at(s).rear[1] - b.at(s).rear[1]).norm());
  return worst;
}

}  // namespace

TEST_CASE("geom.sayers.fig13_trailer_axle_within_the_first_order_bound_through_1080_degrees") {
  const Vehicle v = sayers_table1();
  const Path p = fig13_path();
  SolveOptions fine;
  fine.tolerance = 1e-9;
  const Trajectory ref = solve(v, p, fine);
  const auto ref_pushed = pushed(ref);
  // The adaptive solution: the semitrailer's axle runs backwards once, from 326.0 to 672.7 ft of
  // arc (455.6 to 940.1 degrees), the figures' caption.
  REQUIRE(ref_pushed.size() == 1);
  CHECK(ref_pushed[0].unit == 1);
  CHECK((ref_pushed[0].s_begin - 60 * ft) / ft == Approx(326.0).margin(0.05));
  CHECK((ref_pushed[0].s_end - 60 * ft) / ft == Approx(672.7).margin(0.05));

  // First-order bound: 0.1 ft of trailer-axle error per foot of step (the validation suite's
  // bound at his default 1-ft step); the error at least halves with each halving of the step
  // over two halvings (the worst point lies at the axle's second reversal, s = 735 ft, where the
  // first halving gains only ~1.6x; away from the reversals the scheme is second order, see
  // validation.reference.sayers_converges_to_the_reference_at_second_order).
  double first = 0, previous = 0;
  for (double step_ft : {1.0, 0.5, 0.25}) {
    SolveOptions so;
    so.method = Method::sayers;
    so.step = step_ft * ft;
    const Trajectory t = solve(v, p, so);
    const double worst = worst_trailer_axle(t, ref);
    std::cout << "sayers 1080 deg, step " << step_ft << " ft: worst trailer axle " << worst / ft
              << " ft\n";
    INFO("step " << step_ft << " ft: worst " << worst / ft << " ft");
    CHECK(worst < 0.1 * step_ft * ft);
    if (previous > 0) CHECK(worst < 0.65 * previous);
    if (first == 0) first = worst;
    if (step_ft == 0.25) CHECK(worst < 0.25 * first);
    previous = worst;
    // The pushed interval: one, within one step of the adaptive solver's at both ends.
    const auto tp = pushed(t);
    REQUIRE(tp.size() == 1);
    CHECK(tp[0].unit == 1);
    CHECK(std::abs(tp[0].s_begin - ref_pushed[0].s_begin) < so.step);
    CHECK(std::abs(tp[0].s_end - ref_pushed[0].s_end) < so.step);
  }
}

TEST_CASE("geom.sayers.eq21_root_follows_the_axle_through_its_reversal") {
  // Where the axle stops (s_j -> 0) the two roots of eq. (20) are s_j ~ 0 and s_j ~ 2 L_j: the
  // chosen one must cross zero with the axle's travel. Cheap check on the Table 1 trailer: no
  // step of its axle is longer than a lead step (a jump to the far root would be ~80 ft).
  const Vehicle v = sayers_table1();
  SolveOptions so;
  so.method = Method::sayers;
  const Trajectory t = solve(v, fig13_path(), so);
  double longest = 0;
  for (double s = ft; s <= t.length(); s += ft)
    longest = std::max(longest, (t.at(s).rear[1] - t.at(s - ft).rear[1]).norm());
  CHECK(longest < 1.001 * ft);  // exactly 1 ft on the approach, where all units move as one
}
