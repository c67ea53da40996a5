// Reading a plan from ASCII DXF with dxflib: LINE, LWPOLYLINE, POLYLINE (2D, with bulges), ARC and
// CIRCLE in model space, by layer, with entity handles; $INSUNITS for the units. Entities inside
// BLOCK definitions and in paper space are skipped (a plan's kerbs are drawn in model space).
// Entities whose extrusion is (0, 0, -1) (mirrored in CAD) are mapped to world coordinates by
// x -> -x with their bulges negated; other extrusions are not planar plan geometry and are skipped.
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/dxf_scan.hpp"
#include "offtrack/io/plan.hpp"
#include "offtrack/io/plan_extent.hpp"

namespace offtrack::io::detail {

namespace {

/// DXF $INSUNITS codes (DXF reference, HEADER section) to plan unit names.
std::optional<std::string> insunits_name(int code) {
  switch (code) {
    case 1:
      return "in";
    case 2:
      return "ft";
    case 4:
      return "mm";
    case 5:
      return "cm";
    case 6:
      return "m";
    case 21:
      return "us_ft";
    default:
      return std::nullopt;
  }
}

class Collector : public DL_CreationAdapter {
 public:
  std::vector<PlanShape> shapes;
  std::optional<int> insunits;
  int skipped_3d = 0;

  void setVariableInt(const std::string& key, int value, int /*code*/) override {
    if (key == "$INSUNITS") insunits = value;
  }
  void addBlock(const DL_BlockData&) override {
    flush();
    in_block_ = true;
  }
  void endBlock() override { in_block_ = false; }

  void addLine(const DL_LineData& d) override {
    flush();
    if (!wanted()) return;
    PlanShape s = start("LINE");
    s.points = {{d.x1, d.y1}, {d.x2, d.y2}};
    s.bulges = {0.0, 0.0};
    push(std::move(s), false);  // LINE is always in WCS
  }
  void addArc(const DL_ArcData& d) override {
    flush();
    if (!wanted()) return;
    double sweep = std::fmod(d.angle2 - d.angle1, 360.0);
    if (sweep <= 0) sweep += 360.0;
    const double a1 = geom::rad(d.angle1), a2 = a1 + geom::rad(sweep);
    const geom::Vec2 c(d.cx, d.cy);
    PlanShape s = start("ARC");
    if (sweep < 359.999999) {
      s.points = {c + d.radius * geom::unit(a1), c + d.radius * geom::unit(a2)};
      s.bulges = {std::tan(geom::rad(sweep) / 4), 0.0};
    } else {
      s.entity = "ARC";
      s.points = {c + d.radius * geom::unit(a1), c - d.radius * geom::unit(a1)};
      s.bulges = {1.0, 1.0};
      s.closed = true;
    }
    push(std::move(s), true);
  }
  void addCircle(const DL_CircleData& d) override {
    flush();
    if (!wanted()) return;
    PlanShape s = start("CIRCLE");
    s.points = {{d.cx + d.radius, d.cy}, {d.cx - d.radius, d.cy}};
    s.bulges = {1.0, 1.0};
    s.closed = true;
    push(std::move(s), true);
  }
  void addPolyline(const DL_PolylineData& d) override {
    flush();
    if (!wanted()) return;
    if (d.flags & (8 | 16 | 64)) {  // 3D polyline, polygon mesh, polyface mesh
      ++skipped_3d;
      return;
    }
    current_ = std::make_unique<PlanShape>(start(pending_entity()));
    current_->closed = (d.flags & 1) != 0;
    current_extrusion_ = mirrored();
  }
  void addVertex(const DL_VertexData& d) override {
    if (!current_) return;
    current_->points.emplace_back(d.x, d.y);
    current_->bulges.push_back(d.bulge);
  }
  void endEntity() override {}
  void endSequence() override { flush(); }

  // Every other entity ends a pending polyline.
  void addPoint(const DL_PointData&) override { flush(); }
  void addText(const DL_TextData&) override { flush(); }
  void addMText(const DL_MTextData&) override { flush(); }
  void addInsert(const DL_InsertData&) override { flush(); }
  void addHatch(const DL_HatchData&) override { flush(); }
  void addSpline(const DL_SplineData&) override { flush(); }
  void addEllipse(const DL_EllipseData&) override { flush(); }

