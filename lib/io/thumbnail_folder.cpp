#include "thumbnail_folder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../length/principal_axis.h"

namespace rice {

namespace fs = std::filesystem;

cv::Mat thumbnail_mask(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("thumbnail_mask: the contour is empty");
  cv::Point origin;
  return fill_contour_region(contour, kThumbnailPadding, &origin);  // 255 inside, 0 outside
}

std::string write_thumbnail(const std::string& dir, const std::string& label, uint64_t frame, uint32_t id,
                            const cv::Mat& mask) {
  if (label.empty() || label.find('/') != std::string::npos || label == "." || label == "..") {
    throw std::invalid_argument("write_thumbnail: '" + label + "' is not a folder name for a label");
  }
  if (mask.empty() || mask.type() != CV_8UC1) {
    throw std::invalid_argument("write_thumbnail: the mask must be a non-empty CV_8UC1 image");
  }
  const fs::path folder = fs::path(dir) / label;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot create thumbnail folder '" + folder.string() +
                             "': " + (ec ? ec.message() : std::string("not a folder")));
  }
  char name[64];
  std::snprintf(name, sizeof name, "f%06llu_o%04u.png", static_cast<unsigned long long>(frame), id);
  const fs::path path = folder / name;
  bool written = false;
  try {
    written = cv::imwrite(path.string(), mask);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw std::runtime_error("cannot write thumbnail '" + path.string() + "'");
  return path.string();
}

std::vector<LabelledThumbnail> read_thumbnail_folder(const std::string& dir, std::vector<std::string>* skipped) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("'" + dir + "' is not a readable folder");
  static const std::regex pattern(R"(f(\d+)_o(\d+)\.png)");
  std::vector<LabelledThumbnail> thumbnails;
  fs::directory_iterator labels(dir, ec);
  if (ec) throw std::runtime_error("cannot read folder '" + dir + "': " + ec.message());
  for (const fs::directory_entry& label_dir : labels) {
    if (!label_dir.is_directory()) {
      if (skipped) skipped->push_back(label_dir.path().string());
      continue;
    }
    fs::directory_iterator files(label_dir.path(), ec);
    if (ec) throw std::runtime_error("cannot read folder '" + label_dir.path().string() + "': " + ec.message());
    for (const fs::directory_entry& file : files) {
      std::smatch match;
      const std::string name = file.path().filename().string();
      if (!file.is_regular_file() || !std::regex_match(name, match, pattern)) {
        if (skipped) skipped->push_back(file.path().string());
        continue;
      }
      LabelledThumbnail t;
      t.label = label_dir.path().filename().string();
      try {
        t.frame = std::stoull(match[1].str());
        t.id = static_cast<uint32_t>(std::stoul(match[2].str()));
      } catch (const std::exception&) {
        if (skipped) skipped->push_back(file.path().string());
        continue;
      }
      t.path = file.path().string();
      t.mask = cv::imread(t.path, cv::IMREAD_GRAYSCALE);
      if (t.mask.empty()) throw std::runtime_error("cannot read thumbnail image '" + t.path + "'");
      thumbnails.push_back(std::move(t));
    }
  }
  std::sort(thumbnails.begin(), thumbnails.end(), [](const LabelledThumbnail& a, const LabelledThumbnail& b) {
    return std::tie(a.label, a.frame, a.id) < std::tie(b.label, b.frame, b.id);
  });
  if (skipped) std::sort(skipped->begin(), skipped->end());
  return thumbnails;
}

Contour thumbnail_contour(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) {
    throw std::invalid_argument("thumbnail_contour: the mask must be a non-empty CV_8UC1 image");
  }
  cv::Mat binary = mask > 127;
  std::vector<Contour> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  size_t best = 0;
  double best_area = -1.0;
  for (size_t i = 0; i < contours.size(); ++i) {
    const double area = cv::contourArea(contours[i]) + static_cast<double>(contours[i].size());
    if (area > best_area) {
      best_area = area;
      best = i;
    }
  }
  return contours[best];
}

}  // namespace rice
