// offtrack bicycle — kinematics of the benchmark bicycle with toroidal tyres (Wang 2016):
//
//   offtrack bicycle pitch --roll-deg R --steer-deg S [--params FILE] [--json]
//     rear-body pitch x1 (eqs. 2-3 solved by Newton), the height x6 of O_b, the contact angles.
//   offtrack bicycle constraints --roll-deg R --steer-deg S [--yaw-deg Y] [--params FILE] [--json]
//     the 6 x 9 constraint matrix A(x) of eqs. (5)-(10) at that configuration.
//
// Angles on the command line are in degrees (roll: lean right positive; steer: left positive;
// Table 2), printed angles in radians and degrees, lengths in metres. Parameters default to
// Table 1; `--params` reads a TOML file (io/bicycle_params_file.hpp). A roll or steer with no
// contact solution is bad input (exit 2).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "offtrack/base/error.hpp"
#include "offtrack/base/number.hpp"
#include "offtrack/cli/commands.hpp"
#include "offtrack/cli/options.hpp"
#include "offtrack/geom/bicycle/constraints.hpp"
#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/atomic_file.hpp"
#include "offtrack/io/bicycle_params_file.hpp"
#include "offtrack/io/json_writer.hpp"

namespace offtrack::cli::bicycle_command {

namespace {

namespace bike = geom::bicycle;

struct BicycleOptions {
  std::string params, output = "-";
  double roll_deg = 0, steer_deg = 0, yaw_deg = 0;
  bool json = false;
};

double finite_angle(double v, const char* option) {
  if (!std::isfinite(v))
    throw InputError({}, option, fmt::format("must be a finite angle in degrees (got {})", v));
  return geom::rad(v);
}

struct Setup {
  geom::BicycleParams params;
  std::string name;
  double roll = 0, steer = 0;
};

Setup setup(const BicycleOptions& o) {
  Setup s;
  s.name = "Wang 2016 Table 1";
  if (!o.params.empty()) {
    const io::BicycleParamsFile f = io::read_bicycle_params(o.params);
    s.params = f.params;
    s.name = f.name.empty() ? o.params : f.name;
  }
  s.roll = finite_angle(o.roll_deg, "--roll-deg");
  s.steer = finite_angle(o.steer_deg, "--steer-deg");
  if (!(std::abs(o.roll_deg) < 90))
    throw InputError({}, "--roll-deg",
                     fmt::format("no contact solution at roll {} degrees", o.roll_deg),
                     "the roll must lie in (-90, 90) degrees: at 90 the rear wheel lies flat");
  if (!(std::abs(o.steer_deg) <= 180))
    throw InputError({}, "--steer-deg",
                     fmt::format("steer {} degrees is outside [-180, 180]", o.steer_deg));
  return s;
}

bike::PitchSolution pitch_of(const Setup& s) {
  try {
    return bike::solve_pitch(s.params, s.roll, s.steer);
  } catch (const bike::NoContactSolution& e) {
    throw InputError({}, "--roll-deg", e.what(),
                     "choose a roll and steer where both tyres can touch the road");
  }
}

// The keys every JSON answer starts with: which bicycle, at which roll and steer (degrees).
void write_pose_keys(io::JsonWriter& w, const BicycleOptions& o, const Setup& s) {
  w.key("bicycle");
  w.value(s.name);
  w.key("roll_deg");
  w.value(o.roll_deg);
  w.key("steer_deg");
  w.value(o.steer_deg);
}

// The output named by -o; the parameter file is an input it must never replace.
io::AtomicOutput open_output(const BicycleOptions& o) {
  return io::AtomicOutput(
      o.output, o.params.empty() ? std::vector<std::string>{} : std::vector<std::string>{o.params});
}

void write_pitch(std::ostream& os, const BicycleOptions& o, const Setup& s,
                 const bike::PitchSolution& r) {
  if (o.json) {
    io::JsonWriter w(os);
    w.begin_object();
    write_pose_keys(w, o, s);
    w.key("pitch_rad");
    w.value(r.pitch);
    w.key("pitch_deg");
    w.value(geom::deg(r.pitch));
    w.key("x6");
    w.value(r.height);
    w.key("rear_contact");
    w.begin_object(true);
    w.key("x9_rad");
    w.value(r.rear_spin);
    w.key("phi_rad");
    w.value(r.rear_phi);
    w.end_object();
    w.key("front_contact");
    w.begin_object(true);
    w.key("x3_rad");
    w.value(r.front_spin);
    w.key("phi_rad");
    w.value(r.front_phi);
    w.end_object();
    w.end_object();
    w.finish();
    return;
  }
  auto n = [](double x) { return format_number(x); };
  os << fmt::format("bicycle: {}\nroll x7: {} deg, steer x8: {} deg\n\n", s.name, n(o.roll_deg),
                    n(o.steer_deg));
  os << fmt::format("pitch x1:      {} rad ({} deg)\n", n(r.pitch), n(geom::deg(r.pitch)));
  os << fmt::format("height x6:     {} m\n", n(r.height));
  os << fmt::format("rear contact:  x9 = {} rad, phi = {} rad\n", n(r.rear_spin), n(r.rear_phi));
  os << fmt::format("front contact: x3 = {} rad, phi = {} rad\n", n(r.front_spin), n(r.front_phi));
}

int run_pitch(const BicycleOptions& o) {
  const Setup s = setup(o);
  const bike::PitchSolution r = pitch_of(s);
  io::AtomicOutput out = open_output(o);
  write_pitch(out.stream(), o, s, r);
  out.commit();
  return exit_ok;
}

int run_constraints(const BicycleOptions& o) {
  const Setup s = setup(o);
  // Reduced modulo 360 degrees first, exactly (limits::reduce_degrees): rad(1e20) would carry
  // the rounding of 1e20 * pi / 180 into every sine and cosine (the matrix of yaw 1e20 differed
  // from that of its residue, 280 degrees, by up to 1.34).
  const double yaw = geom::rad(option_degrees(o.yaw_deg, "--yaw-deg"));
  pitch_of(s);  // bad roll/steer reported as input errors
  const bike::Coords<double> x = bike::configuration(s.params, s.roll, s.steer, yaw);
  const bike::ConstraintMatrix A = bike::constraint_matrix(s.params, x);
  io::AtomicOutput out = open_output(o);
  std::ostream& os = out.stream();
  if (o.json) {
    io::JsonWriter w(os);
    w.begin_object();
    write_pose_keys(w, o, s);
    w.key("yaw_deg");
    w.value(o.yaw_deg);
    w.key("x");
    w.array(std::vector<double>(x.begin(), x.end()));
    w.key("columns");
    w.array(std::vector<std::string>{"x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9"});
    w.key("A");
    w.begin_array();
    for (int i = 0; i < 6; ++i) {
      std::vector<double> row;
      for (int j = 0; j < 9; ++j) row.push_back(A(i, j) == 0 ? 0.0 : A(i, j));
      w.array(row);
    }
    w.end_array();
    w.end_object();
    w.finish();
  } else {
    os << fmt::format("bicycle: {}\nroll x7: {} deg, steer x8: {} deg, yaw x2: {} deg\n", s.name,
                      format_number(o.roll_deg), format_number(o.steer_deg),
                      format_number(o.yaw_deg));
    os << "x:";
    for (const double v : x) os << ' ' << format_number(v);
    os << "\n\nA(x), rows eqs. (5)-(10), columns xdot1..xdot9:\n";
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 9; ++j) os << fmt::format("{:>13.6g}", A(i, j) == 0 ? 0.0 : A(i, j));
      os << '\n';
    }
  }
  out.commit();
  return exit_ok;
}

