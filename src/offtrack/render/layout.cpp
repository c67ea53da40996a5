// The layout stage. See layout.hpp; the label placer is placer.cpp, its candidates
// label_candidates.cpp.
#include "offtrack/render/layout.hpp"

#include <cmath>
#include <optional>

#include "offtrack/render/label_candidates.hpp"
#include "offtrack/render/placer.hpp"
#include "offtrack/render/text_block.hpp"

namespace offtrack::render {

using detail::arrowhead;
using detail::Block;
using detail::Candidate;
using detail::CandidateSink;
using detail::emit_block;
using detail::make_block;
using detail::Pending;
using detail::Pose;
using detail::Radial;
using detail::readable;
using detail::rotate;

bool halo_may_cover(const std::string& role) {
  if (role == "vehicle_outline" || role == "vehicle_wheels" || role == "wheel_paths") return false;
  return !(role.size() > 5 && role.compare(role.size() - 5, 5, "_path") == 0);
}

namespace {

/// The layout under construction.
class Builder {
 public:
  Builder(const Scene& scene, const Style& style, const PageSetup& page, const Placement& placement)
      : scene_(scene), style_(style), page_(page), placement_(placement) {
    for (const Layer& l : scene.layers) out_.layers.push_back(LaidLayer{l.name, l.space, {}});
  }

  Layout run() {
    for (std::size_t li = 0; li < scene_.layers.size(); ++li) {
      const Layer& layer = scene_.layers[li];
      for (const Item& item : layer.items) {
        layer_ = li;
        space_ = layer.space;
        item_ = &item;
        s_ = &style_.role(item.role);
        std::visit(*this, item.shape);
      }
    }
    detail::place_labels(pending_, out_, style_, page_, placement_);
    return std::move(out_);
  }

  // Pass-through geometry.
  template <class S>
  void keep(const S& s) {
    out_.layers[layer_].items.push_back(LaidItem{s, item_->role, item_->obstacle});
  }
  void operator()(const Polyline& s) { keep(s); }
  void operator()(const Polygon& s) { keep(s); }
  void operator()(const Circle& s) {
    keep(s);
    const Vec2 c = to_paper(s.centre);
    const double r = length(s.radius);
    if (!(r <= kMarkerMaxRadiusMm)) return;
    const double e = r + 0.5 * s_->line_width_mm;  // ink reaches half a line beyond the radius
    out_.markers.push_back(
        MarkerReport{c, r, item_->role,
                     Ring{c + Vec2(-e, -e), c + Vec2(e, -e), c + Vec2(e, e), c + Vec2(-e, e)}});
  }
  void operator()(const Arc& s) { keep(s); }
  void operator()(const Hatch& s) { keep(s); }

  void operator()(const Text& t) {
    if (t.text.empty()) return;
    const Block b =
        make_block(t.text, t.halign, t.valign, t.size_pt.value_or(s_->font_size_pt), s_->font);
    const Pose pose{to_paper(t.anchor), t.rotation};
    if (!t.movable || b.empty()) {
      emit_block(out_.layers[layer_], b, pose, item_->role);
      return;
    }
    Pending p{b, item_->role, layer_, ensure(kDimensionsLayer), {}, std::nullopt, std::nullopt};
    p.target = to_paper(t.target.value_or(t.anchor));
    p.make = [pose, target = *p.target](const Block& block, const CandidateSink& out) {
      return around(out, block, pose, target);
    };
    pending_.push_back(std::move(p));
  }

  void operator()(const Dimension& d) {
    Vec2 a = to_paper(d.a), b = to_paper(d.b);
    const double len = (b - a).norm();
    if (!(len > 0)) return;
    const Vec2 u = (b - a) / len, left(-u.y(), u.x());
    if (d.offset_mm != 0) {
      const double sign = d.offset_mm > 0 ? 1 : -1;
      const double gap = 1.0, over = 1.5;
      const Vec2 da = a + d.offset_mm * left, db = b + d.offset_mm * left;
      if (std::abs(d.offset_mm) > gap) {
        line({a + sign * gap * left, da + sign * over * left}, true);
        line({b + sign * gap * left, db + sign * over * left}, true);
      }
      a = da;
      b = db;
    }
    const double arrow = s_->arrow_mm;
    if (len >= 2.5 * arrow) {  // arrows inside, tips on the points
      line({a + 0.5 * arrow * u, b - 0.5 * arrow * u}, false);
      fill(arrowhead(a, -u, arrow));
      fill(arrowhead(b, u, arrow));
    } else {  // too short: arrows outside pointing in, with short leaders
      line({a - 2 * arrow * u, b + 2 * arrow * u}, false);
      fill(arrowhead(a, u, arrow));
      fill(arrowhead(b, -u, arrow));
    }
    if (d.movable) {
      label_along(d.label, a, b, 0.5);
    } else {
      label_fixed(d.label, a, b);
    }
  }

