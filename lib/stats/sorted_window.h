// The values of a sliding window kept in ascending order at the cost of one
// merge per query: values added and evicted since the last query wait in two
// short lists and are merged in with two linear passes, instead of sorting
// the whole window again (the learned singles limits read their 2,000
// candidates once per frame while a frame adds a few dozen).
#pragma once

#include <vector>

namespace rice {

class SortedWindow {
 public:
  void add(double value) { added_.push_back(value); }
  // value must have been added (and not evicted since).
  void evict(double value) { evicted_.push_back(value); }
  // Every value added and not evicted, ascending.
  const std::vector<double>& sorted() const;
  void clear();

 private:
  mutable std::vector<double> sorted_, added_, evicted_, scratch_;
};

}  // namespace rice
