#include "shape_model_file.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "../io/checked_file_node.h"

namespace rice {

namespace {

void write_tables(cv::FileStorage& fs, const KnnTables& t) {
  fs << "tables" << "{";
  fs << "k" << t.k << "num_classes" << t.num_classes;
  fs << "vote_total" << t.vote_total << "vote_correct" << t.vote_correct;
  fs << "rank_count" << t.rank_count << "rank_by_vote" << t.rank_by_vote;
  fs << "distance_edges" << t.distance_edges;
  fs << "same_by_distance" << t.same_by_distance << "other_by_distance" << t.other_by_distance;
  fs << "same_by_vote_distance" << t.same_by_vote_distance << "other_by_vote_distance" << t.other_by_vote_distance;
  fs << "confmat" << t.confmat << "confmat_rank" << t.confmat_rank;
  fs << "confmat_rank_votingsplit" << t.confmat_rank_votingsplit;
  fs << "}";
}

std::vector<double> doubles(const cv::FileNode& n, const char* name) {
  if (n[name].empty() && !n[name].isSeq()) throw std::runtime_error(std::string("missing '") + name + "'");
  std::vector<double> v;
  n[name] >> v;
  return v;
}

int integer(const cv::FileNode& n, const char* name) {
  if (!n[name].isInt()) throw std::runtime_error(std::string("missing or non-integer '") + name + "'");
  return static_cast<int>(n[name]);
}

KnnTables read_tables(const cv::FileNode& n) {
  if (!n.isMap()) throw std::runtime_error("missing 'tables'");
  KnnTables t;
  t.k = integer(n, "k");
  t.num_classes = integer(n, "num_classes");
  t.vote_total = doubles(n, "vote_total");
  t.vote_correct = doubles(n, "vote_correct");
  t.rank_count = doubles(n, "rank_count");
  t.rank_by_vote = doubles(n, "rank_by_vote");
  t.distance_edges = doubles(n, "distance_edges");
  for (double e : t.distance_edges)
    if (!std::isfinite(e)) throw std::runtime_error("'distance_edges' must be finite numbers");
  t.same_by_distance = doubles(n, "same_by_distance");
  t.other_by_distance = doubles(n, "other_by_distance");
  t.same_by_vote_distance = doubles(n, "same_by_vote_distance");
  t.other_by_vote_distance = doubles(n, "other_by_vote_distance");
  t.confmat = doubles(n, "confmat");
  t.confmat_rank = doubles(n, "confmat_rank");
  t.confmat_rank_votingsplit = doubles(n, "confmat_rank_votingsplit");
  return t;
}

}  // namespace

void save_shape_model(const std::string& path, const ShapeModel& model) {
  validate(model);
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw std::runtime_error("cannot open for writing");
    fs << "format" << kShapeModelFormat << "version" << kShapeModelVersion;
    fs << "k" << model.k() << "omega" << model.spaces.front().omega();
    fs << "class_names" << model.class_names << "broken_class" << model.broken_class;
    fs << "features" << "[";
    for (const ShapeFeatureSpec& f : model.features)
      fs << "{" << "name" << to_string(f.feature) << "size" << f.size << "}";
    fs << "]";
    fs << "spaces" << "[";
    for (const KnnFeatureModel& s : model.spaces) {
      const LabelledVectors& t = s.training();
      fs << "{";
      fs << "vectors" << cv::Mat(static_cast<int>(t.size()), t.dim, CV_32F, const_cast<float*>(t.values.data()));
      fs << "labels" << cv::Mat(static_cast<int>(t.size()), 1, CV_32S, const_cast<int*>(t.labels.data()));
      fs << "wprop_weights" << s.wprop_weights();
      write_tables(fs, s.tables());
      fs << "}";
    }
    fs << "]";
    fs.release();
  } catch (const cv::Exception& e) {
    throw std::runtime_error("shape model file '" + path + "': cannot be written: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("shape model file '" + path + "': " + e.what());
  }
}

ShapeModel load_shape_model(const std::string& path) {
  const auto fail = [&](const std::string& what) {
    return std::runtime_error("shape model file '" + path + "': " + what);
  };
  if (!std::ifstream(path).good()) throw fail("does not exist or cannot be read");
  if (const std::string problem = yaml_text_problem(path); !problem.empty()) throw fail(problem);
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw fail("is not a readable OpenCV FileStorage document (YAML, JSON or XML)");
    const cv::FileNode root = fs.root();
    if (!root["format"].isString() || static_cast<std::string>(root["format"]) != kShapeModelFormat)
      throw fail(std::string("is not a rice shape model (no format: \"") + kShapeModelFormat + "\")");
    if (!root["version"].isInt()) throw fail("has no version");
    const int version = static_cast<int>(root["version"]);
    if (version != kShapeModelVersion)
      throw fail("is version " + std::to_string(version) + "; this build reads version " +
                 std::to_string(kShapeModelVersion) + " (retrain it with rice-train)");
    ShapeModel m;
    const int k = integer(root, "k");
    const double omega = static_cast<double>(root["omega"]);
    root["class_names"] >> m.class_names;
    m.broken_class = integer(root, "broken_class");
    for (const cv::FileNode& f : root["features"]) {
      ShapeFeatureSpec spec;
      spec.feature = shape_feature_from_string(static_cast<std::string>(f["name"]));
      spec.size = integer(f, "size");
      m.features.push_back(spec);
    }
    for (const cv::FileNode& s : root["spaces"]) {
      const cv::Mat vectors = read_checked_matrix(s["vectors"], "vectors");
      const cv::Mat labels = read_checked_matrix(s["labels"], "labels");
      if (vectors.empty() || vectors.type() != CV_32F || labels.type() != CV_32S || labels.cols != 1 ||
          labels.rows != vectors.rows)
        throw fail("a feature space's vectors or labels are missing or malformed");
      // A NaN would break the ordering the neighbour search sorts by.
      if (!cv::checkRange(vectors)) throw fail("a feature space's vectors hold a value that is not a finite number");
      LabelledVectors t;
      t.dim = vectors.cols;
      t.num_classes = static_cast<int>(m.class_names.size());
      t.values.assign(vectors.ptr<float>(), vectors.ptr<float>() + vectors.total());
      t.labels.assign(labels.ptr<int>(), labels.ptr<int>() + labels.total());
      std::vector<double> weights;
      s["wprop_weights"] >> weights;
      m.spaces.emplace_back(t, k, omega, weights, read_tables(s["tables"]));
    }
    validate(m);
    return m;
  } catch (const cv::Exception& e) {
    throw fail(std::string("is corrupt: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw fail(std::string("is inconsistent: ") + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("shape model file '", 0) == 0) throw;
    throw fail("is corrupt: " + what);
  } catch (const std::exception& e) {  // OpenCV's parser lets std::length_error out on some broken keys
    throw fail(std::string("is corrupt (the parser said: ") + e.what() + ")");
  }
}

}  // namespace rice
