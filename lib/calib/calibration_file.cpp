#include "calibration_file.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/core/persistence.hpp>

#include "../io/checked_file_node.h"
#include "brown_model.h"
#include "lattice_scale_model.h"
#include "prm_model.h"

namespace rice {

namespace {

constexpr const char* kFormat = "rice-calibration";
constexpr int kMaxLatticeIndex = 100000;  // dots of a target: a few hundred along each side

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw CalibrationFileError("calibration file '" + path + "': " + what);
}

void write_merit(cv::FileStorage& fs, const char* name, const DirectionMerit& m) {
  fs << name << "{"
     << "pairs" << m.pairs << "true_mm" << m.true_mm << "mean_mm" << m.mean_mm << "eps_sigma_um" << m.eps_sigma_um
     << "eps_mu_um" << m.eps_mu_um << "}";
}

void read_merit(const cv::FileNode& n, const std::string& path, const char* name, DirectionMerit& m) {
  if (!n.isMap()) fail(path, std::string("figures_of_merit: '") + name + "' must be a map");
  m.pairs = static_cast<int>(n["pairs"]);
  m.true_mm = static_cast<double>(n["true_mm"]);
  m.mean_mm = static_cast<double>(n["mean_mm"]);
  m.eps_sigma_um = static_cast<double>(n["eps_sigma_um"]);
  m.eps_mu_um = static_cast<double>(n["eps_mu_um"]);
}

std::vector<double> read_doubles(const cv::FileNode& n, const std::string& path, const char* name) {
  if (!n.isSeq()) fail(path, std::string("'") + name + "' must be a sequence of numbers");
  std::vector<double> v;
  for (const auto& e : n) {
    if (!e.isReal() && !e.isInt()) fail(path, std::string("'") + name + "' must hold numbers only");
    v.push_back(static_cast<double>(e));
  }
  return v;
}

cv::Matx33d read_matx33(const cv::FileNode& n, const std::string& path, const char* name) {
  cv::Mat m = read_checked_matrix(n, name);
  if (m.rows != 3 || m.cols != 3) fail(path, std::string("'") + name + "' must be a 3x3 matrix");
  m.convertTo(m, CV_64F);
  return cv::Matx33d(m.ptr<double>());
}

Calibration read(cv::FileStorage& fs, const std::string& path) {
  const cv::FileNode root = fs.root();
  if (root["format"].empty() || static_cast<std::string>(root["format"]) != kFormat)
    fail(path, std::string("not a calibration file (no 'format: ") + kFormat + "')");
  if (!root["version"].isInt()) fail(path, "no integer 'version'");
  const int version = static_cast<int>(root["version"]);
  if (version != kCalibrationFileVersion)
    fail(path, "version " + std::to_string(version) + ", this program reads version " +
                   std::to_string(kCalibrationFileVersion) + " (recalibrate, or use the matching release)");
  CalibrationMethod method;
  try {
    method = parse_calibration_method(static_cast<std::string>(root["method"]));
  } catch (const std::invalid_argument& e) {
    fail(path, e.what());
  }
  const cv::Size size(static_cast<int>(root["image_width"]), static_cast<int>(root["image_height"]));
  const cv::FileNode block = root[to_string(method)];
  if (block.empty() || !block.isMap()) fail(path, std::string("no '") + to_string(method) + "' block");
  if (method != CalibrationMethod::uniform && (size.width <= 0 || size.height <= 0))
    fail(path, "image_width and image_height must be > 0");
  try {
    switch (method) {
      case CalibrationMethod::uniform:
        return Calibration::uniform(static_cast<double>(block["pixels_per_mm"]), size);
      case CalibrationMethod::prm: {
        const std::vector<double> c = read_doubles(block["centre_px"], path, "centre_px");
        if (c.size() != 2) fail(path, "'centre_px' must hold 2 numbers");
        return Calibration(
            std::make_shared<PrmModel>(static_cast<int>(block["degree"]), cv::Point2d(c[0], c[1]),
                                       static_cast<double>(block["scale_px"]), read_doubles(block["x"], path, "x"),
                                       read_doubles(block["y"], path, "y")),
            size);
      }
      case CalibrationMethod::lse:
      case CalibrationMethod::slse: {
        LatticeScaleParams p;
        p.smoothed = method == CalibrationMethod::slse;
        p.kernel_size = static_cast<int>(block["kernel_size"]);
        p.sigma = static_cast<double>(block["sigma"]);
        p.interpolate = static_cast<int>(block["interpolate"]) != 0;
        cv::Mat m = read_checked_matrix(block["nodes"], "nodes");
        if (m.cols != 10 || m.rows < 4) fail(path, "'nodes' must be a matrix of at least 4 rows of 10 values");
        m.convertTo(m, CV_64F);
        std::vector<LatticeNode> nodes;
        for (int r = 0; r < m.rows; ++r) {
          const double* v = m.ptr<double>(r);
          for (int c = 0; c < 2; ++c)
            if (!(std::fabs(v[c]) <= kMaxLatticeIndex) || v[c] != std::floor(v[c]))
              fail(path, "'nodes' row " + std::to_string(r) + ": lattice column and row must be whole numbers within " +
                             "+-" + std::to_string(kMaxLatticeIndex));
          nodes.push_back({cv::Point2i(static_cast<int>(v[0]), static_cast<int>(v[1])),
                           {v[2], v[3]},
                           {v[4], v[5]},
                           {v[6], v[7]},
                           {v[8], v[9]}});
        }
        return Calibration(
            std::make_shared<LatticeScaleModel>(std::move(nodes), static_cast<double>(block["pitch_mm"]), p), size);
      }
      case CalibrationMethod::bdm: {
        const std::vector<double> d = read_doubles(block["distortion"], path, "distortion");
        if (d.size() != 5) fail(path, "'distortion' must hold 5 numbers (k1, k2, p1, p2, k3)");
        return Calibration(
            std::make_shared<BrownModel>(read_matx33(block["camera_matrix"], path, "camera_matrix"),
                                         std::array<double, 5>{d[0], d[1], d[2], d[3], d[4]},
                                         read_matx33(block["plane_from_normalised"], path, "plane_from_normalised"),
                                         static_cast<int>(block["inverse_iterations"])),
            size);
      }
    }
  } catch (const std::invalid_argument& e) {
    fail(path, std::string("invalid ") + to_string(method) + " model: " + e.what());
  }
  fail(path, "unknown method");
}

cv::FileStorage open_for_reading(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file (run ricecalib mode=calibrate or rice-calib first)");
  if (const std::string problem = yaml_text_problem(path); !problem.empty()) fail(path, problem);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML)) fail(path, "cannot be opened");
  } catch (const cv::Exception& e) {
    fail(path, std::string("corrupt (not valid YAML): ") + e.err);
  } catch (const CalibrationFileError&) {
    throw;
  } catch (const std::exception& e) {  // OpenCV's parser lets std::length_error out on some broken keys
    fail(path, std::string("corrupt (not valid YAML; the parser said: ") + e.what() + ")");
  }
  return fs;
}

}  // namespace

