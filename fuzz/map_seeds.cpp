// fuzz_map_seeds MAP.pcrm OUT_DIR: writes the three fuzz_map inputs of a map file (map_format.hpp)
// to OUT_DIR/NAME.raw, NAME.checksummed and NAME.structured (scripts/fuzz.sh seeds the map corpus
// with them). Not a fuzzer; exits 1 on an unreadable or malformed map.
#include <zstd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "map_format.hpp"

namespace {

bool write(const std::filesystem::path& path, char selector, const std::string& body) {
  std::ofstream out(path, std::ios::binary);
  out.put(selector);
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  return static_cast<bool>(out);
}

// The header length: the position e where the u64 before it (the "compressed size" field) equals
// the bytes between e and the checksum.
std::size_t headerLength(const std::string& file) {
  for (std::size_t e = 16; e + 8 <= file.size(); ++e) {
    std::uint64_t packed = 0;
    std::memcpy(&packed, file.data() + e - 8, 8);
    if (packed == file.size() - 8 - e) return e;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_map_seeds MAP.pcrm OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path in = argv[1];
  const std::filesystem::path dir = argv[2];
  std::ifstream f(in, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::size_t header = headerLength(file);
  if (file.size() < 24 || header == 0) {
    std::fprintf(stderr, "fuzz_map_seeds: %s: not a map file\n", argv[1]);
    return 1;
  }
  const unsigned long long size =
      ZSTD_getFrameContentSize(file.data() + header, file.size() - 8 - header);
  if (size > (1ULL << 31U)) {  // also ZSTD_CONTENTSIZE_UNKNOWN and _ERROR
    std::fprintf(stderr, "fuzz_map_seeds: %s: payload size unknown or too large\n", argv[1]);
    return 1;
  }
  std::string raw(size, '\0');
  const std::size_t n =
      ZSTD_decompress(raw.data(), raw.size(), file.data() + header, file.size() - 8 - header);
  if (ZSTD_isError(n) != 0U || n != raw.size()) {
    std::fprintf(stderr, "fuzz_map_seeds: %s: corrupt payload\n", argv[1]);
    return 1;
  }
  std::string structured(4, '\0');
  const auto h32 = static_cast<std::uint32_t>(header);
  std::memcpy(structured.data(), &h32, 4);
  structured += file.substr(0, header);
  structured += raw;
  std::filesystem::create_directories(dir);
  const std::string stem = in.stem().string();
  const bool ok = write(dir / (stem + ".raw"), 0, file) &&
                  write(dir / (stem + ".checksummed"), 1, file.substr(0, file.size() - 8)) &&
                  write(dir / (stem + ".structured"), 2, structured);
  return ok ? 0 : 1;
}
