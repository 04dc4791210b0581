// Typed JSON access, rounding and mesh encoding of the report data (see report_internal.hpp).
#include <bit>
#include <cmath>
#include <cstring>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/io/report.hpp"
#include "report_internal.hpp"

namespace placecover::io {

using nlohmann::json;

namespace report_detail {

JsonReader JsonReader::operator[](const std::string& key) const {
  if (!j_.is_object()) fail("expected an object");
  const std::string sub = path_.empty() ? key : path_ + "." + key;
  if (!j_.contains(key)) throw ParseError(file_, "missing key '" + sub + "'");
  return {j_.at(key), file_, sub};
}

JsonReader JsonReader::at(std::size_t i) const {
  if (i >= size()) fail("index " + std::to_string(i) + " out of range");
  return {j_.at(i), file_, path_ + "[" + std::to_string(i) + "]"};
}

std::size_t JsonReader::size() const {
  if (!j_.is_array()) fail("expected an array");
  return j_.size();
}

double JsonReader::number() const {
  if (!j_.is_number()) fail("expected a number");
  const double v = j_.get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

std::int64_t JsonReader::integer() const {
  if (!j_.is_number_integer()) fail("expected an integer");
  return j_.get<std::int64_t>();
}

std::string JsonReader::string() const {
  if (!j_.is_string()) fail("expected a string");
  return j_.get<std::string>();
}

std::vector<double> JsonReader::numbers() const {
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(i).number();
  return out;
}

void JsonReader::fail(const std::string& what) const {
  throw ParseError(file_,
                   (path_.empty() ? std::string("document") : "key '" + path_ + "'") + ": " + what);
}

json readJsonFile(const std::filesystem::path& path) {
  const std::string text = limits::readInputFile(path, limits::kMaxTextFileBytes);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e4000
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    for (auto& c : what) c = c == '\n' ? ' ' : c;
    throw ParseError(path.string(), "malformed JSON: " + what);
  }
}

double rounded(double v, double step) {
  const double inverse = std::round(1.0 / step);
  return std::round(v * inverse) / inverse;
}

json meshData(const std::string& name, const geometry::TriangleMesh& mesh) {
  static_assert(std::endian::native == std::endian::little, "base64 arrays are little-endian");
  std::vector<float> v;
  v.reserve(3 * mesh.vertices.size());
  for (const auto& p : mesh.vertices) {
    for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p[k]));
  }
  std::vector<std::uint32_t> idx;
  idx.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) idx.push_back(static_cast<std::uint32_t>(t[k]));
  }
  const auto bytes = [](const auto& vec) {
    std::string s(vec.size() * sizeof(vec[0]), '\0');
    if (!vec.empty()) std::memcpy(s.data(), vec.data(), s.size());
    return base64Encode(s);
  };
  return {{"name", name},
          {"vertex_count", mesh.vertices.size()},
          {"triangle_count", mesh.triangles.size()},
          {"vertices", bytes(v)},
          {"indices", bytes(idx)}};
}

}  // namespace report_detail

}  // namespace placecover::io
