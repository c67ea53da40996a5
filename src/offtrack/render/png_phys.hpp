// The PNG's physical size: a pHYs chunk (PNG specification, 2nd edition, W3C/ISO 15948:2003,
// section 11.3.5.3) saying how many pixels make a metre, so a word processor or layout program
// places a 200-dpi drawing at its true size (Cairo writes no pHYs: readers then assume 72 dpi).
#pragma once

#include <string>

namespace offtrack::render::detail {

/// `png` (a PNG stream that begins with its IHDR chunk, as Cairo writes it) with a pHYs chunk
/// after IHDR: round(dpi / 0.0254) pixels per metre on both axes, unit specifier 1 (metre).
/// Throws std::invalid_argument if `png` does not start with a PNG signature and IHDR, or if it
/// already has a pHYs chunk before its image data.
std::string with_png_phys(const std::string& png, double dpi);

/// The CRC-32 of the PNG specification (ISO 3309 polynomial, as in its annex D) over `bytes`.
unsigned long png_crc(const std::string& bytes);

}  // namespace offtrack::render::detail
