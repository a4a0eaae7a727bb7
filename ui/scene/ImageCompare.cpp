#include "scene/ImageCompare.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace graspbox::ui
{

RgbImage::RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b)
  : width(w)
  , height(h)
  , rgb(static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0) * 3)
{
  for (std::size_t i = 0; i < rgb.size(); i += 3)
  {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

bool readPng(const std::string& file, RgbImage* image, std::string* error)
{
  auto fail = [&](const std::string& why)
  {
    if (error)
      *error = file + ": " + why;
    return false;
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return fail("no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(file.c_str()))
    return fail("not a PNG image");
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3] = { 0, 0, 0 };
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  const int type = data->GetScalarType();
  if (dims[0] <= 0 || dims[1] <= 0 || comps < 1 || comps > 4 || !data->GetScalarPointer())
    return fail("cannot be decoded");
  if (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT)
    return fail("unsupported PNG sample type");
  RgbImage out(dims[0], dims[1]);
  const bool wide = type == VTK_UNSIGNED_SHORT;
  const auto* bytes = static_cast<const unsigned char*>(data->GetScalarPointer());
  const auto* shorts = static_cast<const unsigned short*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
  {
    // VTK's image rows run bottom to top; RgbImage's top to bottom.
    const int row = dims[1] - 1 - y;
    for (int x = 0; x < dims[0]; ++x)
    {
      const std::size_t base = (static_cast<std::size_t>(row) * dims[0] + x) * comps;
      auto sample = [&](int c) -> std::uint8_t
      { return wide ? static_cast<std::uint8_t>(shorts[base + c] >> 8) : bytes[base + c]; };
      std::uint8_t* p = out.pixel(x, y);
      if (comps <= 2) // grey (+ alpha)
        p[0] = p[1] = p[2] = sample(0);
      else
        for (int c = 0; c < 3; ++c)
          p[c] = sample(c);
    }
  }
  *image = std::move(out);
  return true;
}

bool writePng(const std::string& file, const RgbImage& image, std::string* error)
{
  if (image.width <= 0 || image.height <= 0 ||
    image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
  {
    if (error)
      *error = file + ": empty or inconsistent image";
    return false;
  }
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
  {
    const int row = image.height - 1 - y;
    std::copy_n(
      image.pixel(0, y), 3 * image.width, dst + 3 * static_cast<std::size_t>(row) * image.width);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(data);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    if (error)
      *error = file + ": cannot be written";
    return false;
  }
  return true;
}

ImageCompareResult compareImages(const RgbImage& actual, const RgbImage& expected,
  const ImageCompareOptions& options, RgbImage* diff)
{
  ImageCompareResult r;
  char line[256];
  if (actual.width != expected.width || actual.height != expected.height)
  {
    r.sizeMismatch = true;
    r.fraction = 1.0;
    r.differingPixels = static_cast<long>(expected.width) * expected.height;
    std::snprintf(line, sizeof line, "size %dx%d differs from the baseline's %dx%d", actual.width,
      actual.height, expected.width, expected.height);
    r.summary = line;
    if (diff)
      *diff = RgbImage(std::max(expected.width, 1), std::max(expected.height, 1), 255, 0, 0);
    return r;
  }
  if (diff)
    *diff = RgbImage(expected.width, expected.height);
  const std::size_t n = static_cast<std::size_t>(expected.width) * expected.height;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint8_t* a = actual.rgb.data() + 3 * i;
    const std::uint8_t* e = expected.rgb.data() + 3 * i;
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(static_cast<int>(a[c]) - static_cast<int>(e[c])));
    r.maxDifference = std::max(r.maxDifference, d);
    const bool differs = d > options.threshold;
    if (differs)
      ++r.differingPixels;
    if (diff)
    {
      std::uint8_t* p = diff->rgb.data() + 3 * i;
      if (differs)
      {
        p[0] = 255;
        p[1] = 0;
        p[2] = 0;
      }
      else
      {
        // Expected image as faint grey, so the red marks stand out but the scene stays legible.
        const int grey = (e[0] * 30 + e[1] * 59 + e[2] * 11) / 100;
        p[0] = p[1] = p[2] = static_cast<std::uint8_t>(160 + grey * 95 / 255);
      }
    }
  }
  r.fraction = n > 0 ? static_cast<double>(r.differingPixels) / static_cast<double>(n) : 0.0;
  r.match = r.fraction <= options.maxFraction;
  std::snprintf(line, sizeof line,
    "%.3f%% of pixels differ by more than %d/255 (max %d/255); allowed %.3f%%", 100.0 * r.fraction,
    options.threshold, r.maxDifference, 100.0 * options.maxFraction);
  r.summary = line;
  return r;
}

} // namespace graspbox::ui
