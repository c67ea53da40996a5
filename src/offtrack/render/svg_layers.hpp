// SVG layers that drawing programs show as layers: each scene layer drawn into its own Cairo SVG
// document, then the documents merged into one whose top-level groups are Inkscape layers,
//   <g inkscape:groupmode="layer" id="layer3" inkscape:label="paths"> ... </g>
// (the Inkscape SVG extension, namespace http://www.inkscape.org/namespaces/inkscape; Inkscape
// lists them in its Layers dialog, Illustrator imports top-level groups as layers). The page
// size and units (width="297mm", viewBox in mm) are the first document's.
#pragma once

#include <string>
#include <vector>

namespace offtrack::render::detail {

struct SvgPart {
  std::string label;  ///< the layer's name (any text: XML-escaped here)
  std::string svg;    ///< a whole SVG document as Cairo writes it (<defs>, then one <g>)
};

/// One document holding every part's drawing, in order, each in its own layer group. Element ids
/// are made unique per part ("l3-glyph0-1"), and every reference (href="#...", url(#...)) follows
/// them. Throws std::invalid_argument if a part is not an SVG document in Cairo's shape.
std::string merge_svg_layers(const std::vector<SvgPart>& parts);

}  // namespace offtrack::render::detail
