// Files and descriptors: the atomic write leaves the whole new content or the old one, never a part; the
// write loop sends every byte through a pipe; a failed write names the system's reason and, for a full
// disk, what to do; file and text hashes agree and name an empty path "".
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/atomic_file.h"
#include "common/fd_write.h"
#include "common/io_failure.h"
#include "common/provenance.h"

namespace vsgrasp {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vsgrasp_common_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesTheWholeFileAndLeavesNoTemporary) {
  const fs::path p = scratch("a.txt");
  write_file_atomically(p, "first");
  write_file_atomically(p, "second, longer");
  EXPECT_EQ(read(p), "second, longer");
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
}

TEST(AtomicFile, AFolderInTheWayThrowsNamingTheFileAndKeepsNothing) {
  const fs::path dir = scratch("in_the_way");
  fs::create_directories(dir);
  try {
    write_file_atomically(dir, "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_FALSE(fs::exists(dir.string() + ".tmp"));
}

TEST(FdWrite, WritesEveryByteThroughAPipe) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string bytes(10000, 'z');
  write_all(fds[1], bytes, "test pipe");
  ::close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  EXPECT_EQ(got, bytes);
}

TEST(FdWrite, AClosedDescriptorThrowsWithWhatItWrote) {
  try {
    write_all(-1, "x", "the log");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the log: ", 0), 0u) << e.what();
  }
}

// A full disk (/dev/full: every write fails with ENOSPC) is named as such, with what to do
TEST(IoFailure, AFullDiskSaysSoAndWhatToDo) {
  std::ofstream full("/dev/full");
  errno = 0;
  full << std::string(1 << 16, 'x') << std::flush;
  ASSERT_FALSE(full.good());
  const std::string text = io_failure("cannot write /dev/full", errno);
  EXPECT_EQ(text, "cannot write /dev/full: No space left on device (the disk is full: free space on it)");
  EXPECT_NE(io_failure("cannot create x", EROFS).find("read-only: remount it writable"), std::string::npos);
  EXPECT_NE(io_failure("cannot create x", EACCES).find("no permission"), std::string::npos);
  EXPECT_NE(io_failure("cannot write x", 0).find("no reason given"), std::string::npos);
}

TEST(Provenance, FileHashIsTheTextHashOfItsBytes) {
  const fs::path p = scratch("h.txt");
  write_file_atomically(p, "some bytes\n");
  EXPECT_EQ(file_hash(p), text_hash("some bytes\n"));
  EXPECT_EQ(text_hash("").size(), 16u);
  EXPECT_NE(text_hash("a"), text_hash("b"));
  EXPECT_EQ(file_hash(""), "");
}

TEST(Provenance, CommandLineJoinsTheArguments) {
  const char* argv[] = {"vsgrasp", "run", "--seed", "3"};
  EXPECT_EQ(command_line(4, argv), "vsgrasp run --seed 3");
}

}  // namespace
}  // namespace vsgrasp
