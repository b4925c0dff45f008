#include "kernel_photos.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "iso_contour.h"
#include "kernel_outline.h"
#include "stats/median.h"

namespace rice::sim {

namespace fs = std::filesystem;

namespace {

std::vector<uint8_t> grey_where(const cv::Mat& grey, const cv::Mat& mask, bool inside) {
  std::vector<uint8_t> values;
  for (int y = 0; y < grey.rows; ++y) {
    const uint8_t* g = grey.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      if ((m[x] != 0) == inside) values.push_back(g[x]);
    }
  }
  return values;
}

// Image files of a folder in name order (cv::haveImageReader reads the
// signature, so a README is left out whatever its name).
std::vector<fs::path> photos_in(const fs::path& folder) {
  std::vector<fs::path> photos;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) throw KernelPhotoError("cannot read the kernel photo folder '" + folder.string() + "': " + ec.message());
  for (const fs::directory_entry& entry : it) {
    if (!entry.is_regular_file(ec)) continue;
    bool image = false;
    try {
      image = cv::haveImageReader(entry.path().string());
    } catch (const cv::Exception&) {
      image = false;
    }
    if (image) photos.push_back(entry.path());
  }
  std::sort(photos.begin(), photos.end());
  return photos;
}

void validate(const KernelPhotoParams& p) {
  if (!(p.min_kernel_area_px >= 1.0))
    throw std::invalid_argument("KernelPhotoParams.min_kernel_area_px must be >= 1");
  if (!(p.second_object_share > 0.0 && p.second_object_share <= 1.0))
    throw std::invalid_argument("KernelPhotoParams.second_object_share must be in (0, 1]");
  if (!(p.min_contrast >= 1.0 && p.min_contrast <= 255.0))
    throw std::invalid_argument("KernelPhotoParams.min_contrast must be in [1, 255]");
  if (p.patch_margin_px < 1 || p.patch_margin_px > 100)
    throw std::invalid_argument("KernelPhotoParams.patch_margin_px must be in [1, 100]");
  if (!(p.outline_blur_sigma_px >= 0.3 && p.outline_blur_sigma_px <= 5.0))
    throw std::invalid_argument("KernelPhotoParams.outline_blur_sigma_px must be in [0.3, 5]");
}

}  // namespace

OutlineMeasure measure_outline(const std::vector<cv::Point2d>& outline) {
  OutlineMeasure m;
  if (outline.size() < 3) return m;
  const FeretMeasure feret = feret_measure(outline);
  m.length_px = feret.length;
  m.width_px = feret.width;
  m.angle_rad = feret.angle_rad;
  m.end0 = feret.end0;
  m.end1 = feret.end1;
  m.area_px = polygon_area(outline);
  m.centroid_px = polygon_centroid(outline);
  return m;
}

int blur_pad_px(double blur_sigma_px) { return static_cast<int>(std::ceil(4.0 * blur_sigma_px)) + 1; }

cv::Mat blurred_mask(const cv::Mat& mask, double blur_sigma_px) {
  // Padded so that the blur sees background beyond the mask's border.
  const int pad = blur_pad_px(blur_sigma_px);
  cv::Mat share = cv::Mat::zeros(mask.rows + 2 * pad, mask.cols + 2 * pad, CV_32F);
  cv::Mat inner = share(cv::Rect(pad, pad, mask.cols, mask.rows));
  inner.setTo(1.0f, mask != 0);
  cv::Mat blurred;
  cv::GaussianBlur(share, blurred, cv::Size(0, 0), blur_sigma_px, blur_sigma_px, cv::BORDER_CONSTANT);
  return blurred;
}

std::vector<cv::Point2d> mask_outline(const cv::Mat& mask, double blur_sigma_px) {
  const int pad = blur_pad_px(blur_sigma_px);
  std::vector<cv::Point2d> outline = largest_iso_contour(blurred_mask(mask, blur_sigma_px), 0.5);
  for (cv::Point2d& p : outline) p -= cv::Point2d(pad, pad);
  return outline;
}

OutlineMeasure measure_mask(const cv::Mat& mask, const KernelPhotoParams& params) {
  return measure_outline(mask_outline(mask, params.outline_blur_sigma_px));
}

