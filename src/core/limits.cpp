#include "placecover/core/limits.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "placecover/core/error.hpp"

namespace placecover::limits {

namespace {

std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The checks shared by checkInputFile and readInputFile, on a stat result.
void checkStat(const std::filesystem::path& path, const struct stat& st, std::uint64_t max_bytes) {
  if (!S_ISREG(st.st_mode)) {
    throw ParseError(path.string(), "not a regular file (" + fileKind(st.st_mode) + ")");
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    throw ParseError(path.string(), "file of " + formatBytes(static_cast<double>(size)) +
                                        " is above the limit of " +
                                        formatBytes(static_cast<double>(max_bytes)) +
                                        " for this kind of input (docs/limits.md)");
  }
}

[[noreturn]] void cannotOpen(const std::filesystem::path& path, std::string_view what, int err) {
  throw ParseError(path.string(),
                   "cannot open " + std::string(what) + " (" + std::strerror(err) + ")");
}

// Length of the valid UTF-8 sequence of a non-ASCII lead byte at s[i] (0: invalid; also for a
// C1 control character unless @p allow_c1).
std::size_t utf8Length(std::string_view s, std::size_t i, bool allow_c1 = false) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  unsigned min = 0;
  if (c >= 0xC2U && c <= 0xDFU) {
    n = 2;
    min = 0x80U;
  } else if (c >= 0xE0U && c <= 0xEFU) {
    n = 3;
    min = 0x800U;
  } else if (c >= 0xF0U && c <= 0xF4U) {
    n = 4;
    min = 0x10000U;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  unsigned cp = c & (0x7FU >> n);
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0U) != 0x80U) return 0;
    cp = (cp << 6U) | (b & 0x3FU);
  }
  const bool c1_control = !allow_c1 && cp >= 0x80U && cp < 0xA0U;
  if (cp < min || cp > 0x10FFFFU || (cp >= 0xD800U && cp <= 0xDFFFU) || c1_control) return 0;
  return n;
}

}  // namespace

int maxThreads() {
  const auto hw = static_cast<int>(std::min(std::thread::hardware_concurrency(), 1U << 20U));
  return std::max(kMinThreadCap, 4 * hw);
}

std::uint64_t memoryLimitBytes() {
  std::uint64_t limit = 0;
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) {
    limit = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  }
  const char* env = std::getenv("PLACECOVER_MAX_MEMORY");
  if (env != nullptr && *env != '\0') {
    std::uint64_t v = 0;
    const char* end = env + std::strlen(env);
    const auto r = std::from_chars(env, end, v);
    if (r.ec == std::errc() && r.ptr == end && v > 0) limit = limit == 0 ? v : std::min(limit, v);
  }
  return limit;
}

void checkMemory(double estimate_bytes, const std::string& file, const std::string& what) {
  const std::uint64_t limit = memoryLimitBytes();
  if (limit == 0 || !(estimate_bytes > static_cast<double>(limit))) return;
  throw ParseError(file, what + " needs an estimated " + formatBytes(estimate_bytes) +
                             " of memory, more than the " +
                             formatBytes(static_cast<double>(limit)) +
                             " this machine has (docs/limits.md)");
}

std::string formatBytes(double bytes) {
  static const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[64];
  if (u == 0) {
    std::snprintf(buf, sizeof(buf), "%.0f B", bytes);
  } else {
    std::snprintf(buf, sizeof(buf), "%.1f %s", bytes, kUnits[u]);
  }
  return buf;
}

std::size_t firstInvalidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80U) {
      ++i;
      continue;
    }
    const std::size_t n = utf8Length(text, i, true);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

void checkUtf8(std::string_view text, const std::string& file) {
  const std::size_t bad = firstInvalidUtf8(text);
  const std::size_t at = std::min(bad, text.find('\0'));
  if (at == std::string_view::npos) return;
  const auto starts = [&](std::string_view bom) { return text.substr(0, bom.size()) == bom; };
  using namespace std::string_view_literals;
  std::string why;
  if (starts("\xFF\xFE\0\0"sv) || starts("\0\0\xFE\xFF"sv)) {
    why = "a UTF-32 byte order mark";
  } else if (starts("\xFF\xFE"sv) || starts("\xFE\xFF"sv)) {
    why = "a UTF-16 byte order mark";
  } else if (text[at] == '\0') {
    why = "a NUL byte at offset " + std::to_string(at) + " (UTF-16 or binary?)";
  } else {
    char byte[8];
    std::snprintf(byte, sizeof(byte), "0x%02X",
                  static_cast<unsigned>(static_cast<unsigned char>(text[at])));
    why = "byte " + std::string(byte) + " at offset " + std::to_string(at) + " is not valid UTF-8";
  }
  throw ParseError(file, "not UTF-8 text: " + why + " (save it as UTF-8; docs/limits.md)");
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20U && c < 0x7FU) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t n = c >= 0x80U ? utf8Length(text, i) : 0;
    if (n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    char buf[8];
    std::snprintf(buf, sizeof(buf), "\\x%02X", static_cast<unsigned>(c));
    out += buf;
    ++i;
  }
  return out;
}

std::uint64_t checkInputFile(const std::filesystem::path& path, std::uint64_t max_bytes,
                             std::string_view what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) cannotOpen(path, what, errno);
  checkStat(path, st, max_bytes);
  return static_cast<std::uint64_t>(st.st_size);
}

std::string readInputFile(const std::filesystem::path& path, std::uint64_t max_bytes,
                          std::string_view what) {
  checkInputFile(path, max_bytes, what);
  // O_NONBLOCK: should the path turn into a FIFO after the check, opening it does not wait for
  // a writer (and fstat below refuses it).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) cannotOpen(path, what, errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) cannotOpen(path, what, errno);
  checkStat(path, st, max_bytes);
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw ParseError(path.string(),
                       "cannot read " + std::string(what) + " (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
    if (bytes.size() > max_bytes) {
      throw ParseError(path.string(), "file grew above the limit of " +
                                          formatBytes(static_cast<double>(max_bytes)) +
                                          " while it was read (docs/limits.md)");
    }
  }
  return bytes;
}

}  // namespace placecover::limits
