#include "checked_file_node.h"

#include <cctype>
#include <fstream>
#include <cstdint>
#include <stdexcept>

namespace rice {

std::string yaml_text_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (line.rfind("---", 0) != 0) continue;
    const size_t rest = line.find_first_not_of(" \t\r", 3);
    if (rest != std::string::npos && line.compare(rest, 1, "#") != 0)
      return "line " + std::to_string(number) + ": content after the document marker '---' (put it on the next line)";
  }
  return "";
}

cv::Mat read_checked_matrix(const cv::FileNode& node, const std::string& name) {
  if (node.empty()) return cv::Mat();
  const auto fail = [&](const std::string& what) { return std::runtime_error("'" + name + "' " + what); };
  if (!node.isMap() || !node["rows"].isInt() || !node["cols"].isInt() || !node["dt"].isString() ||
      !node["data"].isSeq())
    throw fail("is not a matrix (!!opencv-matrix with rows, cols, dt and data)");
  const int rows = static_cast<int>(node["rows"]), cols = static_cast<int>(node["cols"]);
  const std::string dt = static_cast<std::string>(node["dt"]);
  // dt is the element type, with the channel count in front when above 1 ("d", "3f").
  int channels = 0;
  size_t i = 0;
  for (; i < dt.size() && std::isdigit(static_cast<unsigned char>(dt[i])) && channels < 1000; ++i)
    channels = channels * 10 + (dt[i] - '0');
  if (i == 0) channels = 1;
  if (rows < 0 || cols < 0 || channels < 1)
    throw fail("has a negative size or no channel (rows " + std::to_string(rows) + ", cols " + std::to_string(cols) +
               ", dt " + dt + ")");
  const uint64_t declared = static_cast<uint64_t>(rows) * static_cast<uint64_t>(cols) * static_cast<uint64_t>(channels);
  if (declared != node["data"].size())
    throw fail("declares " + std::to_string(rows) + " x " + std::to_string(cols) + " x " + std::to_string(channels) +
               " values but holds " + std::to_string(node["data"].size()));
  cv::Mat m;
  node >> m;
  return m;
}

}  // namespace rice