std::optional<PhotoKernel> extract_kernel(const cv::Mat& photo, const KernelPhotoParams& params,
                                          std::string& skip_reason) {
  validate(params);
  cv::Mat grey;
  if (photo.channels() == 3) {
    cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
  } else if (photo.channels() == 4) {
    cv::cvtColor(photo, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = photo;
  }
  if (grey.depth() != CV_8U) {
    cv::Mat eight;
    grey.convertTo(eight, CV_8U, grey.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    grey = eight;
  }
  double darkest = 0.0, brightest = 0.0;
  cv::minMaxLoc(grey, &darkest, &brightest);
  if (brightest - darkest < params.min_contrast) {
    skip_reason = "no kernel";
    return std::nullopt;
  }
  cv::Mat binary;
  cv::threshold(grey, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<std::pair<double, size_t>> by_area;
  for (size_t i = 0; i < contours.size(); ++i) by_area.emplace_back(cv::contourArea(contours[i]), i);
  std::sort(by_area.rbegin(), by_area.rend());
  if (by_area.empty() || by_area[0].first < params.min_kernel_area_px) {
    skip_reason = "no kernel";
    return std::nullopt;
  }
  if (by_area.size() > 1 && by_area[1].first >= params.second_object_share * by_area[0].first) {
    skip_reason = "more than one large object";
    return std::nullopt;
  }
  const std::vector<cv::Point>& outer = contours[by_area[0].second];
  const cv::Rect box = cv::boundingRect(outer);
  if (box.x == 0 || box.y == 0 || box.x + box.width == grey.cols || box.y + box.height == grey.rows) {
    skip_reason = "kernel touches the photo border";
    return std::nullopt;
  }
  cv::Mat full_mask = cv::Mat::zeros(grey.size(), CV_8UC1);
  cv::drawContours(full_mask, contours, static_cast<int>(by_area[0].second), cv::Scalar(255), cv::FILLED);

  const int m = params.patch_margin_px;
  const cv::Rect patch = cv::Rect(box.x - m, box.y - m, box.width + 2 * m, box.height + 2 * m) &
                         cv::Rect(0, 0, grey.cols, grey.rows);
  PhotoKernel kernel;
  kernel.mask = full_mask(patch).clone();
  kernel.grey = grey(patch).clone();
  kernel.truth = measure_mask(kernel.mask, params);
  kernel.kernel_grey = median_of(grey_where(grey, full_mask, true));
  cv::Mat near_kernel;
  cv::dilate(full_mask, near_kernel, cv::Mat(), cv::Point(-1, -1), 3);
  kernel.background_grey = median_of(grey_where(grey, near_kernel, false));
  // Definition B, for the truth's uncertainty: the grey iso-contour at half
  // the contrast between the background and the kernel.
  cv::Mat grey_inside = kernel.grey.clone();
  cv::Mat far_from_kernel;
  cv::dilate(kernel.mask, far_from_kernel, cv::Mat(), cv::Point(-1, -1), 2);
  grey_inside.setTo(cv::Scalar(kernel.background_grey), far_from_kernel == 0);  // no neighbouring dust
  const double half_contrast = 0.5 * (kernel.background_grey + kernel.kernel_grey);
  kernel.half_contrast_length_px = measure_outline(largest_iso_contour(grey_inside, half_contrast)).length_px;
  return kernel;
}

KernelPhotoSet load_kernel_photos(const std::string& folder, const KernelPhotoParams& params) {
  validate(params);
  const fs::path root(folder);
  std::error_code ec;
  if (!fs::exists(root, ec)) throw KernelPhotoError("kernel photo folder '" + folder + "' does not exist");
  if (!fs::is_directory(root, ec)) throw KernelPhotoError("kernel photo folder '" + folder + "' is not a folder");
  KernelPhotoSet set;
  set.folder = folder;
  std::vector<std::pair<std::string, std::vector<fs::path>>> varieties;
  std::vector<fs::path> sub_folders;
  fs::directory_iterator it(root, ec);
  if (ec) throw KernelPhotoError("cannot read the kernel photo folder '" + folder + "': " + ec.message());
  for (const fs::directory_entry& entry : it) {
    if (entry.is_directory(ec)) sub_folders.push_back(entry.path());
  }
  std::sort(sub_folders.begin(), sub_folders.end());
  for (const fs::path& sub : sub_folders) {
    std::vector<fs::path> photos = photos_in(sub);
    if (!photos.empty()) varieties.emplace_back(sub.filename().string(), std::move(photos));
  }
  if (varieties.empty()) {
    std::vector<fs::path> photos = photos_in(root);
    const std::string name = fs::absolute(root).lexically_normal().filename().string();
    const fs::path trimmed = fs::absolute(root).lexically_normal();
    const std::string variety = name.empty() ? trimmed.parent_path().filename().string() : name;
    if (!photos.empty()) varieties.emplace_back(variety, std::move(photos));
  }
  if (varieties.empty())
    throw KernelPhotoError("kernel photo folder '" + folder + "' holds no image (nor sub-folders of images)");
  for (const auto& [name, photos] : varieties) {
    const int index = static_cast<int>(set.varieties.size());
    set.varieties.push_back(name);
    for (const fs::path& path : photos) {
      cv::Mat photo;
      try {
        photo = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
      } catch (const cv::Exception& e) {
        throw KernelPhotoError("cannot decode kernel photo '" + path.string() + "': " + e.what());
      }
      if (photo.empty()) throw KernelPhotoError("cannot decode kernel photo '" + path.string() + "'");
      std::string reason;
      std::optional<PhotoKernel> kernel = extract_kernel(photo, params, reason);
      if (!kernel) {
        set.skipped.push_back({path.string(), reason});
        continue;
      }
      kernel->file = path.string();
      kernel->variety = index;
      set.kernels.push_back(std::move(*kernel));
    }
  }
  return set;
}

}  // namespace rice::sim