  void processCodeValuePair(unsigned int code, const std::string& value) override {
    // dxflib reports the entity type (group 0) here before it dispatches: remember whether a
    // polyline is an LWPOLYLINE or an old-style POLYLINE.
    if (code == 0) last_type_ = value;
  }

  void flush() {
    if (!current_) return;
    std::unique_ptr<PlanShape> s = std::move(current_);
    if (s->points.size() >= 2) push(std::move(*s), current_extrusion_ != 0);
  }

 private:
  bool in_block_ = false;
  int current_extrusion_ = 0;
  std::unique_ptr<PlanShape> current_;
  std::string last_type_;

  std::string pending_entity() const {
    return last_type_ == "POLYLINE" ? "POLYLINE" : "LWPOLYLINE";
  }
  bool wanted() { return !in_block_ && !getAttributes().isInPaperSpace(); }
  /// +1 mirrored extrusion (0, 0, -1), 0 normal, -1 anything else.
  int mirrored() {
    double dir[3];
    getExtrusion()->getDirection(dir);
    if (std::abs(dir[0]) < 1e-12 && std::abs(dir[1]) < 1e-12) return dir[2] < 0 ? 1 : 0;
    return -1;
  }
  PlanShape start(const std::string& entity) {
    PlanShape s;
    s.layer = getAttributes().getLayer();
    const int h = getAttributes().getHandle();
    s.handle = h >= 0 ? fmt::format("{:X}", h) : "?";
    s.entity = entity;
    return s;
  }
  void push(PlanShape s, bool ocs) {
    if (ocs) {
      const int m = current_ ? current_extrusion_ : mirrored();
      if (m < 0) {
        ++skipped_3d;
        return;
      }
      if (m == 1) {
        for (geom::Vec2& p : s.points) p.x() = -p.x();
        for (double& b : s.bulges) b = -b;
      }
    }
    shapes.push_back(std::move(s));
  }
};

}  // namespace

Plan read_dxf_plan(const std::string& file, const std::string& text,
                   const std::optional<std::string>& units, const Location& where) {
  // Lines, numbers and counts first (dxf_scan.hpp): dxflib trusts them.
  scan_dxf(file, text);
  Collector c;
  DL_Dxf dxf;
  std::istringstream stream(text);
  if (!dxf.in(stream, &c))
    throw InputError(where, "", fmt::format("cannot read '{}' as DXF", file),
                     "save the drawing as ASCII DXF");
  c.flush();
  Plan plan;
  plan.file = file;
  if (units) {
    plan.units = *units;
  } else if (c.insunits && insunits_name(*c.insunits)) {
    plan.units = *insunits_name(*c.insunits);
  } else {
    throw InputError(
        where, "units",
        c.insunits ? fmt::format("plan '{}' has $INSUNITS = {} ({}), so its length "
                                 "unit is unknown",
                                 file, *c.insunits, *c.insunits == 0 ? "unitless" : "not supported")
                   : fmt::format("plan '{}' has no $INSUNITS, so its length unit is "
                                 "unknown",
                                 file),
        "give the plan's units (units = \"m\", \"ft\", \"mm\", ... or --plan-units)");
  }
  plan.metres_per_unit = *plan_units(plan.units);
  for (PlanShape& s : c.shapes) {
    // Bulge polylines: every piece must have finite geometry; drop zero-length repeats.
    std::vector<geom::Vec2> pts;
    std::vector<double> bul;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (!pts.empty() && pts.back() == s.points[i]) {
        bul.back() = s.bulges[i];
        continue;
      }
      pts.push_back(s.points[i]);
      bul.push_back(s.bulges[i]);
    }
    if (s.closed && pts.size() > 1 && pts.front() == pts.back()) {
      pts.pop_back();
      bul.pop_back();
    }
    if (pts.size() < 2) continue;
    s.points = std::move(pts);
    s.bulges = std::move(bul);
    plan.shapes.push_back(std::move(s));
  }
  check_plan_extent(plan, where);
  localise(plan, where);
  return plan;
}

}  // namespace offtrack::io::detail
