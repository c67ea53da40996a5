// Solver dispatch: adaptive, exact, sayers. See solve.hpp.
#include "offtrack/geom/solve/solve.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "offtrack/geom/solve/adaptive.hpp"
#include "offtrack/geom/solve/exact_tractrix.hpp"
#include "offtrack/geom/solve/piecewise_model.hpp"
#include "offtrack/geom/solve/sayers.hpp"

namespace offtrack::geom {
namespace {

std::vector<double> initial_headings(const Vehicle& vehicle, const Path& path,
                                     const SolveOptions& options) {
  if (options.initial_headings.empty())
    return std::vector<double>(vehicle.size(), path.start().heading);
  if (options.initial_headings.size() != vehicle.size())
    throw std::invalid_argument(
        fmt::format("initial unit headings: {} given for a vehicle of {} units",
                    options.initial_headings.size(), vehicle.size()));
  for (double h : options.initial_headings)
    if (!std::isfinite(h)) throw std::invalid_argument("initial unit headings must be finite");
  return options.initial_headings;
}

bool closed_form_applies(const Vehicle& vehicle, const Segment& seg) {
  return vehicle.size() == 1 && !vehicle.any_steered() && seg.kind != SegmentKind::spiral;
}

}  // namespace

Trajectory solve(const Vehicle& vehicle, const Path& path, const SolveOptions& options) {
  validate(vehicle);
  std::vector<double> theta = initial_headings(vehicle, path, options);
  std::vector<std::string> notes;
  std::shared_ptr<const detail::TrajectoryModel> model;

  Method method = options.method;
  // Sayers' stepping (sayers.hpp) knows only fixed axles: a steered vehicle is integrated
  // adaptively, at the default tolerance unless one was given, and the trajectory says so.
  if (method == Method::sayers && vehicle.any_steered()) {
    method = Method::adaptive;
    notes.push_back(
        "sayers: his method has fixed rear axles only; this vehicle has a steered axle and was "
        "integrated adaptively");
  }
  if (method == Method::sayers) {
    if (!(std::isfinite(options.step) && options.step > 0))
      throw std::invalid_argument("sayers: step must be positive and finite");
    model = detail::solve_sayers(vehicle, path, std::move(theta), options.step);
  } else {
    if (!(std::isfinite(options.tolerance) && options.tolerance > 0))
      throw std::invalid_argument("tolerance must be positive and finite");
    const double tol = detail::heading_tolerance_for(vehicle, options.tolerance);
    auto pieces = std::make_shared<detail::PiecewiseModel>(path, vehicle.size());
    double work = 0;  // integration steps x units so far (work.hpp)
    const bool exact = method == Method::exact;
    if (exact && vehicle.size() == 1 && vehicle.any_steered())
      notes.push_back(
          "exact: the tractrix closed forms are for a fixed rear axle; the steered unit was "
          "integrated adaptively");
    if (exact && vehicle.size() > 1)
      notes.push_back(fmt::format(
          "exact: closed forms exist for a single unit only; the {} units were integrated "
          "adaptively",
          vehicle.size()));
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Segment& seg = path.segment(i);
      if (exact && closed_form_applies(vehicle, seg)) {
        detail::TractrixPiece piece;
        piece.s0 = path.segment_start(i);
        piece.s1 = path.segment_start(i + 1);
        piece.segment = i;
        piece.wheelbase = vehicle.units[0].wheelbase;
        piece.u0 = path.at(piece.s0, i).heading - theta[0];
        const PathPoint end = path.at(piece.s1, i);
        theta[0] = end.heading - tractrix_steer(piece.u0, seg.kappa_from, piece.wheelbase,
                                                end.direction * (piece.s1 - piece.s0));
        pieces->add(piece);
      } else {
        if (exact && vehicle.size() == 1 && !vehicle.any_steered())
          notes.push_back(fmt::format(
              "exact: segment {} is a spiral (no closed form); integrated adaptively", i + 1));
        theta = detail::integrate_segment(vehicle, path, i, std::move(theta), tol, *pieces, work,
                                          options.max_work);
      }
    }
    model = pieces;
  }

  Trajectory trajectory(vehicle, path, model);
  trajectory.notes = std::move(notes);
  if (options.detect_events) trajectory.events = detect_events(trajectory);
  return trajectory;
}

}  // namespace offtrack::geom
