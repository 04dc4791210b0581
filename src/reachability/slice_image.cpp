// SVG and PNG pictures of a map slice.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/reachability/map_slice.hpp"

namespace placecover::reachability {

namespace {

const char* uName(SliceAxis a) { return a == SliceAxis::kX ? "y" : "x"; }
const char* vName(SliceAxis a) { return a == SliceAxis::kZ ? "y" : "z"; }

std::string hexColor(float q) {
  const auto c = qualityColor(q);
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// A tick spacing of 1, 2 or 5 times a power of ten giving about 5-10 ticks over @p span.
double tickStep(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string fmt(const char* f, double x) {
  if (std::abs(x) < 1e-9) x = 0.0;  // no "-0.0" labels
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, x);
  return buf;
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

int cellPixels(const MapSlice& s, int requested) {
  if (requested > 0) return requested;
  const int longest = std::max({s.width, s.height, 1});
  return std::clamp(600 / longest, 1, 24);
}

void svgTicks(std::string& o, const MapSlice& s, int px, int left, int top) {
  const int w = s.width * px;
  const int h = s.height * px;
  const double step = tickStep(std::max(s.width, s.height) * s.cell);
  const char* f = step < 0.1 ? "%.2f" : (step < 1.0 ? "%.1f" : "%.0f");
  for (double x = std::ceil(s.u0 / step) * step; x <= s.u0 + s.width * s.cell + 1e-9; x += step) {
    const double X = left + (x - s.u0) / s.cell * px;
    o += "<line x1='" + fmt("%.1f", X) + "' y1='" + std::to_string(top + h) + "' x2='" +
         fmt("%.1f", X) + "' y2='" + std::to_string(top + h + 5) + "' stroke='black'/>";
    o += "<text x='" + fmt("%.1f", X) + "' y='" + std::to_string(top + h + 18) +
         "' text-anchor='middle'>" + fmt(f, x) + "</text>\n";
  }
  for (double y = std::ceil(s.v0 / step) * step; y <= s.v0 + s.height * s.cell + 1e-9; y += step) {
    const double Y = top + h - (y - s.v0) / s.cell * px;
    o += "<line x1='" + std::to_string(left - 5) + "' y1='" + fmt("%.1f", Y) + "' x2='" +
         std::to_string(left) + "' y2='" + fmt("%.1f", Y) + "' stroke='black'/>";
    o += "<text x='" + std::to_string(left - 8) + "' y='" + fmt("%.1f", Y + 4) +
         "' text-anchor='end'>" + fmt(f, y) + "</text>\n";
  }
  o += "<text x='" + std::to_string(left + w / 2) + "' y='" + std::to_string(top + h + 36) +
       "' text-anchor='middle'>" + uName(s.axis) + " (m)</text>\n";
  o += "<text x='" + std::to_string(left - 45) + "' y='" + std::to_string(top + h / 2) +
       "' text-anchor='middle' transform='rotate(-90 " + std::to_string(left - 45) + " " +
       std::to_string(top + h / 2) + ")'>" + vName(s.axis) + " (m)</text>\n";
}

void svgColorBar(std::string& o, int x, int top, int h) {
  o += "<defs><linearGradient id='jet' x1='0' y1='1' x2='0' y2='0'>";
  for (int i = 0; i <= 8; ++i) {
    o += "<stop offset='" + fmt("%.3f", i / 8.0) + "' stop-color='" +
         hexColor(static_cast<float>(i / 8.0)) + "'/>";
  }
  o += "</linearGradient></defs>\n";
  o += "<rect x='" + std::to_string(x) + "' y='" + std::to_string(top) + "' width='16' height='" +
       std::to_string(h) + "' fill='url(#jet)' stroke='black'/>\n";
  for (int i = 0; i <= 4; ++i) {
    o += "<text x='" + std::to_string(x + 22) + "' y='" + fmt("%.1f", top + h - h * i / 4.0 + 4.0) +
         "'>" + fmt("%.2f", i / 4.0) + "</text>";
  }
  o += "<text x='" + std::to_string(x) + "' y='" + std::to_string(top - 8) + "'>quality</text>\n";
}

std::string writePng(int width, int height, const std::vector<std::uint8_t>& rgb) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&image, nullptr, &size, 0, rgb.data(), 0, nullptr) == 0) {
    throw Error(std::string("sliceToPng: libpng failed: ") + image.message);
  }
  std::string out(size, '\0');
  if (png_image_write_to_memory(&image, out.data(), &size, 0, rgb.data(), 0, nullptr) == 0) {
    throw Error(std::string("sliceToPng: libpng failed: ") + image.message);
  }
  out.resize(size);
  png_image_free(&image);
  return out;
}

}  // namespace

