// rice-train: trains the shape model riceclassify uses (method=shape|cascade)
// from labelled kernel thumbnails or from feature CSV files (thesis chapter 5).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "classify/shape_model_file.h"
#include "common/cli.h"
#include "io/thumbnail_folder.h"
#include "eval/feature_csv.h"
#include "shape/shape_features.h"
#include "shape/signature_start.h"
#include "sim/real_kernel_scene.h"
#include "sim/scene_singles.h"

namespace {

const char* kUsage =
    "rice-train [OPTION...] --output MODEL.yml[.gz] (--thumbnails DIR | --kernels DIR | --feature-csv NAME=FILE ...)";
const char* kDescription =
    "Trains the K-NN shape model of thesis chapter 5 that `riceclassify method=shape`\n"
    "or `method=cascade` reads: the training vectors of each shape feature, their\n"
    "labels, the feature definition, the WPROP weights and the tabulated statistics\n"
    "(§5.1), in a versioned OpenCV FileStorage file.\n\n"
    "Training data, one of --thumbnails, --kernels or --feature-csv:\n"
    "  --thumbnails: labelled kernel thumbnails, DIR/<label>/f*_o*.png binary masks\n"
    "    (ricesingles writes them; a person sorts singles into label folders); the\n"
    "    features are computed from each thumbnail's contour in mm\n"
    "  --kernels: single-kernel photos, one sub-folder per variety (the Koklu set):\n"
    "    each variety's real-kernel scene (lib/sim, some kernels cut into pieces) is\n"
    "    run through the default chain at --pixels-per-mm (segmentation, LWC with\n"
    "    learned limits), and its singles are labelled by the scene's truth: broken\n"
    "    (shorter than 3/4 of the variety's median whole kernel) or head\n"
    "  --feature-csv: precomputed feature vectors, rows `label,v1,...,vn`; NAME is the\n"
    "    shape feature (ccdc, vel or ch) and n its size; repeat per feature, same rows\n"
    "    in the same order";

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, sep))
    if (!part.empty()) out.push_back(part);
  return out;
}

