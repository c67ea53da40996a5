// The label placer. See placer.hpp and layout.hpp.
//
// Cost. A label has thousands of candidates (4 000 - 11 000 for a radius label: every 1 mm along
// the leader at every angle), and almost all of them are covered. Each test asks only as much as
// its decision needs: the first free candidate only "any ink under this line?" (label_grid.hpp
// walks the inked cells of the line's box and stops at the first one inside), a leader only
// "more than 40 cells?", and the search for the least-covered candidate stops counting a
// candidate once it cannot beat the best so far, or does not count it at all when its turning
// leader alone (kBlocked) cannot. The choices (and the counts reported) are those of counting
// every cell of every candidate.
#include "offtrack/render/placer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "offtrack/render/ink_raster.hpp"
#include "offtrack/render/label_grid.hpp"

namespace offtrack::render::detail {

namespace {

constexpr double kHaloPadMm = 0.5;      // halo beyond the label's ink
constexpr double kLabelGapMm = 0.5;     // placed labels keep this far from each other (plus cells)
constexpr int kBlocked = 100000;        // a leader into a label or out of the drawing area
constexpr int kLeaderInk = 40;          // cells of line work a leader may cross and still be free
constexpr double kLeaderStartMm = 1.0;  // a leader's start, where it leaves its anchor's ink
constexpr int kOnLabel = 50000;      // a label's ink on a label placed before or on a point marker
constexpr double kHardPadMm = 0.25;  // what counts as "on": within a cell and a bit of the box

/// Ink no leader crosses: vehicle outlines and wheels.
bool is_vehicle_role(const std::string& role) {
  return role == "vehicle_outline" || role == "vehicle_wheels";
}

/// A turning radial's leader and arrowhead (paper mm), in `role`, on its layer.
void radial_lines_for(Layout& out, const Radial& rd, double angle, const std::string& role) {
  const Vec2 u = geom::unit(angle), tip = rd.centre + rd.radius * u;
  out.layers[rd.layer].items.push_back(LaidItem{
      PaperStroke{{rd.centre, tip - 0.5 * rd.arrow * u}, false, false}, role, rd.obstacle});
  out.layers[rd.layer].items.push_back(
      LaidItem{PaperFill{arrowhead(tip, u, rd.arrow), false}, role, rd.obstacle});
}

double ring_cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double ring_point_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

/// Whether convex rings a and b (CCW) come nearer than `gap` mm: they overlap (no separating
/// edge), or a vertex of one lies within `gap` of an edge of the other.
bool nearer_than(const Ring& a, const Ring& b, double gap) {
  bool separated = false;
  for (const Ring* p : {&a, &b}) {
    const Ring& q = *p;
    const Ring& o = p == &a ? b : a;
    for (std::size_t i = 0; i < q.size() && !separated; ++i) {
      const Vec2 e = q[(i + 1) % q.size()] - q[i];
      bool all_out = true;
      for (const Vec2& v : o) all_out = all_out && ring_cross(e, v - q[i]) <= 0;
      separated = all_out;
    }
  }
  if (!separated) return true;
  for (const Ring* p : {&a, &b}) {
    const Ring& q = *p;
    const Ring& o = p == &a ? b : a;
    for (const Vec2& v : o)
      for (std::size_t i = 0; i < q.size(); ++i)
        if (ring_point_distance(v, q[i], q[(i + 1) % q.size()]) < gap) return true;
  }
  return false;
}

bool halo_clear(const Grid& protect, const Rect& bounds, const Pose& pose) {
  const Rect r{bounds.x0 - kHaloPadMm, bounds.y0 - kHaloPadMm, bounds.x1 + kHaloPadMm,
               bounds.y1 + kHaloPadMm};
  return protect.clear_under(r, pose);
}

}  // namespace

void place_labels(const std::vector<Pending>& pending, Layout& out, const Style& style,
                  const PageSetup& page, const Placement& placement) {
  if (pending.empty()) return;
  const double dark = 0.7, faint = 0.97;
  Grid blocked(rasterize_ink(out.layers, style, page, placement, kPlacerPxPerMm, dark),
               page.height_mm());
  blocked.dilate(kLabelClearanceMm);
  blocked.block_outside(page.drawable());
  std::vector<LaidLayer> keep_visible;
  for (const LaidLayer& l : out.layers) {
    LaidLayer k{l.name, l.space, {}};
    for (const LaidItem& it : l.items)
      if (it.obstacle && !halo_may_cover(it.role)) k.items.push_back(it);
    keep_visible.push_back(std::move(k));
  }
  const Grid protect(rasterize_ink(keep_visible, style, page, placement, kPlacerPxPerMm, faint),
                     page.height_mm());

  // The vehicles and their wheels: no leader is drawn across them.
  std::vector<LaidLayer> vehicle_ink;
  for (const LaidLayer& l : out.layers) {
    LaidLayer k{l.name, l.space, {}};
    for (const LaidItem& it : l.items)
      if (it.obstacle && is_vehicle_role(it.role)) k.items.push_back(it);
    vehicle_ink.push_back(std::move(k));
  }
  const Grid vehicles(rasterize_ink(vehicle_ink, style, page, placement, kPlacerPxPerMm, faint),
                      page.height_mm());

  Grid placed = protect.blank();  // ink of the labels placed so far (dilated), for leaders' lines
  // The point markers (layout.hpp MarkerReport): no leader crosses one (beyond its start), and
  // no label is drawn on one, nor on a label placed before, while another candidate avoids them.
  Grid markers = placed;
  for (const MarkerReport& m : out.markers) {
    const double e = m.box[2].x() - m.centre.x() + kHardPadMm;
    markers.mark(Rect{-e, -e, e, e}, Pose{m.centre, 0});
  }
  Grid hard = markers;    // the markers and the labels placed so far, as their boxes are
  Grid outside = placed;  // beyond the drawable area: no leader reaches the frame or margins
  outside.block_outside(page.drawable());
  outside.dilate(kLabelClearanceMm);
  struct PlacedRadial {
    Vec2 centre;
    double angle;
  };
  std::vector<PlacedRadial> radials;  // the turning leaders placed so far
  for (const Pending& p : pending) {
    // The label's candidates are made each time they are walked (label_candidates.hpp Memory).
    std::optional<Candidate> first;
    p.make(p.block, [&](const Candidate& c) { return first = c, false; });
    if (!first)
      throw std::logic_error("label placer: a label without a candidate (" + p.role + ")");
    // A turning leader through a label placed before, or nearer than its separation to a leader
    // placed before about the same centre (where radii converge).
    const auto radial_crosses = [&](const Candidate& c) {
      if (!p.radial) return false;
      for (const PlacedRadial& o : radials)
        if ((o.centre - p.radial->centre).norm() < 0.01 &&
            std::abs(std::remainder(c.angle - o.angle, 2 * geom::pi)) < p.radial->separation)
          return true;
      const Vec2 tip = p.radial->centre + p.radial->radius * geom::unit(c.angle);
      const auto [r, pose] = Grid::segment(p.radial->centre, tip, 0.2);
      return !placed.clear_under(r, pose);
    };
    // Cells of the label's ink too close to other ink, plus kBlocked when a turning leader runs
    // through a label placed before; exact below `limit`, >= limit otherwise.
    const auto cost = [&](const Candidate& c, int limit) {
      int n = 0;
      for (const Rect& r : p.block.boxes) {
        n += blocked.covered(r, c.pose, limit - n);
        if (n >= limit) return n;
      }
      if (radial_crosses(c)) n += kBlocked;
      return n;
    };
    // How far from `start` a marker centred there reaches, with its pad and a cell (0 if none).
    const auto own_marker_reach = [&](const Vec2& start) {
      double reach = 0;
      for (const MarkerReport& m : out.markers)
        if ((m.centre - start).norm() < 0.01)
          reach = std::max(reach, (m.box[2] - m.centre).norm() + kHardPadMm + 1 / kPlacerPxPerMm);
      return reach;
    };
    // A leader may cross some line work (it is a line itself): the cells of it under the leader,
    // exact below `limit`, >= limit otherwise.
    const auto leader_ink = [&](const Candidate& c, int limit) {
      int n = 0;
      const Leader& pl = c.leader;
      for (std::size_t i = 0; i + 1 < pl.size() && n < limit; ++i) {
        const auto [r, pose] = Grid::segment(pl[i], pl[i + 1], 0.1);
        n += blocked.covered(r, pose, limit - n);
      }
      return n;
    };
    // But never a label placed before or the edge of the drawing area, a vehicle or its wheels
    // (beyond the first kLeaderStartMm, where it leaves its anchor) or a marker: kBlocked (plus
    // the vehicle's cells, so that the last resort crosses the fewest), 0 if none. (Its line-work
    // cells stay far below kBlocked: a 0.2 mm strip has at most 10 cells a mm, and a segment off
    // the page, counted as kFarCovered, is beyond the drawing area too.)
    const auto leader_block = [&](const Candidate& c) {
      const Leader& pl = c.leader;
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
        const auto [wide, wide_pose] = Grid::segment(pl[i], pl[i + 1], kLabelGapMm);
        if (!placed.clear_under(wide, wide_pose) || !outside.clear_under(wide, wide_pose))
          return kBlocked;
        Vec2 a = pl[i];
        const double len = (pl[i + 1] - a).norm();
        if (i == 0) {
          if (len <= kLeaderStartMm) continue;
          a += kLeaderStartMm / len * (pl[i + 1] - a);
        }
        // Blocked; as a last resort, the leader across the fewest cells of vehicle.
        const auto [thin, thin_pose] = Grid::segment(a, pl[i + 1], 0.1);
        if (const int v = vehicles.covered(thin, thin_pose); v > 0) return kBlocked + v;
        // A leader leaving a marker's centre (a radius label's leader through its own centre)
        // leaves that marker first: tested beyond it.
        const double past = i == 0 ? own_marker_reach(pl[0]) : 0.0;
        if (past >= len) continue;
        const auto [beyond_own, beyond_pose] =
            past > kLeaderStartMm ? Grid::segment(pl[0] + past / len * (pl[1] - pl[0]), pl[1], 0.1)
                                  : std::pair{thin, thin_pose};
        if (!markers.clear_under(beyond_own, beyond_pose)) return kBlocked;
      }
      return 0;
    };
    // The markers that are not the label's own (a point label's marker is at its target), and
    // near enough to matter (the label's candidates reach at most ~40 mm from its first one).
    std::vector<const MarkerReport*> foreign;
    {
      const Vec2 near = first->pose.at;
      const double reach = 60 + (p.block.bounds.x1 - p.block.bounds.x0);
      for (const MarkerReport& m : out.markers)
        if (!(p.target && (m.centre - *p.target).norm() < 0.01) && (m.centre - near).norm() < reach)
          foreign.push_back(&m);
    }
    // Whether a line of the label's ink lies on a label placed before or on a marker, or within
    // kForeignMarkerGapMm of a marker not its own.
    const auto on_label_or_marker = [&](const Candidate& c) {
      for (const Rect& r : p.block.boxes) {
        if (!hard.clear_under(r, c.pose)) return true;
        if (foreign.empty()) continue;
        const Ring ring = rect_ring(r, c.pose);
        for (const MarkerReport* m : foreign)
          if (nearer_than(ring, m->box, kForeignMarkerGapMm)) return true;
      }
      return false;
    };
    std::optional<Candidate> chosen;
    LabelFit fit = LabelFit::clear;
    int covered = 0;
    std::size_t walked = 0;  // candidates looked at (for OFFTRACK_DEBUG_LABELS)
    // 1. The first free candidate (preference order), leaders allowed only if their own line
    // is mostly clear too.
    p.make(p.block, [&](const Candidate& c) {
      ++walked;
      if (cost(c, 1) != 0 || on_label_or_marker(c)) return true;
      if (c.is_leader && (leader_ink(c, kLeaderInk + 1) > kLeaderInk || leader_block(c) != 0))
        return true;
      chosen = c;
      fit = c.is_leader ? LabelFit::leader : LabelFit::clear;
      return false;
    });
    bool halo = false;
    if (!chosen) {
      // 2. The least-covered candidate whose halo hides no protected ink; else 3. the least
      // covered one, without a halo. A candidate that can beat neither is not counted out.
      std::optional<Candidate> best_halo, best;
      int best_halo_cost = 0, best_cost = 0;
      walked = 0;
      p.make(p.block, [&](const Candidate& c) {
        ++walked;
        const int limit = best && best_halo ? std::max(best_cost, best_halo_cost) : INT_MAX;
        // On a label placed before or a marker: only if every candidate is.
        const int on = on_label_or_marker(c) ? kOnLabel : 0;
        if (on >= limit) return true;
        // A leader into a label or out of the drawing area only as a last resort.
        const int lb = leader_block(c);
        // A blocked leader or turning leader costs kBlocked whatever its cells: a candidate whose
        // cheap tests already reach the best so far is not counted (its cost is at least that).
        if (limit != INT_MAX && on + lb + (radial_crosses(c) ? kBlocked : 0) >= limit) return true;
        int k = on + cost(c, limit - on);
        if (k >= limit) return true;
        k += lb;
        if (!best || k < best_cost) best = c, best_cost = k;
        if (best_halo && k >= best_halo_cost) return true;
        if (protect.clear_under(p.block.bounds, c.pose) &&
            halo_clear(protect, p.block.bounds, c.pose) &&
            halo_clear(markers, p.block.bounds, c.pose))
          best_halo = c, best_halo_cost = k;
        return true;
      });
      if (best_halo) {
        chosen = best_halo, halo = true, fit = LabelFit::halo, covered = best_halo_cost;
      } else {
        chosen = best, fit = LabelFit::overlapping, covered = best_cost;
      }
    }
    std::optional<std::pair<Vec2, Vec2>> radial_leader;
    std::vector<LabelReport::Items> items;  // what this label is drawn as, for the DXF
    const auto from = [&](std::size_t layer) {
      items.push_back({layer, out.layers[layer].items.size(), 0});
    };
    const auto to = [&] {
      items.back().count = out.layers[items.back().layer].items.size() - items.back().first;
    };
    if (p.radial) {
      from(p.radial->layer);
      radial_lines_for(out, *p.radial, chosen->angle, p.role);
      to();
      const Vec2 tip = p.radial->centre + p.radial->radius * geom::unit(chosen->angle);
      const auto [r, pose] = Grid::segment(p.radial->centre, tip, kLabelClearanceMm);
      blocked.mark(r, pose);
      radials.push_back(PlacedRadial{p.radial->centre, chosen->angle});
      radial_leader.emplace(p.radial->centre, tip);
    }
    LaidLayer& labels = out.layers[p.label_layer];
    from(p.label_layer);
    if (halo)
      labels.items.push_back(LaidItem{
          PaperFill{rect_ring(p.block.bounds, chosen->pose, kHaloPadMm), true}, p.role, false});
    emit_block(labels, p.block, chosen->pose, p.role);
    to();
    from(p.leader_layer);
    if (const Leader& pl = chosen->leader; !pl.empty()) {
      out.layers[p.leader_layer].items.push_back(
          LaidItem{PaperStroke{pl.polyline(), false, true}, p.role, true});
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
        const auto [r, pose] = Grid::segment(pl[i], pl[i + 1], kLabelClearanceMm);
        blocked.mark(r, pose);
      }
    }
    to();
    // Later labels keep off this one.
    const double pad = kLabelGapMm + kLabelClearanceMm;
    for (const Rect& r : p.block.boxes) {
      blocked.mark(Rect{r.x0 - pad, r.y0 - pad, r.x1 + pad, r.y1 + pad}, chosen->pose);
      placed.mark(Rect{r.x0 - 0.3, r.y0 - 0.3, r.x1 + 0.3, r.y1 + 0.3}, chosen->pose);
      hard.mark(Rect{r.x0 - kHardPadMm, r.y0 - kHardPadMm, r.x1 + kHardPadMm, r.y1 + kHardPadMm},
                chosen->pose);
    }
    std::string text;
    for (const auto& l : p.block.lines) text += (text.empty() ? "" : "\n") + l.text;
    std::vector<Ring> line_boxes;
    for (const Rect& r : p.block.boxes) line_boxes.push_back(rect_ring(r, chosen->pose));
    out.labels.push_back(LabelReport{text, p.role, fit, covered,
                                     rect_ring(p.block.bounds, chosen->pose), std::move(line_boxes),
                                     radial_leader, std::move(items), p.target});
    if (std::getenv("OFFTRACK_DEBUG_LABELS"))
      std::fprintf(stderr, "label '%s': %s, %d cells covered, %zu candidates tried\n", text.c_str(),
                   fit == LabelFit::clear    ? "clear"
                   : fit == LabelFit::leader ? "leader"
                   : fit == LabelFit::halo   ? "halo"
                                             : "overlapping",
                   covered, walked);
  }
}

}  // namespace offtrack::render::detail
