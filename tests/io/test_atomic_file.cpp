// SPDX-License-Identifier: BSD-3-Clause
// Atomic output files: content after commit, nothing left behind on failure, the old file kept,
// a full disk (a file size limit and /dev/full), stale temporaries, and the output-over-input
// check.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include "io/atomic_file_detail.hpp"
#include "support/file_checks.hpp"
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

/// A fresh, empty folder for one test.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("atomic_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_plain(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

TEST(AtomicFile, CommitPutsTheWholeContentInPlace) {
  const fs::path dir = fresh_folder("commit");
  const fs::path target = dir / "out.txt";
  std::string big(3'000'000, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) {
    big[i] = static_cast<char>('a' + i % 26);
  }
  {
    io::AtomicFile file(target);
    EXPECT_EQ(file.path(), target);
    EXPECT_EQ(file.temporary_path().parent_path(), dir);
    EXPECT_THAT(file.temporary_path().filename().string(), StartsWith("out.txt.partial-"));
    file.write("head\n");
    file.write(big);
    EXPECT_EQ(file.size(), big.size() + 5);
    // Nothing under the final name before the commit.
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(fs::exists(file.temporary_path()));
    file.commit();
    EXPECT_FALSE(fs::exists(file.temporary_path()));
  }
  EXPECT_EQ(fs::file_size(target), big.size() + 5);
  EXPECT_EQ(read_all(target), "head\n" + big);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
  // Replacing an existing file, through the text convenience.
  io::write_text_file_atomically(target, "second");
  EXPECT_EQ(read_all(target), "second");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
  // An empty file is a valid output too.
  io::write_text_file_atomically(target, "");
  EXPECT_EQ(fs::file_size(target), 0U);
}

TEST(AtomicFile, WithoutCommitNothingIsLeftAndTheOldFileStays) {
  const fs::path dir = fresh_folder("no_commit");
  const fs::path target = dir / "out.txt";
  {
    io::AtomicFile file(target);
    file.write("abandoned");
  }
  EXPECT_TRUE(names_in(dir).empty());
  // An exception while writing.
  write_plain(target, "old content");
  EXPECT_THROW(
      {
        io::AtomicFile file(target);
        file.write("new content, half");
        throw Error("the writer failed");
      },
      Error);
  EXPECT_EQ(read_all(target), "old content");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
  // The path form: the writer throws after writing into the temporary file.
  EXPECT_THAT(
      [&] {
        io::write_atomically(target, [](const fs::path& tmp) {
          write_plain(tmp, "new content");
          throw Error("the HDF5 writer failed");
        });
      },
      ThrowsMessage<Error>(HasSubstr("the HDF5 writer failed")));
  EXPECT_EQ(read_all(target), "old content");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, PathFormWritesThroughTheTemporaryName) {
  const fs::path dir = fresh_folder("path_form");
  const fs::path target = dir / "map.h5";
  fs::path seen;
  io::write_atomically(target, [&](const fs::path& tmp) {
    seen = tmp;
    EXPECT_TRUE(fs::exists(tmp));
    EXPECT_FALSE(fs::exists(target));
    write_plain(tmp, "payload");
  });
  EXPECT_EQ(seen.parent_path(), dir);
  EXPECT_NE(seen, target);
  EXPECT_EQ(read_all(target), "payload");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"map.h5"});
  // A writer that leaves the file empty has not written it.
  EXPECT_THAT([&] { io::write_atomically(target, [](const fs::path&) {}); },
              ThrowsMessage<Error>(HasSubstr("map.h5: the written file is empty")));
  EXPECT_EQ(read_all(target), "payload");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"map.h5"});
}

TEST(AtomicFile, CommitChecksTheSizeOnDisk) {
  const fs::path dir = fresh_folder("size_check");
  const fs::path target = dir / "out.txt";
  write_plain(target, "old");
  io::AtomicFile file(target);
  file.write("0123456789");
  // Something cut the file short behind the writer's back (as a full network disk can).
  fs::resize_file(file.temporary_path(), 3);
  EXPECT_THAT(
      [&] { file.commit(); },
      ThrowsMessage<Error>(HasSubstr("out.txt: the written file holds 3 bytes instead of 10")));
  EXPECT_EQ(read_all(target), "old");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
  EXPECT_THAT([&] { file.commit(); }, ThrowsMessage<Error>(HasSubstr("committed twice")));
}

TEST(AtomicFile, FullDiskFailsAndKeepsTheOldFile) {
  const fs::path dir = fresh_folder("full_disk");
  const fs::path target = dir / "out.txt";
  write_plain(target, "old content");
  {
    const test::FileSizeLimit limit(4096);
    EXPECT_THAT([&] { io::write_text_file_atomically(target, std::string(100000, 'x')); },
                ThrowsMessage<Error>(HasSubstr("out.txt: cannot write the file: File too large")));
    // The path form: the writer's own failure propagates.
    EXPECT_THAT(
        [&] {
          io::write_atomically(target, [](const fs::path& tmp) {
            std::ofstream out(tmp, std::ios::binary);
            out << std::string(100000, 'x');
            out.flush();
            if (!out) {
              throw Error("the stream writer failed");
            }
          });
        },
        ThrowsMessage<Error>(HasSubstr("the stream writer failed")));
  }
  EXPECT_EQ(read_all(target), "old content");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, WriteToDevFullReportsDiskFull) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    GTEST_SKIP() << "/dev/full is not available here";
  }
  EXPECT_THAT([&] { io::detail::write_all(fd, "some bytes", "out.json"); },
              ThrowsMessage<Error>(HasSubstr(
                  "out.json: cannot write the file: No space left on device (disk full?)")));
  ::close(fd);
  // A descriptor that cannot be flushed or closed is reported too.
  EXPECT_THAT([&] { io::detail::sync_and_close(-1, "out.json"); },
              ThrowsMessage<Error>(HasSubstr("out.json: cannot flush the file to disk:")));
}