double number(const std::string& option, const std::string& v, double min, double max) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end || !(x >= min && x <= max))
    throw std::invalid_argument(option + " needs a number in [" + std::to_string(min) + ", " + std::to_string(max) +
                                "], not '" + v + "'");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, thumbnails, kernels, varieties_text, write_csv, broken_label = "broken";
  double kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm, broken_fraction = 0.5;
  int frames = 60;
  uint64_t seed = 1;
  std::vector<std::pair<std::string, std::string>> csvs;
  std::vector<std::string> labels = {"broken", "head"}, feature_names = {"ccdc", "ch", "vel"};
  double pixels_per_mm = 0.0;
  int size = 16;
  rice::KnnModelParams params;
  // A number option within [min, max], stored in *target.
  auto ranged = [](const char* name, auto* target, double min, double max) {
    return [name, target, min, max](const std::string& v) {
      *target = static_cast<std::remove_pointer_t<decltype(target)>>(number(std::string("--") + name, v, min, max));
    };
  };
  auto list = [](std::vector<std::string>* target) { return [target](const std::string& v) { *target = split(v, ','); }; };
  rice_cli::Options options(kUsage, kDescription);
  options.text("output", "FILE", &output, "the model file (.yml, .yml.gz or .json)")
      .text("thumbnails", "DIR", &thumbnails, "training data: labelled kernel thumbnails (above)")
      .text("kernels", "DIR", &kernels, "training data: single-kernel photos, one sub-folder per variety (above)")
      .custom("feature-csv", "NAME=FILE",
              [&csvs](const std::string& v) {
                const size_t eq = v.find('=');
                if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--feature-csv needs NAME=FILE");
                csvs.emplace_back(v.substr(0, eq), v.substr(eq + 1));
              },
              "training data: precomputed feature vectors of feature NAME (above); repeat per feature")
      .custom("pixels-per-mm", "X", ranged("pixels-per-mm", &pixels_per_mm, 1e-3, 1e5),
              "scale of the thumbnails, or of the --kernels frames (the chain's scale; required with either)")
      .custom("kernels-pixels-per-mm", "X", ranged("kernels-pixels-per-mm", &kernels_pixels_per_mm, 1e-3, 1e5),
              "with --kernels: scale of the photos (default 26, the Koklu set's, docs/real-kernels.md)")
      .text("varieties", "LIST", &varieties_text,
            "with --kernels: varieties to train on, comma separated (default every sub-folder)")
      .custom("frames", "N", ranged("frames", &frames, 1, 1e6), "with --kernels: frames per variety (default 60)")
      .custom("broken-fraction", "X", ranged("broken-fraction", &broken_fraction, 0, 1),
              "with --kernels: share of kernels cut into pieces (default 0.5: about as many pieces as whole kernels)")
      .custom("seed", "S", ranged("seed", &seed, 0, 1e15), "with --kernels: the scenes' seed (default 1)")
      .custom("features", "LIST", list(&feature_names),
              "with --thumbnails or --kernels: features, comma separated (default ccdc,ch,vel: Exp. 5.5)")
      .custom("size", "N", ranged("size", &size, 2, 4096),
              "with --thumbnails or --kernels: elements per feature (default 16, Exp. 5.5)")
      .custom("labels", "LIST", list(&labels),
              "with --thumbnails: label folders to train on, comma separated (default broken,head); other folders "
              "are ignored")
      .text("broken-label", "NAME", &broken_label, "the class riceclassify reports as broken")
      .custom("k", "N", ranged("k", &params.k, 1, 1000),
              "neighbours of the tabulated statistics (default 3, Exp. 5.1)")
      .custom("omega", "X", ranged("omega", &params.omega, 1e-9, 1 - 1e-9),
              "model-failure share (default 0.01, §5.1.6)")
      .text("write-csv", "DIR", &write_csv,
            "also write the feature vectors as DIR/<feature>.csv (the input of `rice-eval knn`)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  try {
    if (output.empty()) throw std::invalid_argument("--output is required");
    if (!thumbnails.empty() + !kernels.empty() + !csvs.empty() != 1)
      throw std::invalid_argument("give one of --thumbnails, --kernels or --feature-csv");
    if (!thumbnails.empty() && !(pixels_per_mm > 0)) throw std::invalid_argument("--thumbnails needs --pixels-per-mm");
    if (!kernels.empty() && !(pixels_per_mm > 0))
      throw std::invalid_argument("--kernels needs --pixels-per-mm (the scale the chain will run at)");
    if (labels.empty() || feature_names.empty()) throw std::invalid_argument("--labels and --features need names");
  } catch (const std::invalid_argument& e) {
    return options.error(e.what());
  }

  try {
    std::vector<rice::ShapeFeatureSpec> features;
    std::vector<rice::LabelledVectors> spaces;
    std::vector<std::string> class_names;
    std::vector<std::string> row_labels;
    if (!thumbnails.empty()) {
      for (const auto& n : feature_names) features.push_back({rice::shape_feature_from_string(n), size});
      spaces.resize(features.size());
      class_names = labels;
      std::vector<std::string> skipped;
      size_t used = 0;
      for (const rice::LabelledThumbnail& t : rice::read_thumbnail_folder(thumbnails, &skipped)) {
        const auto it = std::find(labels.begin(), labels.end(), t.label);
        if (it == labels.end()) continue;
        try {
          const std::vector<cv::Point2d> contour_mm =
              rice::contour_in_mm(rice::thumbnail_contour(t.mask), pixels_per_mm);
          for (size_t f = 0; f < features.size(); ++f)
            spaces[f].add(rice::compute_shape_feature(contour_mm, features[f]), static_cast<int>(it - labels.begin()));
        } catch (const std::exception& e) {
          throw std::runtime_error("thumbnail '" + t.path + "': " + e.what());
        }
        row_labels.push_back(t.label);
        ++used;
      }
      for (const auto& s : skipped) std::fprintf(stderr, "rice-train: skipped %s (not f<frame>_o<id>.png)\n", s.c_str());
      for (size_t j = 0; j < labels.size(); ++j) {
        size_t n = 0;
        for (int l : spaces.front().labels) n += l == static_cast<int>(j);
        if (n == 0) throw std::runtime_error("no thumbnail in '" + thumbnails + "/" + labels[j] + "'");
        std::fprintf(stderr, "rice-train: %zu kernels labelled %s\n", n, labels[j].c_str());
      }
      std::fprintf(stderr, "rice-train: %zu kernels in all\n", used);
    } else if (!kernels.empty()) {
      for (const auto& n : feature_names) features.push_back({rice::shape_feature_from_string(n), size});
      class_names = {"broken", "head"};
      broken_label = "broken";
      auto photos = std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(kernels));
      const std::vector<std::string> varieties =
          varieties_text.empty() ? photos->varieties : split(varieties_text, ',');
      std::vector<std::vector<cv::Point2d>> contours;
      std::vector<int> labels_of_rows;
      for (const std::string& v : varieties) {
        rice::sim::RealSceneParams params;
        params.frame.pixels_per_mm = pixels_per_mm;
        params.frame.broken_fraction = broken_fraction;
        params.kernels_pixels_per_mm = kernels_pixels_per_mm;
        params.blend = v + ":1";  // each variety alone, so that ricesingles' limits are learned for it
        rice::sim::RealKernelScene scene(photos, params, seed);
        rice::sim::SceneSinglesCollector collector(pixels_per_mm);
        long cut = 0, whole = 0;
        for (int f = 0; f < frames; ++f)
          for (const rice::sim::SceneSingle& k : collector.collect(scene.next_frame())) {
            contours.push_back(k.contour_mm);
            labels_of_rows.push_back(k.truth_broken ? 0 : 1);
            row_labels.push_back(k.truth_broken ? "broken" : "head");
            (k.truth_broken ? cut : whole) += 1;
          }
        std::fprintf(stderr, "rice-train: %s: %ld head, %ld broken singles from %d frames\n", v.c_str(), whole, cut,
                     frames);
        if (whole == 0 || cut == 0)
          throw std::runtime_error("variety " + v + " gave no " + (whole == 0 ? "head" : "broken") +
                                   " single: more --frames, or --broken-fraction in (0, 1)");
      }
      spaces = rice::shape_feature_spaces(contours, labels_of_rows, features, 2);
    } else {
      std::vector<rice::FeatureCsv> files;
      for (const auto& [name, path] : csvs) {
        files.push_back(rice::read_feature_csv(path));
        features.push_back({rice::shape_feature_from_string(name), static_cast<int>(files.back().rows.front().size())});
      }
      spaces = rice::labelled_feature_spaces(files, &class_names);
      row_labels = files.front().labels;
    }
    for (auto& s : spaces) s.num_classes = static_cast<int>(class_names.size());
    const rice::ShapeModel model = rice::train_shape_model(class_names, broken_label, features, spaces, params);
    rice::save_shape_model(output, model);
    std::fprintf(stderr, "rice-train: wrote %s (%zu kernels, %zu features, K = %d)\n", output.c_str(),
                 spaces.front().size(), features.size(), params.k);
    if (!write_csv.empty()) {
      for (size_t f = 0; f < features.size(); ++f) {
        const std::string path = write_csv + "/" + rice::to_string(features[f].feature) + ".csv";
        std::ofstream out(path);
        if (!out) throw std::runtime_error("cannot write '" + path + "'");
        for (size_t r = 0; r < spaces[f].size(); ++r) {
          out << row_labels[r];
          for (int d = 0; d < spaces[f].dim; ++d) out << ',' << spaces[f].row(r)[d];
          out << '\n';
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-train: %s\n", e.what());
    return 1;
  }
  return 0;
}
