// The K nearest neighbours of a query in a labelled training set (§2.6.3):
// Euclidean distance, and the discrete K-NN decision with the first nearest
// neighbour as its tie break (§5.1.6).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rice {

// Training vectors of one feature space and their class labels 0..num_classes-1.
struct LabelledVectors {
  int dim = 0;
  int num_classes = 0;
  std::vector<float> values;  // size() * dim, row by row
  std::vector<int> labels;

  size_t size() const { return labels.size(); }
  const float* row(size_t i) const { return values.data() + i * static_cast<size_t>(dim); }
  // Appends one vector. Throws std::invalid_argument if its size is not dim
  // (dim is set by the first vector when 0), the label is negative, or a value
  // is not finite. num_classes grows to cover the label.
  void add(const std::vector<double>& vector, int label);
};

// Throws std::invalid_argument unless dim > 0, values and labels agree, every
// label is in [0, num_classes) and every value is finite.
void validate(const LabelledVectors& set);

struct Neighbour {
  uint32_t index = 0;   // row in the training set
  int label = 0;
  double distance = 0;  // Euclidean
};

// What the K nearest neighbours of one query say.
struct Neighbourhood {
  std::vector<Neighbour> nearest;  // ascending distance; equal distances: lower training index first
  std::vector<int> votes;          // per class: how many of the K have that label (K_i(j) of eq. 2.38)
  int predicted = 0;               // the most votes; a tie goes to the tied label met first in `nearest`
  int top_votes = 0;               // votes[predicted], 1..K: the voting split of §5.1.1
};

// The training set laid out for fast brute-force search (one column of floats
// per dimension, so that the distance loop vectorises).
class KnnIndex {
 public:
  KnnIndex() = default;
  // Throws as validate() does.
  explicit KnnIndex(const LabelledVectors& set);

  // The k nearest training vectors of query (dim floats), leaving out the
  // training vector `exclude` when it is >= 0 (leave-one-out). Throws
  // std::invalid_argument for k < 1 or k above the number of candidates.
  Neighbourhood find(const float* query, int k, long exclude = -1) const;
  Neighbourhood find(const std::vector<double>& query, int k) const;  // also checks the size

  size_t size() const { return labels_.size(); }
  int dim() const { return dim_; }
  int num_classes() const { return num_classes_; }
  int label(size_t i) const { return labels_[i]; }
  // Copies training vector i into out (dim floats).
  void row(size_t i, float* out) const;

 private:
  int dim_ = 0;
  int num_classes_ = 0;
  std::vector<float> columns_;  // columns_[d * size + i]
  std::vector<int> labels_;
};

// The neighbourhood of every training vector among the others, in training
// order (the leave-one-out probes of §5.1). Throws std::invalid_argument
// unless 1 <= k < the training set size.
std::vector<Neighbourhood> leave_one_out_neighbourhoods(const KnnIndex& index, int k);

}  // namespace rice