std::string sliceToSvg(const MapSlice& s) {
  const int px = cellPixels(s, 0);
  const int left = 70, top = 40, right = 90, bottom = 50;
  const int w = s.width * px, h = s.height * px;
  const int W = left + w + right, H = top + h + bottom;
  std::string o =
      "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" +
      std::to_string(W) + "' height='" + std::to_string(H) + "' viewBox='0 0 " + std::to_string(W) +
      " " + std::to_string(H) +
      "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
      "fill='white'/>\n";
  o += "<text x='" + std::to_string(left) + "' y='20' font-size='14'>" + xmlEscape(s.robot_name) +
       ": reachability cut " + toString(s.axis) + " in [" + fmt("%.3f", s.layer_min) + ", " +
       fmt("%.3f", s.layer_max) + ") m, " + std::to_string(s.filled) + " reached voxels</text>\n";
  o += "<g shape-rendering='crispEdges'>\n";
  for (int j = 0; j < s.height; ++j) {
    const float* row = &s.quality[static_cast<std::size_t>(j) * static_cast<std::size_t>(s.width)];
    for (int i = 0; i < s.width;) {
      int k = i + 1;
      if (row[i] <= 0.0F) {
        i = k;
        continue;
      }
      while (k < s.width && row[k] == row[i]) ++k;
      o += "<rect x='" + std::to_string(left + i * px) + "' y='" +
           std::to_string(top + h - (j + 1) * px) + "' width='" + std::to_string((k - i) * px) +
           "' height='" + std::to_string(px) + "' fill='" + hexColor(row[i]) + "'/>\n";
      i = k;
    }
  }
  o += "</g>\n<rect x='" + std::to_string(left) + "' y='" + std::to_string(top) + "' width='" +
       std::to_string(w) + "' height='" + std::to_string(h) + "' fill='none' stroke='#888'/>\n";
  svgTicks(o, s, px, left, top);
  svgColorBar(o, left + w + 20, top, std::max(h, 40));
  o += "</svg>\n";
  return o;
}

std::string sliceToPng(const MapSlice& s, int pixels_per_cell) {
  const int px = cellPixels(s, pixels_per_cell);
  const int pad = 10, bar = 16;
  const int w = s.width * px, h = s.height * px;
  const int W = pad + w + 2 * pad + bar + pad, H = pad + std::max(h, 40) + pad;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3U,
                                255);
  auto put = [&](int x, int y, std::array<std::uint8_t, 3> c) {
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(W) +
                            static_cast<std::size_t>(x)) *
                           3U];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  };
  for (int y = 0; y < h; ++y) {
    const int j = s.height - 1 - y / px;
    for (int x = 0; x < w; ++x) {
      const float q = s.quality[static_cast<std::size_t>(j) * static_cast<std::size_t>(s.width) +
                                static_cast<std::size_t>(x / px)];
      if (q > 0.0F) put(pad + x, pad + y, qualityColor(q));
    }
  }
  const std::array<std::uint8_t, 3> grey{136, 136, 136};
  for (int x = -1; x <= w; ++x) {
    put(pad + x, pad - 1, grey);
    put(pad + x, pad + h, grey);
  }
  for (int y = -1; y <= h; ++y) {
    put(pad - 1, pad + y, grey);
    put(pad + w, pad + y, grey);
  }
  const int bh = std::max(h, 40);
  for (int y = 0; y < bh; ++y) {
    const auto c = qualityColor(1.0F - static_cast<float>(y) / static_cast<float>(bh - 1));
    for (int x = 0; x < bar; ++x) put(pad + w + 2 * pad + x, pad + y, c);
  }
  return writePng(W, H, rgb);
}

void writeSliceImage(const std::filesystem::path& path, const MapSlice& slice) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".svg") {
    writeFileAtomic(path, sliceToSvg(slice));
  } else if (ext == ".png") {
    writeFileAtomic(path, sliceToPng(slice));
  } else {
    throw InvalidArgument("writeSliceImage: expected a .svg or .png file name, got '" +
                          path.string() + "'");
  }
}

}  // namespace placecover::reachability