void write_calibration_file(const std::string& path, const Calibration& calibration, const FiguresOfMerit* after) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML)) fail(path, "cannot be written");
    fs << "format" << kFormat << "version" << kCalibrationFileVersion;
    fs << "method" << to_string(calibration.method());
    fs << "image_width" << calibration.image_size().width << "image_height" << calibration.image_size().height;
    const PlaneModel& model = calibration.model();
    fs << to_string(calibration.method()) << "{";
    if (calibration.method() == CalibrationMethod::uniform) {
      fs << "pixels_per_mm" << 1.0 / calibration.jacobian({0, 0})(0, 0);
    } else if (const auto* prm = dynamic_cast<const PrmModel*>(&model)) {
      fs << "degree" << prm->degree() << "centre_px" << std::vector<double>{prm->centre_px().x, prm->centre_px().y}
         << "scale_px" << prm->scale_px() << "x" << prm->x_coefficients() << "y" << prm->y_coefficients();
    } else if (const auto* lattice = dynamic_cast<const LatticeScaleModel*>(&model)) {
      const auto& nodes = lattice->nodes();
      cv::Mat m(static_cast<int>(nodes.size()), 10, CV_64F);
      for (int r = 0; r < m.rows; ++r) {
        const LatticeNode& n = nodes[static_cast<size_t>(r)];
        const double v[10] = {double(n.lattice.x), double(n.lattice.y), n.image_px.x,    n.image_px.y,
                              n.world_mm.x,        n.world_mm.y,        n.col_step_px.x, n.col_step_px.y,
                              n.row_step_px.x,     n.row_step_px.y};
        std::copy(v, v + 10, m.ptr<double>(r));
      }
      fs << "pitch_mm" << lattice->pitch_mm() << "kernel_size" << lattice->params().kernel_size << "sigma"
         << lattice->params().sigma << "interpolate" << (lattice->params().interpolate ? 1 : 0) << "nodes" << m;
    } else if (const auto* brown = dynamic_cast<const BrownModel*>(&model)) {
      const auto& d = brown->distortion();
      fs << "camera_matrix" << cv::Mat(brown->camera()) << "distortion" << std::vector<double>(d.begin(), d.end())
         << "plane_from_normalised" << cv::Mat(brown->plane_from_normalised()) << "inverse_iterations"
         << brown->inverse_iterations();
    } else {
      fail(path, "this model type cannot be written");
    }
    fs << "}";
    if (after) {
      fs << "figures_of_merit"
         << "{"
         << "pair_distance_mm" << after->pair_distance_mm;
      write_merit(fs, "horizontal", after->horizontal);
      write_merit(fs, "vertical", after->vertical);
      write_merit(fs, "orthogonal", after->orthogonal);
      write_merit(fs, "diagonal", after->diagonal);
      write_merit(fs, "all", after->all);
      fs << "}";
    }
    fs.release();
  } catch (const cv::Exception& e) {
    fail(path, std::string("cannot be written: ") + e.err);
  }
}

Calibration read_calibration_file(const std::string& path) {
  cv::FileStorage fs = open_for_reading(path);
  try {
    return read(fs, path);
  } catch (const cv::Exception& e) {
    fail(path, std::string("corrupt: ") + e.err);
  } catch (const CalibrationFileError&) {
    throw;
  } catch (const std::runtime_error& e) {  // read_checked_matrix
    fail(path, e.what());
  }
}

bool read_calibration_figures(const std::string& path, FiguresOfMerit& figures) {
  cv::FileStorage fs = open_for_reading(path);
  const cv::FileNode n = fs["figures_of_merit"];
  if (n.empty() || !n.isMap()) return false;
  try {
    figures.pair_distance_mm = static_cast<double>(n["pair_distance_mm"]);
    read_merit(n["horizontal"], path, "horizontal", figures.horizontal);
    read_merit(n["vertical"], path, "vertical", figures.vertical);
    read_merit(n["orthogonal"], path, "orthogonal", figures.orthogonal);
    read_merit(n["diagonal"], path, "diagonal", figures.diagonal);
    read_merit(n["all"], path, "all", figures.all);
  } catch (const cv::Exception& e) {
    fail(path, std::string("corrupt figures_of_merit: ") + e.err);
  }
  return true;
}

}  // namespace rice
