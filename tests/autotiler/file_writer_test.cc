// The one writer of generated files: it creates the folder, writes new and changed files
// (through a temporary name in the same folder, none left behind) and leaves files whose
// bytes are already there alone.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "codegen/file_writer.h"

namespace at {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ino_t inode(const std::string& path) {
  struct stat sb;
  return stat(path.c_str(), &sb) == 0 ? sb.st_ino : 0;
}

TEST(FileWriter, WritesChangedFilesOnlyAndLeavesNoTemporaries) {
  char tmpl[] = "/tmp/at_file_writer_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = std::string(tmpl) + "/out";
  std::string err;
  ASSERT_TRUE(write_files(dir, {{"a.c", "int a;\n"}, {"b.h", "int b;\n"}}, &err)) << err;
  EXPECT_EQ(read(dir + "/a.c"), "int a;\n");
  EXPECT_EQ(read(dir + "/b.h"), "int b;\n");
  const ino_t a0 = inode(dir + "/a.c"), b0 = inode(dir + "/b.h");
  // Same bytes: the file stays (same inode); new bytes: a renamed temporary replaces it.
  ASSERT_TRUE(write_files(dir, {{"a.c", "int a;\n"}, {"b.h", "int b2;\n"}}, &err)) << err;
  EXPECT_EQ(inode(dir + "/a.c"), a0);
  EXPECT_NE(inode(dir + "/b.h"), b0);
  EXPECT_EQ(read(dir + "/b.h"), "int b2;\n");
  EXPECT_NE(access((dir + "/a.c.tmp").c_str(), F_OK), 0);
  EXPECT_NE(access((dir + "/b.h.tmp").c_str(), F_OK), 0);
  EXPECT_FALSE(write_files(dir + "/missing/deeper", {{"x", "y"}}, &err));
  EXPECT_NE(err.find("cannot create"), std::string::npos) << err;
  ASSERT_EQ(std::system(("rm -rf " + std::string(tmpl)).c_str()), 0);
}

}  // namespace
}  // namespace at
