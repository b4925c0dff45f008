// A throw-away certificate authority for TLS tests, made with the openssl
// command line: a CA, and a server certificate for 127.0.0.1 signed by it.
#pragma once

#include <string>

namespace rice_test {

struct TestCa {
  std::string ca_file;    // the CA's certificate (PEM): what clients trust
  std::string cert_file;  // the server's certificate, CN and IP SAN 127.0.0.1
  std::string key_file;   // the server's private key
};

// Makes the files in folder (which must exist); throws std::runtime_error
// when openssl fails. Elliptic-curve keys, valid for two days.
TestCa make_test_ca(const std::string& folder, const std::string& name = "rice test CA");

}  // namespace rice_test
