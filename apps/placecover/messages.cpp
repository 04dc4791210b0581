#include "messages.hpp"

#include <unistd.h>

#include <cstdio>

namespace placecover::app {

namespace {
bool g_progress_open = false;

// Length of the valid UTF-8 sequence starting at @p i (>= 2), or 0.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  if (b >= 0xc2 && b <= 0xdf) {
    n = 2;
  } else if (b >= 0xe0 && b <= 0xef) {
    n = 3;
  } else if (b >= 0xf0 && b <= 0xf4) {
    n = 4;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  }
  const auto b1 = static_cast<unsigned char>(s[i + 1]);
  if ((b == 0xe0 && b1 < 0xa0) || (b == 0xed && b1 > 0x9f) || (b == 0xf0 && b1 < 0x90) ||
      (b == 0xf4 && b1 > 0x8f)) {
    return 0;  // overlong, surrogate or beyond U+10FFFF
  }
  return n;
}
}  // namespace

void endProgress() {
  if (!g_progress_open) return;
  std::fputc('\n', stderr);
  g_progress_open = false;
}

void statusLine(const std::string& line) {
  endProgress();
  std::fprintf(stderr, "%s\n", line.c_str());
}

void progressLine(const std::string& line) {
  if (::isatty(2) == 0) {
    statusLine(line);
    return;
  }
  std::fprintf(stderr, "\r%s\033[K", line.c_str());
  std::fflush(stderr);
  g_progress_open = true;
}

void errorLine(std::string_view kind, std::string_view what) {
  endProgress();
  std::fflush(stdout);
  const std::string line = "placecover: " + std::string(kind) + ": " + printableLine(what) + "\n";
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

std::string printableLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char hex[8];
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b >= 0x20 && b < 0x7f) {
      out += text[i++];
      continue;
    }
    const std::size_t n = b >= 0x80 ? utf8Length(text, i) : 0;
    if (n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    std::snprintf(hex, sizeof(hex), "\\x%02x", b);
    out += hex;
    ++i;
  }
  return out;
}

}  // namespace placecover::app
