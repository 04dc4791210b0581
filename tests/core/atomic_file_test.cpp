#include "placecover/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"

namespace placecover {
namespace {

namespace fs = std::filesystem;
using placecover::testing::TempDir;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The message of the Error that @p f throws ("" when it throws none).
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SafeFolderName, KeepsSafeNamesAndNeutralisesPaths) {
  EXPECT_EQ(safeFolderName("humanoid_conveyor"), "humanoid_conveyor");
  EXPECT_EQ(safeFolderName("v1.2-b"), "v1.2-b");
  EXPECT_EQ(safeFolderName("../../x"), "x");
  EXPECT_EQ(safeFolderName("/etc/passwd"), "etc_passwd");
  EXPECT_EQ(safeFolderName("my scenario"), "my_scenario");
  EXPECT_EQ(safeFolderName(".hidden"), "hidden");
  EXPECT_EQ(safeFolderName("-rf"), "rf");
  EXPECT_EQ(safeFolderName(".."), "scenario");
  EXPECT_EQ(safeFolderName(""), "scenario");
  EXPECT_EQ(safeFolderName("/", "fallback"), "fallback");
  EXPECT_EQ(safeFolderName("a\nb\x01"), "a_b_");
  EXPECT_EQ(safeFolderName(std::string(300, 'a')).size(), 100U);
}

TEST(WriteFileAtomic, WritesAndReplacesRegularFiles) {
  const TempDir dir;
  const fs::path file = dir.path() / "sub" / "out.json";
  writeFileAtomic(file, "one");
  EXPECT_EQ(readAll(file), "one");
  writeFileAtomic(file, "two");
  EXPECT_EQ(readAll(file), "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
}

TEST(WriteFileAtomic, RefusesToReplaceWhatIsNotARegularFile) {
  const TempDir dir;
  const fs::path folder = dir.path() / "folder";
  fs::create_directories(folder);
  EXPECT_EQ(errorOf([&] { writeFileAtomic(folder, "x"); }),
            folder.string() + ": refusing to replace a folder (not a regular file)");
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { writeFileAtomic(fifo, "x"); }),
            fifo.string() + ": refusing to replace a FIFO (not a regular file)");
  EXPECT_TRUE(fs::is_fifo(fifo));
  const fs::path target = dir.write("target.txt", "keep");
  const fs::path link = dir.path() / "link.txt";
  fs::create_symlink(target, link);
  EXPECT_EQ(errorOf([&] { writeFileAtomic(link, "x"); }),
            link.string() + ": refusing to replace a symbolic link (not a regular file)");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readAll(target), "keep");
  EXPECT_EQ(errorOf([] { checkReplaceable("/dev/null"); }),
            "/dev/null: refusing to replace a device node (not a regular file)");
  EXPECT_EQ(errorOf([] { checkReplaceable("/dev/null/solution.json"); }),
            "/dev/null: is a device node, not a folder (cannot write /dev/null/solution.json)");
  // Nothing was written next to the refused targets.
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(WriteFileAtomic, ReportsTheSystemReason) {
  // procfs refuses new files, for root too. (A failing rename is tested in tests/cli with strace.)
  const std::string msg = errorOf([] { writeFileAtomic("/proc/placecover-test.json", "x"); });
  EXPECT_EQ(msg.rfind("/proc/placecover-test.json: cannot write file: ", 0), 0U) << msg;
  EXPECT_EQ(msg.find("Success"), std::string::npos) << msg;
}

TEST(RemoveOrphanTempFiles, RemovesOnlyOrphansOfTheSamePrefix) {
  const TempDir dir;
  const fs::path file = dir.path() / "solution.json";
  // pid_max is at most 2^22: this pid runs no process.
  const fs::path dead = dir.write("solution.json.tmp.99999999", "dead");
  // A live process (this one) that started after the file was written: the pid was reused.
  const fs::path reused = tempFilePath(file, static_cast<long>(::getpid()));
  dir.write(reused.filename().string(), "old");
  fs::last_write_time(reused, fs::file_time_type::clock::now() - std::chrono::hours(24 * 365));
  // A live writer's fresh temp file, another file's temp file, and names that are no temp files.
  const fs::path live = tempFilePath(file, static_cast<long>(::getppid()));
  dir.write(live.filename().string(), "live");
  const fs::path other = dir.write("other.json.tmp.99999999", "other");
  const fs::path not_pid = dir.write("solution.json.tmp.12ab", "name");
  EXPECT_EQ(removeOrphanTempFiles(file), 2U);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(reused));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(not_pid));
  writeFileAtomic(file, "new");  // cleans up the same way before writing
  EXPECT_EQ(readAll(file), "new");
  EXPECT_TRUE(fs::exists(live));
}

}  // namespace
}  // namespace placecover
