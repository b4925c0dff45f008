// Labelled feature vectors from CSV files, one file per feature space (the
// input of `rice-eval knn` and `rice-train --feature-csv`).
#pragma once

#include <string>
#include <vector>

#include "knn/neighbours.h"

namespace rice {

// One CSV file: each row "label,v1,v2,...". Blank lines and lines starting
// with '#' are skipped; a first row whose second field is not a number is a
// header (skipped). Every row must have the same number of values.
struct FeatureCsv {
  std::string path;
  std::vector<std::string> labels;          // as written in the first column
  std::vector<std::vector<double>> rows;    // the values
};

// Throws std::runtime_error naming the file and line for an unreadable file,
// a non-numeric or non-finite value, a row of another length, or no rows.
FeatureCsv read_feature_csv(const std::string& path);

// Labelled vectors of several files that hold the same rows in the same
// order. Class indices follow the order in which labels first appear in the
// first file; class_names receives them. Throws std::runtime_error naming the
// files when their row counts or labels differ.
std::vector<LabelledVectors> labelled_feature_spaces(const std::vector<FeatureCsv>& files,
                                                     std::vector<std::string>* class_names);

}  // namespace rice
