// The output writers: groups of files that appear together or not at all, the system's reason
// when a write fails, the destination checks made before a run, and stopping the writes when a
// program is interrupted.
#include "auvsim/io/outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "auvsim/core/error.hpp"
#include "file_edit_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for one test.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("auvsim_outputs_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The names in `dir`, sorted, joined by spaces.
std::string listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
  return out;
}

TEST(OutputsTest, GroupIsWrittenWhole) {
  const fs::path dir = fresh_folder("whole") / "new" / "folder";
  write_files_together({{(dir / "a.csv").string(), "a\n"}, {(dir / "b.json").string(), "{}\n"}});
  EXPECT_EQ(listing(dir), "a.csv b.json");
  EXPECT_EQ(test::read_text(dir / "a.csv"), "a\n");
  EXPECT_EQ(test::read_text(dir / "b.json"), "{}\n");
}

TEST(OutputsTest, FullDiskForTheSecondFileLeavesNeitherAndKeepsTheOldPair) {
  const fs::path dir = fresh_folder("full");
  write_files_together({{(dir / "trace.csv").string(), "old trace\n"},
                        {(dir / "summary.json").string(), "old summary\n"}});
  // The second temporary file lands on a device that is always full.
  fs::create_symlink("/dev/full", dir / "summary.json.partial");
  try {
    write_files_together({{(dir / "trace.csv").string(), "new trace\n"},
                          {(dir / "summary.json").string(), "new summary\n"}});
    FAIL() << "expected an OutputError";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.path(), (dir / "summary.json").string());
    EXPECT_EQ(error.reason(), std::errc::no_space_on_device);
    EXPECT_NE(message.find("cannot write " + (dir / "summary.json").string() +
                           ": No space left on device"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("none of"), std::string::npos) << message;
  }
  EXPECT_EQ(listing(dir), "summary.json trace.csv");  // no .partial, nothing new
  EXPECT_EQ(test::read_text(dir / "trace.csv"), "old trace\n");
  EXPECT_EQ(test::read_text(dir / "summary.json"), "old summary\n");
}

TEST(OutputsTest, FolderThatCannotBeMadeNamesTheReason) {
  const fs::path dir = fresh_folder("blocked");
  write_file_atomically((dir / "file").string(), "x");
  try {
    write_files_together(
        {{(dir / "a.csv").string(), "a\n"}, {(dir / "file" / "b.json").string(), "{}\n"}});
    FAIL() << "expected an OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find("Not a directory"), std::string::npos) << error.what();
  }
  EXPECT_EQ(listing(dir), "file");  // a.csv, written first, was taken back
}

TEST(OutputsTest, FolderInTheWayIsRefusedBeforeAnythingIsWritten) {
  const fs::path dir = fresh_folder("folder_in_the_way");
  fs::create_directory(dir / "b.json");
  EXPECT_THROW(write_files_together(
                   {{(dir / "a.csv").string(), "a\n"}, {(dir / "b.json").string(), "{}\n"}}),
               OutputError);
  EXPECT_EQ(listing(dir), "b.json");
}

TEST(OutputsTest, RunOutputsRefuseAnEmptyFolderName) {
  EXPECT_THROW(write_run_outputs("", Scenario{}, SimulationResult{}), std::invalid_argument);
}

TEST(OutputsTest, DestinationProblemsAreFoundBeforeWriting) {
  const fs::path dir = fresh_folder("problems");
  write_file_atomically((dir / "file").string(), "x");
  fs::create_directory(dir / "out");
  fs::create_directory(dir / "out" / "trace.csv");
  EXPECT_NE(output_folder_problem("").find("empty"), std::string::npos);
  EXPECT_NE(output_folder_problem((dir / "file").string()).find("is not a folder"),
            std::string::npos);
  EXPECT_NE(output_folder_problem((dir / "file" / "sub").string()).find("is a file"),
            std::string::npos);
  EXPECT_NE(output_folder_problem((dir / "out").string(), {"trace.csv"}).find("is a folder"),
            std::string::npos);
  EXPECT_EQ(output_folder_problem((dir / "out").string(), {"summary.json"}), "");
  EXPECT_EQ(output_folder_problem((dir / "not" / "yet").string()), "");
  EXPECT_EQ(output_folder_problem("relative/not/yet"), "");
  EXPECT_NE(output_file_problem((dir / "out").string()).find("is a folder"), std::string::npos);
  EXPECT_EQ(output_file_problem((dir / "report.md").string()), "");
  EXPECT_EQ(listing(dir), "file out");  // nothing was created
  EXPECT_EQ(listing(dir / "out"), "trace.csv");
  if (geteuid() != 0) {  // root may write anywhere
    fs::permissions(dir / "out", fs::perms::owner_write, fs::perm_options::remove);
    EXPECT_NE(output_folder_problem((dir / "out").string()).find("Permission denied"),
              std::string::npos);
    fs::permissions(dir / "out", fs::perms::owner_write, fs::perm_options::add);
  }
}

TEST(OutputsDeathTest, StoppedWritesLeaveNoTemporaryFileAndRefuseMore) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path dir = fresh_folder("stopped");
  // In a child process: stopping is for good.
  EXPECT_EXIT(
      {
        CsvTraceSink sink((dir / "streamed.csv").string());
        if (!fs::exists(dir / "streamed.csv.partial")) std::_Exit(10);
        stop_output_writes();
        if (fs::exists(dir / "streamed.csv.partial")) std::_Exit(11);
        try {
          write_file_atomically((dir / "late.csv").string(), "late\n");
          std::_Exit(12);
        } catch (const OutputError&) {
        }
        try {
          sink.on_finish();
          std::_Exit(13);
        } catch (const OutputError&) {
        }
        std::_Exit(fs::is_empty(dir) ? 0 : 14);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace auvsim
