#include "io/credentials_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace rice;
namespace fs = std::filesystem;

namespace {
struct TempFile {
  fs::path path;
  explicit TempFile(const std::string& text, mode_t mode = 0600) {
    char tmpl[] = "/tmp/rice-credentials-XXXXXX";
    const int fd = mkstemp(tmpl);
    close(fd);
    path = tmpl;
    std::ofstream(path) << text;
    chmod(path.c_str(), mode);
  }
  ~TempFile() { fs::remove(path); }
};

std::string rejection(const std::string& path) {
  try {
    read_credentials_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CredentialsFile, ReadsUserAndPasswordKeepingSpacesInThePassword) {
  TempFile file("# line 1's account\n\nuser=line-1\npassword= pa=ss word \n");
  const Credentials c = read_credentials_file(file.path);
  EXPECT_EQ(c.user, "line-1");
  EXPECT_EQ(c.password, " pa=ss word ");
  EXPECT_FALSE(c.readable_by_others);
}

TEST(CredentialsFile, SaysWhenOthersCanReadIt) {
  TempFile file("user=u\npassword=p\n", 0644);
  EXPECT_TRUE(read_credentials_file(file.path).readable_by_others);
}

TEST(CredentialsFile, BadFilesNameTheFileAndLineButNeverThePassword) {
  EXPECT_NE(rejection("/nonexistent/creds").find("/nonexistent/creds: cannot be opened"), std::string::npos);
  TempFile unknown("user=u\ntoken=abc\n");
  const std::string u = rejection(unknown.path);
  EXPECT_NE(u.find(unknown.path.string() + ", line 2"), std::string::npos);
  EXPECT_NE(u.find("unknown key \"token\""), std::string::npos);
  TempFile twice("user=u\npassword=secret1\npassword=secret2\n");
  const std::string t = rejection(twice.path);
  EXPECT_NE(t.find("line 3: password is given twice"), std::string::npos);
  EXPECT_EQ(t.find("secret"), std::string::npos);
  TempFile no_user("password=p\n");
  EXPECT_NE(rejection(no_user.path).find("no user="), std::string::npos);
  TempFile no_equals("user u\n");
  EXPECT_NE(rejection(no_equals.path).find("line 1: expected user="), std::string::npos);
}