  void operator()(const RadialDimension& d) {
    const Vec2 c = to_paper(d.centre);
    const double r = length(d.radius);
    const double arrow = s_->arrow_mm;
    if (d.label.empty() || !(d.angle_range > 0)) {
      radial_lines(c, r, d.angle, layer_, item_->obstacle);
      if (!d.label.empty()) {
        const Vec2 tip = c + r * geom::unit(d.angle);
        label_along(d.label, c, tip, 2.0 / 3.0, arrow + 0.5, true);
      }
      return;
    }
    // The leader turns with its label: candidates at angles away from the preferred one in
    // steps of about 1 mm at the arrow tip, along the leader first (any angle), then beyond it.
    ensure(kLabelsLayer);
    const Block b = make_block(d.label, HAlign::left, VAlign::baseline, s_->font_size_pt, s_->font);
    Pending p{b,  item_->role,  ensure(kLabelsLayer), ensure(kDimensionsLayer),
              {}, std::nullopt, std::nullopt};
    p.radial = Radial{c, r, arrow, layer_, item_->obstacle, d.separation};
    // Along the leader, the label keeps out of the inner quarter and of the disc in which its
    // neighbours (at least `separation` away) come closer than its height and two clearances.
    const double height = b.bounds.y1 - b.bounds.y0;
    const double converge =
        d.separation > 0 ? (height + 2 * kLabelClearanceMm) / std::sin(d.separation) : 0.0;
    const double inner = std::max(0.25 * r, converge);
    // Steps of about 1 mm where the label is: at the tip, or (through the centre) at its far end.
    const auto angles_at = [&](double reach) {
      const double step = std::max(1.0 / std::max(reach, 1.0), geom::rad(0.25));
      std::vector<double> out{d.angle};
      for (int k = 1; k * step <= d.angle_range + 1e-12; ++k) {
        out.push_back(d.angle + k * step);
        out.push_back(d.angle - k * step);
      }
      return out;
    };
    const std::vector<double> angles = angles_at(r);
    const std::vector<double> through = angles_at(inner + (b.bounds.x1 - b.bounds.x0));
    const double half = 0.5 * s_->line_width_mm;
    // Passes: along the leader, beyond its tip (rotated), beyond it on a landing (level), and on
    // the leader's extension through the centre, out of the disc where radii converge; an inner
    // radius tries the extension through the centre second.
    const bool inner_first = d.inner;
    p.make = [=](const Block& block, const CandidateSink& out) {
      const int order[2][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}};
      for (int pass : order[inner_first ? 1 : 0])
        for (double ang : pass == 3 ? through : angles) {
          const CandidateSink at_angle = [&](const Candidate& made) {
            Candidate turned = made;
            turned.angle = ang;
            return out(turned);
          };
          const Vec2 tip = c + r * geom::unit(ang);
          bool more = true;
          if (pass == 0) {
            const Vec2 end = tip - (arrow + 0.5) * geom::unit(ang);
            if (r > arrow + 0.5) more = along(at_angle, block, c, end, 2.0 / 3.0, half, inner);
          } else if (pass == 1) {
            more = beyond(at_angle, block, c, tip, half);
          } else if (pass == 2) {
            more = landing(at_angle, block, c, tip, half);
          } else {
            more = beyond(at_angle, block, tip, c, half, inner + 30, inner);
          }
          if (!more) return false;
        }
      return true;
    };
    // No candidate (a radius too small for any): the leader as it is, the label half-way along.
    bool any = false;
    p.make(b, [&](const Candidate&) { return !(any = true); });
    if (!any) {
      radial_lines(c, r, d.angle, layer_, item_->obstacle);
      p.radial.reset();
      const Candidate only{Pose{c + 0.5 * r * geom::unit(d.angle), readable(geom::unit(d.angle))},
                           {},
                           false,
                           d.angle};
      p.make = [only](const Block&, const CandidateSink& out) { return out(only); };
    }
    pending_.push_back(std::move(p));
  }

 private:
  /// A radial dimension's leader and arrowhead (paper mm) on output layer `layer`.
  void radial_lines(const Vec2& c, double r, double angle, std::size_t layer, bool obstacle) {
    const Vec2 u = geom::unit(angle), tip = c + r * u;
    out_.layers[layer].items.push_back(LaidItem{
        PaperStroke{{c, tip - 0.5 * s_->arrow_mm * u}, false, false}, item_->role, obstacle});
    out_.layers[layer].items.push_back(
        LaidItem{PaperFill{arrowhead(tip, u, s_->arrow_mm), false}, item_->role, obstacle});
  }

