#pragma once
// Golden-image comparison for the render tests: PNGs read with VTK (no X display needed), compared
// pixel by pixel with a tolerance, and a diff image that shows where they differ.
#include <cstdint>
#include <string>
#include <vector>

namespace graspbox::ui
{

/// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct RgbImage
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb; ///< width * height * 3

  RgbImage() = default;
  RgbImage(int w, int h, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0);
  std::uint8_t* pixel(int x, int y)
  {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
  const std::uint8_t* pixel(int x, int y) const
  {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

/// Reads a PNG (grey, grey+alpha, RGB or RGBA; alpha is dropped). Returns false and sets *error
/// when the file is missing or not a PNG.
bool readPng(const std::string& file, RgbImage* image, std::string* error);
/// Writes an RGB PNG. Returns false and sets *error on failure.
bool writePng(const std::string& file, const RgbImage& image, std::string* error);

struct ImageCompareOptions
{
  /// A pixel differs when the largest of its |R|, |G|, |B| differences exceeds this (0..255).
  int threshold = 8;
  /// The images match when at most this fraction of the pixels differ (0..1).
  double maxFraction = 0.005;
};

struct ImageCompareResult
{
  bool match = false;
  bool sizeMismatch = false;
  long differingPixels = 0;
  double fraction = 0.0; ///< differingPixels / pixel count (1 when the sizes differ)
  int maxDifference = 0; ///< largest channel difference over all pixels (0..255)
  /// One line, e.g. "0.12% of pixels differ by more than 8/255 (max 40/255); allowed 0.50%".
  std::string summary;
};

/// Compares `actual` against `expected`. When `diff` is given it receives an image of expected's
/// size: the expected image dimmed to grey, differing pixels in red (all red when sizes differ).
ImageCompareResult compareImages(const RgbImage& actual, const RgbImage& expected,
  const ImageCompareOptions& options, RgbImage* diff = nullptr);

} // namespace graspbox::ui
