// The suite's own I/O failures are never planner verdicts: a full disk stops the suite with a
// clear message and exit 1 (not a crash), nothing is recorded for the run it hit, and a
// resumed run redoes every row whose files are incomplete.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <set>

#include "suite_test_support.hpp"

namespace suite_test {
namespace {

// A small tmpfs, mounted for the test (needs root; the test is skipped without it).
struct SmallDisk {
  explicit SmallDisk(const fs::path& where) : path(where) {
    fs::create_directories(path);
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, "size=1m") == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount2(path.c_str(), MNT_DETACH);
  }
  // Fills the disk, then frees `pages` pages of 4 KiB.
  void fill_leaving(int pages) {
    const fs::path filler = path / "filler";
    int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    std::string block(4096, 'x');
    while (::write(fd, block.data(), block.size()) == static_cast<ssize_t>(block.size())) {
    }
    off_t size = ::lseek(fd, 0, SEEK_END);
    ASSERT_EQ(::ftruncate(fd, std::max<off_t>(0, size - size % 4096 - 4096 * pages)), 0);
    ::close(fd);
  }
  fs::path path;
  bool mounted = false;
};

TEST(SuiteIoFailure, FullDiskStopsTheSuiteAndRecordsNoVerdict) {
  TempDir dir("full-disk");
  SmallDisk disk(dir.path / "disk");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  auto suite = write_suite(dir.path, "config default\n");
  const fs::path out = disk.path / "out";
  auto first = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string(),
                                    "--problems-per-domain", "1"});
  ASSERT_EQ(first.exit_code, 0) << first.err;

  // One page left: the run's command file takes it, the planner's plan has no room.
  disk.fill_leaving(1);
  auto full = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("the suite could not write its own files"), std::string::npos)
      << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  auto records = read_jsonl(out / "results.jsonl");
  ASSERT_EQ(records.size(), 1u);  // p01 from before; nothing about p02
  EXPECT_EQ(records[0].at("problem"), "p01.pddl");

  fs::remove(disk.path / "filler");
  auto resumed = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("2 runs done (2 solved), 1 already in"), std::string::npos)
      << resumed.err;
  records = read_jsonl(out / "results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  for (const auto& r : records) EXPECT_EQ(r.at("status"), "solved") << r.dump();
}

TEST(SuiteIoFailure, RowsWhoseFilesAreIncompleteAreRedone) {
  TempDir dir("incomplete");
  auto suite = write_suite(dir.path, "config good = command " + fake("good") + "\n");
  const fs::path out = dir.path / "out";
  ASSERT_EQ(run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()}).exit_code, 0);
  // p02's receipt is gone, p03's torn: their rows do not stand.
  fs::remove(out / "runs" / "line" / "good" / "p02" / "run.json");
  write_file(out / "runs" / "line" / "good" / "p03" / "run.json", "{\"domain\":");
  auto again = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("2 recorded runs had incomplete files and were redone"),
            std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("2 runs done (2 solved), 1 already in"), std::string::npos)
      << again.err;
  auto records = read_jsonl(out / "results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  std::set<std::string> problems;
  for (const auto& r : records) problems.insert(r.at("problem").get<std::string>());
  EXPECT_EQ(problems.size(), 3u);
  EXPECT_EQ(read_lines(out / "results.csv").size(), 4u);
  EXPECT_TRUE(fs::exists(out / "runs" / "line" / "good" / "p02" / "run.json"));
}

TEST(SuiteIoFailure, ADeviceInPlaceOfTheResultsIsRefused) {
  TempDir dir("device");
  auto suite = write_suite(dir.path, "config good = command " + fake("good") + "\n");
  const fs::path out = dir.path / "out";
  fs::create_directories(out);
  fs::create_symlink("/dev/zero", out / "results.jsonl");
  auto result = run_suite(dir.path, {"--suite", suite.string(), "--out", out.string()});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("results.jsonl: not a regular file"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace suite_test
