#include "placecover/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "placecover/core/error.hpp"

namespace placecover {

namespace {
namespace fs = std::filesystem;

// "a device node", "a FIFO", ...: what @p type is, for the refusal message.
const char* describe(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device node";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "something other than a regular file";
  }
}

std::string systemReason(int err) { return std::strerror(err); }

// Start of process @p pid (seconds since the epoch), from /proc; nullopt when unknown.
std::optional<double> processStart(long pid) {
  std::ifstream stat_file("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat_file, line)) return std::nullopt;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(line.substr(close + 1));
  std::string field;
  unsigned long long start_ticks = 0;
  for (int k = 3; k <= 22 && fields >> field; ++k) {  // field 22: starttime (clock ticks)
    if (k == 22) start_ticks = std::strtoull(field.c_str(), nullptr, 10);
  }
  if (start_ticks == 0) return std::nullopt;
  std::ifstream boot("/proc/stat");
  double btime = -1.0;
  for (std::string key; boot >> key;) {
    if (key == "btime") {
      boot >> btime;
      break;
    }
  }
  const long ticks = ::sysconf(_SC_CLK_TCK);
  if (btime < 0.0 || ticks <= 0) return std::nullopt;
  return btime + static_cast<double>(start_ticks) / static_cast<double>(ticks);
}

// True when the temp file @p file (last written at @p mtime, epoch seconds) of process @p pid is
// an orphan: the process is gone, or started after the file was written.
bool isOrphan(long pid, double mtime) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
  const std::optional<double> start = processStart(pid);
  // /proc's boot time has a resolution of 1 s: a margin keeps a live writer's fresh file.
  constexpr double kMargin = 2.0;
  return start && mtime + kMargin < *start;
}

void writeAll(int fd, std::string_view contents, const fs::path& path) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      throw Error(path.string() + ": cannot write file: " + systemReason(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}
}  // namespace

fs::path tempFilePath(const fs::path& path, long pid) {
  return path.string() + ".tmp." + std::to_string(pid);
}

void checkReplaceable(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) {
    const fs::file_status parent = fs::status(path.parent_path(), ec);
    if (fs::exists(parent) && !fs::is_directory(parent)) {
      throw Error(path.parent_path().string() + ": is " + describe(parent.type()) +
                  ", not a folder (cannot write " + path.string() + ")");
    }
  }
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw Error(path.string() + ": refusing to replace " + describe(st.type()) +
                " (not a regular file)");
  }
}

std::size_t removeOrphanTempFiles(const fs::path& path) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".tmp.";
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    const double mtime =
        static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
    if (isOrphan(std::stol(digits), mtime) && ::unlink(it->path().c_str()) == 0) ++removed;
  }
  return removed;
}

void writeFileAtomic(const fs::path& path, std::string_view contents) {
  checkReplaceable(path);
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
      throw Error(path.parent_path().string() + ": cannot create folder: " + ec.message());
    }
  }
  removeOrphanTempFiles(path);
  const fs::path tmp = tempFilePath(path, static_cast<long>(::getpid()));
  ::unlink(tmp.c_str());  // a stale file of an earlier process with this pid
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    throw Error(path.string() + ": cannot write file: " + tmp.string() + ": " + systemReason(err));
  }
  try {
    writeAll(fd, contents, path);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(path.string() + ": cannot write file: " + systemReason(err));
  }
  // Checked again right before the rename: the target may have appeared meanwhile.
  try {
    checkReplaceable(path);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;  // before unlink() can change it
    ::unlink(tmp.c_str());
    throw Error(path.string() + ": cannot replace file: " + systemReason(err));
  }
}

std::string safeFolderName(std::string_view name, std::string_view fallback) {
  constexpr std::size_t kMaxLength = 100;
  const auto allowed = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  };
  std::string out;
  for (char c : name) {
    if (allowed(c)) {
      out += c;
    } else if (out.empty() || out.back() != '_') {
      out += '_';
    }
  }
  const auto first = out.find_first_not_of("._-");
  out = first == std::string::npos ? std::string() : out.substr(first);
  if (out.size() > kMaxLength) out.resize(kMaxLength);
  return out.empty() ? std::string(fallback) : out;
}

}  // namespace placecover