void add_common(CLI::App* app, BicycleOptions& o) {
  app->add_option("--roll-deg", o.roll_deg, "rear-body roll x7, degrees (lean right positive)")
      ->required();
  app->add_option("--steer-deg", o.steer_deg, "steer angle x8, degrees (left positive)")
      ->required();
  app->add_option("--params", o.params, "bicycle parameter file (TOML; default Wang 2016 Table 1)");
  app->add_flag("--json", o.json, "print JSON instead of a table");
  app->add_option("-o,--output", o.output, "output file ('-' or absent: standard output)");
  // `bicycle` holds the --strict every command has (cli/main.cpp); options this subcommand does
  // not know fall through to it, so `bicycle pitch --strict` works as `bicycle --strict pitch`.
  app->fallthrough();
  app->footer("--strict (exit 1 when the input draws a warning) may follow the subcommand.");
}

Command add_bicycle(CLI::App& parent) {
  auto o = std::make_shared<BicycleOptions>();
  CLI::App* app = parent.add_subcommand(
      "bicycle", "Benchmark bicycle with toroidal tyres (Wang 2016): pitch, constraint matrix.");
  app->require_subcommand(1);
  CLI::App* pitch = app->add_subcommand(
      "pitch", "Rear-body pitch x1, height x6 and contact angles at a roll and steer.");
  add_common(pitch, *o);
  CLI::App* constraints = app->add_subcommand(
      "constraints", "The 6 x 9 constraint matrix A(x) (eqs. 5-10) at a roll and steer.");
  add_common(constraints, *o);
  constraints->add_option("--yaw-deg", o->yaw_deg, "rear-body yaw x2, degrees (default 0)");
  return {app, [o, pitch] { return pitch->parsed() ? run_pitch(*o) : run_constraints(*o); }};
}

const Registration registration{80, add_bicycle};

}  // namespace

}  // namespace offtrack::cli::bicycle_command
