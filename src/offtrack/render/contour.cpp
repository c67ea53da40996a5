#include "offtrack/render/contour.hpp"

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

namespace offtrack::render {

namespace {

// One crossing of a level on a grid edge, with the edge's global id (for joining).
struct Crossing {
  std::int64_t edge;
  Vec2 point;
};

// The boundary walk of cell (i, j) for `level`: corners c0 (i,j), c1 (i+1,j), c2 (i+1,j+1),
// c3 (i,j+1) counter-clockwise; each item a corner (high or not) or the crossing after it.
struct Walk {
  bool high[4];
  bool has_crossing[4];  // on the edge from corner k to corner k+1
  Crossing crossing[4];
  Vec2 corner[4];
};

Walk walk(const ScalarGrid& g, std::size_t i, std::size_t j, double level) {
  const std::size_t nx = g.xs.size();
  const std::size_t ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
  Walk w;
  for (int k = 0; k < 4; ++k) {
    w.corner[k] = {g.xs[ci[k]], g.ys[cj[k]]};
    w.high[k] = g.at(ci[k], cj[k]) >= level;
  }
  for (int k = 0; k < 4; ++k) {
    const int m = (k + 1) % 4;
    w.has_crossing[k] = w.high[k] != w.high[m];
    if (!w.has_crossing[k]) continue;
    // Canonical direction: from the corner with the smaller (j, i) to the larger, so that both
    // cells sharing the edge compute the same point.
    int a = k, b = m;
    if (cj[a] > cj[b] || (cj[a] == cj[b] && ci[a] > ci[b])) std::swap(a, b);
    const double za = g.at(ci[a], cj[a]), zb = g.at(ci[b], cj[b]);
    const double t = (level - za) / (zb - za);
    const Vec2 pa = w.corner[a], pb = w.corner[b];
    const bool horizontal = cj[a] == cj[b];
    const std::int64_t id =
        2 * static_cast<std::int64_t>(cj[a] * nx + ci[a]) + (horizontal ? 0 : 1);
    w.crossing[k] = {id, horizontal ? Vec2(pa.x() + t * (pb.x() - pa.x()), pa.y())
                                    : Vec2(pa.x(), pa.y() + t * (pb.y() - pa.y()))};
  }
  return w;
}

}  // namespace

void validate(const ScalarGrid& g) {
  if (g.xs.size() < 2 || g.ys.size() < 2)
    throw std::invalid_argument("contour grid: needs at least 2 x 2 samples");
  if (g.values.size() != g.xs.size() * g.ys.size())
    throw std::invalid_argument("contour grid: values must hold xs.size() * ys.size() samples");
  for (const auto* axis : {&g.xs, &g.ys})
    for (std::size_t k = 0; k < axis->size(); ++k)
      if (!std::isfinite((*axis)[k]) || (k > 0 && !((*axis)[k] > (*axis)[k - 1])))
        throw std::invalid_argument("contour grid: xs and ys must be finite and increasing");
  for (const double v : g.values)
    if (!std::isfinite(v)) throw std::invalid_argument("contour grid: values must be finite");
}

std::vector<std::vector<Vec2>> contour_polylines(const ScalarGrid& g, double level) {
  validate(g);
  struct Segment {
    Crossing from, to;
    bool used = false;
  };
  std::vector<Segment> segments;
  for (std::size_t j = 0; j + 1 < g.ys.size(); ++j)
    for (std::size_t i = 0; i + 1 < g.xs.size(); ++i) {
      const Walk w = walk(g, i, j, level);
      // Exit crossings (high -> low) join the next entry crossing (low -> high) along the walk.
      for (int k = 0; k < 4; ++k) {
        if (!w.has_crossing[k] || !w.high[k]) continue;
        for (int s = 1; s < 4; ++s) {
          const int m = (k + s) % 4;
          if (w.has_crossing[m] && !w.high[m]) {
            segments.push_back({w.crossing[k], w.crossing[m]});
            break;
          }
        }
      }
    }
  std::map<std::int64_t, std::size_t> starting;  // edge id -> segment starting there
  std::map<std::int64_t, bool> has_incoming;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    starting[segments[s].from.edge] = s;
    has_incoming[segments[s].to.edge] = true;
  }
  std::vector<std::vector<Vec2>> lines;
  auto trace = [&](std::size_t s) {
    std::vector<Vec2> line{segments[s].from.point};
    while (!segments[s].used) {
      segments[s].used = true;
      line.push_back(segments[s].to.point);
      const auto next = starting.find(segments[s].to.edge);
      if (next == starting.end()) break;
      s = next->second;
    }
    lines.push_back(std::move(line));
  };
  for (std::size_t s = 0; s < segments.size(); ++s)  // open lines start on the grid's border
    if (!segments[s].used && !has_incoming.count(segments[s].from.edge)) trace(s);
  for (std::size_t s = 0; s < segments.size(); ++s)  // the rest are closed
    if (!segments[s].used) trace(s);
  return lines;
}

std::vector<std::vector<Vec2>> superlevel_rings(const ScalarGrid& g, double level) {
  validate(g);
  std::vector<std::vector<Vec2>> rings;
  for (std::size_t j = 0; j + 1 < g.ys.size(); ++j) {
    std::size_t run_start = 0;
    bool in_run = false;
    auto close_run = [&](std::size_t end) {  // cells run_start .. end-1 are wholly high
      if (!in_run) return;
      rings.push_back({{g.xs[run_start], g.ys[j]},
                       {g.xs[end], g.ys[j]},
                       {g.xs[end], g.ys[j + 1]},
                       {g.xs[run_start], g.ys[j + 1]}});
      in_run = false;
    };
    for (std::size_t i = 0; i + 1 < g.xs.size(); ++i) {
      const Walk w = walk(g, i, j, level);
      const int highs = w.high[0] + w.high[1] + w.high[2] + w.high[3];
      if (highs == 4) {
        if (!in_run) run_start = i, in_run = true;
        continue;
      }
      close_run(i);
      if (highs == 0) continue;
      std::vector<Vec2> ring;
      for (int k = 0; k < 4; ++k) {
        if (w.high[k]) ring.push_back(w.corner[k]);
        if (w.has_crossing[k]) ring.push_back(w.crossing[k].point);
      }
      rings.push_back(std::move(ring));
    }
    close_run(g.xs.size() - 1);
  }
  return rings;
}

}  // namespace offtrack::render
