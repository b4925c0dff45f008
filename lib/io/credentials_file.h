// A broker's user name and password, read from a file so that they never
// appear on a command line, in a property dump or in a log.
//
//   # comment lines and blank lines are ignored
//   user=line-1
//   password=…          (everything after the first '=', spaces kept)
#pragma once

#include <string>

namespace rice {

struct Credentials {
  std::string user;
  std::string password;
  // True when the file is readable by group or others (mode & 077): the
  // caller should warn, as ssh does, but the credentials are still usable.
  bool readable_by_others = false;
};

// Throws std::runtime_error naming the file and, for a bad line, its number
// and what is wrong (never the password): missing file, unknown key, a key
// given twice, no user. A missing password is an empty password.
Credentials read_credentials_file(const std::string& path);

}  // namespace rice
