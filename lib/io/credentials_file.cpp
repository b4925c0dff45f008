#include "io/credentials_file.h"

#include <sys/stat.h>

#include <fstream>
#include <stdexcept>

namespace rice {

Credentials read_credentials_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("credentials file " + path + ": cannot be opened");
  Credentials credentials;
  bool have_user = false;
  bool have_password = false;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto equals = line.find('=');
    const std::string where = "credentials file " + path + ", line " + std::to_string(number) + ": ";
    if (equals == std::string::npos) throw std::runtime_error(where + "expected user=… or password=…");
    std::string key = line.substr(first, equals - first);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = line.substr(equals + 1);
    if (key == "user") {
      if (have_user) throw std::runtime_error(where + "user is given twice");
      credentials.user = value;
      have_user = true;
    } else if (key == "password") {
      if (have_password) throw std::runtime_error(where + "password is given twice");
      credentials.password = value;
      have_password = true;
    } else {
      throw std::runtime_error(where + "unknown key \"" + key + "\" (expected user or password)");
    }
  }
  if (in.bad()) throw std::runtime_error("credentials file " + path + ": read error");
  if (!have_user || credentials.user.empty()) {
    throw std::runtime_error("credentials file " + path + ": no user=… line");
  }
  struct stat status {};
  if (stat(path.c_str(), &status) == 0) credentials.readable_by_others = (status.st_mode & 077) != 0;
  return credentials;
}

}  // namespace rice