  Vec2 to_paper(const Vec2& p) const { return space_ == Space::world ? placement_.to_paper(p) : p; }
  double length(double l) const { return space_ == Space::world ? placement_.to_paper(l) : l; }

  void line(std::vector<Vec2> pts, bool solid) {
    out_.layers[layer_].items.push_back(
        LaidItem{PaperStroke{std::move(pts), false, solid}, item_->role, item_->obstacle});
  }
  void fill(Ring ring) {
    out_.layers[layer_].items.push_back(
        LaidItem{PaperFill{std::move(ring), false}, item_->role, item_->obstacle});
  }

  /// The index of the output layer `name`, appended (in the current item's space) if absent.
  std::size_t ensure(const char* name) {
    for (std::size_t i = 0; i < out_.layers.size(); ++i)
      if (out_.layers[i].name == name) return i;
    out_.layers.push_back(LaidLayer{name, space_, {}});
    return out_.layers.size() - 1;
  }

  /// A dimension label's text, shaped and waiting for its candidates (none for empty text).
  std::optional<Pending> dimension_label(const std::string& text) {
    const std::size_t labels = ensure(kLabelsLayer);
    if (text.empty()) return std::nullopt;
    const Block b = make_block(text, HAlign::left, VAlign::baseline, s_->font_size_pt, s_->font);
    if (b.empty()) return std::nullopt;
    return Pending{b,  item_->role,  labels,      ensure(kDimensionsLayer),
                   {}, std::nullopt, std::nullopt};
  }

  /// A dimension label centred on from -> to and above it as the text reads: where its builder
  /// put it.
  void label_fixed(const std::string& text, const Vec2& from, const Vec2& to) {
    std::optional<Pending> pending = dimension_label(text);
    if (!pending) return;
    Pending& p = *pending;
    const Block& b = p.block;
    const Vec2 d = to - from;
    if (!(d.norm() > 0)) return;
    const double rot = readable(d);
    const Vec2 up = rotate(Vec2(0, 1), rot);
    const double clear = kLabelClearanceMm + 0.5 * s_->line_width_mm + 0.1;
    const double cx = 0.5 * (b.bounds.x0 + b.bounds.x1);
    const Vec2 mid = 0.5 * (from + to);
    const Candidate only{
        Pose{mid + (clear - b.bounds.y0) * up - rotate(Vec2(cx, 0), rot), rot}, {}, false};
    p.make = [only](const Block&, const CandidateSink& out) { return out(only); };
    pending_.push_back(std::move(p));
  }

  /// A dimension label along from -> to, movable along the line and beyond `to`.
  void label_along(const std::string& text, const Vec2& from, const Vec2& to, double preferred,
                   double end_clear = 0.5, bool radial = false) {
    std::optional<Pending> pending = dimension_label(text);
    if (!pending) return;
    Pending& p = *pending;
    const Vec2 d = to - from;
    const double len = d.norm();
    const Vec2 end = len > end_clear ? to - end_clear * d / len : to;
    const double half = 0.5 * s_->line_width_mm;
    p.make = [=](const Block& block, const CandidateSink& out) {
      bool made = false;
      const CandidateSink counted = [&](const Candidate& c) { return made = true, out(c); };
      // Radii: keep clear of the centre's clutter (the inner quarter).
      if (!along(counted, block, from, end, preferred, half, radial ? 0.25 * len : 0) ||
          !beyond(counted, block, from, to, half, radial ? 40 : 12) ||
          (!radial && !beyond(counted, block, to, from, half, 12)))
        return false;
      // Too short for anything: centred on the line, as it is.
      return made || out(Candidate{Pose{0.5 * (from + to), readable(d)}, {}, false});
    };
    pending_.push_back(std::move(p));
  }

  const Scene& scene_;
  const Style& style_;
  const PageSetup& page_;
  const Placement& placement_;
  Layout out_;
  std::vector<Pending> pending_;
  std::size_t layer_ = 0;
  Space space_ = Space::world;
  const Item* item_ = nullptr;
  const RoleStyle* s_ = nullptr;
  std::string item_role_;
};

}  // namespace

Layout lay_out(const Scene& scene, const Style& style, const PageSetup& page,
               const Placement& placement) {
  return Builder(scene, style, page, placement).run();
}
}  // namespace offtrack::render