TEST(AtomicFile, UncreatableTargetsAreRefused) {
  const fs::path dir = fresh_folder("uncreatable");
  EXPECT_THAT([&] { io::AtomicFile file(dir / "missing" / "out.txt"); },
              ThrowsMessage<Error>(HasSubstr("out.txt: cannot create the file: No such file")));
  EXPECT_THAT([&] { io::check_writable(dir / "missing" / "out.txt"); },
              ThrowsMessage<Error>(HasSubstr("cannot create the file")));
  fs::create_directory(dir / "sub");
  EXPECT_THAT([&] { io::write_text_file_atomically(dir / "sub", "x"); },
              ThrowsMessage<Error>(HasSubstr("sub: is a folder; give a file name")));
  EXPECT_THAT([&] { io::check_writable(dir / "sub"); },
              ThrowsMessage<Error>(HasSubstr("is a folder")));
  io::check_writable(dir / "fine.txt");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"sub"});
  EXPECT_TRUE(names_in(dir / "sub").empty());
}

TEST(AtomicFile, TwoWritersOfOneTargetDoNotClash) {
  const fs::path dir = fresh_folder("two_writers");
  const fs::path target = dir / "out.txt";
  io::AtomicFile a(target);
  io::AtomicFile b(target);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  a.write("from a");
  b.write("from b");
  a.commit();
  EXPECT_EQ(read_all(target), "from a");
  b.commit();
  EXPECT_EQ(read_all(target), "from b");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, StaleTemporariesOfEndedProgramsAreRemoved) {
  const fs::path dir = fresh_folder("stale");
  const fs::path target = dir / "map.h5.checkpoint";
  const pid_t ended = test::ended_process_id();
  const std::string dead = test::temporary_of(target, ended).filename();
  const std::string alive = test::temporary_of(target, ::getppid()).filename();
  const std::string mine = test::temporary_of(target, ::getpid()).filename();
  const std::string other_host =
      "map.h5.checkpoint.partial-elsewhere-" + std::to_string(ended) + "-1";
  const std::string other_target = test::temporary_of(dir / "map.h5", ended).filename();
  for (const std::string& name : {dead, alive, mine, other_host, other_target}) {
    write_plain(dir / name, "partial");
  }
  io::remove_stale_temporaries(target);
  std::vector<std::string> kept{alive, mine, other_host, other_target};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(names_in(dir), kept);
  // Writing the target cleans up as well.
  write_plain(dir / dead, "partial");
  io::write_text_file_atomically(target, "checkpoint");
  kept.push_back("map.h5.checkpoint");
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(names_in(dir), kept);
  fs::remove_all(dir);
}

TEST(CheckOutputIsNotInput, RefusesTheSameFileUnderAnyName) {
  const fs::path dir = fresh_folder("over_input");
  const fs::path input = dir / "robot.urdf";
  write_plain(input, "<robot/>");
  const std::vector<fs::path> inputs{dir / "tasks.yaml", input};
  const auto refused = ThrowsMessage<Error>(
      AllOf(HasSubstr("the output would replace the input file"), HasSubstr("robot.urdf")));
  EXPECT_THAT([&] { io::check_output_is_not_input(input, inputs); }, refused);
  EXPECT_THAT([&] { io::check_output_is_not_input(dir / "." / "robot.urdf", inputs); }, refused);
  // A relative spelling of the same file.
  const fs::path relative = fs::relative(input, fs::current_path());
  ASSERT_TRUE(relative.is_relative());
  EXPECT_THAT([&] { io::check_output_is_not_input(relative, inputs); },
              ThrowsMessage<Error>(HasSubstr(relative.string() + ": the output would replace")));
  // A symbolic link to the input, and a hard link.
  fs::create_symlink(input, dir / "link.urdf");
  EXPECT_THAT([&] { io::check_output_is_not_input(dir / "link.urdf", inputs); }, refused);
  fs::create_hard_link(input, dir / "hard.urdf");
  EXPECT_THAT([&] { io::check_output_is_not_input(dir / "hard.urdf", inputs); }, refused);
  // An input given through a symbolic link to its folder.
  fs::create_directory_symlink(dir, dir / "alias");
  EXPECT_THAT([&] { io::check_output_is_not_input(input, {dir / "alias" / "robot.urdf"}); },
              ThrowsMessage<Error>(HasSubstr("alias/robot.urdf")));
  // Other files, existing or not, are fine.
  write_plain(dir / "old.h5", "x");
  EXPECT_NO_THROW(io::check_output_is_not_input(dir / "old.h5", inputs));
  EXPECT_NO_THROW(io::check_output_is_not_input(dir / "new.h5", inputs));
  EXPECT_NO_THROW(io::check_output_is_not_input(dir / "new.h5", {}));
  // A missing input spelled two ways is still the same name.
  EXPECT_THAT([&] { io::check_output_is_not_input(dir / "sub" / ".." / "tasks.yaml", inputs); },
              ThrowsMessage<Error>(HasSubstr("tasks.yaml")));
}

}  // namespace
}  // namespace reuleaux
