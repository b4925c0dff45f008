#include "test_ca.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace rice_test {
namespace {

void openssl(const std::string& arguments, const std::string& folder) {
  const std::string command =
      "cd '" + folder + "' && openssl " + arguments + " >>openssl.log 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("openssl " + arguments + " failed (see " + folder + "/openssl.log)");
  }
}

}  // namespace

TestCa make_test_ca(const std::string& folder, const std::string& name) {
  const std::string ec = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
  openssl("req -x509 " + ec + " -keyout ca.key -out ca.crt -days 2 -subj '/CN=" + name + "'", folder);
  openssl("req " + ec + " -keyout server.key -out server.csr -subj '/CN=127.0.0.1'", folder);
  {
    std::ofstream extensions(folder + "/server.ext");
    extensions << "subjectAltName=IP:127.0.0.1\n";
  }
  openssl("x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -out server.crt "
          "-days 2 -extfile server.ext",
          folder);
  return {folder + "/ca.crt", folder + "/server.crt", folder + "/server.key"};
}

}  // namespace rice_test
