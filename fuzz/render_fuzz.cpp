// libFuzzer target, structure-aware: a Scene of every shape kind with fuzzed coordinates, radii,
// angles, spacings and texts (numbers.hpp), rendered to memory as SVG, PDF, PNG or DXF at a fuzzed
// scale. A scene may be refused (std::invalid_argument from validate(), offtrack::InputError for
// the page); nothing else may escape, and the output must be non-empty.
#include <cstdlib>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "numbers.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/render/render.hpp"

namespace {

namespace render = offtrack::render;
using offtrack::fuzz::number;

render::Vec2 point(FuzzedDataProvider& in) {
  return {number(in, 20), number(in, 20)};
}

render::Ring ring(FuzzedDataProvider& in) {
  render::Ring r;
  const int n = in.ConsumeIntegralInRange<int>(0, 12);
  for (int i = 0; i < n; ++i) r.push_back(point(in));
  return r;
}

render::Shape shape(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return render::Polyline{ring(in), in.ConsumeBool()};
    case 1:
      return render::Polygon{
          {ring(in), ring(in)},
          in.ConsumeBool() ? render::FillRule::nonzero : render::FillRule::even_odd};
    case 2:
      return render::Circle{point(in), number(in, 5)};
    case 3:
      return render::Arc{point(in), number(in, 5), number(in, 1), number(in, 3)};
    case 4: {
      render::Text t;
      t.anchor = point(in);
      t.text = in.ConsumeRandomLengthString(40);
      t.rotation = number(in, 0.5);
      if (in.ConsumeBool()) t.size_pt = number(in, 10);
      return t;
    }
    case 5:
      return render::Dimension{point(in), point(in), in.ConsumeRandomLengthString(12),
                               number(in, 5)};
    case 6:
      return render::RadialDimension{point(in), number(in, 10), number(in, 1),
                                     in.ConsumeRandomLengthString(12)};
    default: {
      render::Hatch h;
      h.rings = {ring(in)};
      h.angle = number(in, 0.8);
      h.spacing_mm = number(in, 2);
      return h;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  static const render::Style style = render::default_style();
  const auto& roles = render::known_roles();
  render::Scene scene;
  const int layers = in.ConsumeIntegralInRange<int>(1, 3);
  for (int l = 0; l < layers; ++l) {
    render::Layer& layer =
        scene.layer("layer" + std::to_string(l),
                    in.ConsumeBool() ? render::Space::paper : render::Space::world);
    const int items = in.ConsumeIntegralInRange<int>(0, 6);
    for (int i = 0; i < items; ++i)
      layer.add(shape(in), roles[in.ConsumeIntegralInRange<std::size_t>(0, roles.size() - 1)]);
  }
  try {
    render::PageSetup page{render::parse_paper("A4"), render::Orientation::landscape, {}};
    const render::Scale scale = render::parse_scale(in.PickValueInArray({"1:1", "1:200", "1:1e6"}));
    const render::Placement placement =
        render::place_centred(render::world_bounds(scene), scale, page.drawable());
    render::RenderOptions options;
    options.dpi = 30;
    const render::Format format = in.PickValueInArray(
        {render::Format::svg, render::Format::pdf, render::Format::png, render::Format::dxf});
    const std::string bytes =
        render::render_to_memory(scene, style, page, placement, format, options);
    if (bytes.empty()) std::abort();
  } catch (const offtrack::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
