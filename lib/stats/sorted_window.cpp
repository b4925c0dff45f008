#include "sorted_window.h"

#include <algorithm>
#include <iterator>

namespace rice {

const std::vector<double>& SortedWindow::sorted() const {
  if (added_.empty() && evicted_.empty()) return sorted_;
  std::sort(added_.begin(), added_.end());
  scratch_.clear();
  scratch_.reserve(sorted_.size() + added_.size());
  std::merge(sorted_.begin(), sorted_.end(), added_.begin(), added_.end(), std::back_inserter(scratch_));
  added_.clear();
  if (!evicted_.empty()) {
    // Drop one equal element per evicted value: both lists ascending.
    std::sort(evicted_.begin(), evicted_.end());
    sorted_.clear();
    auto e = evicted_.begin();
    for (double v : scratch_) {
      while (e != evicted_.end() && *e < v) ++e;  // evicted but never added: ignored
      if (e != evicted_.end() && *e == v) {
        ++e;
        continue;
      }
      sorted_.push_back(v);
    }
    evicted_.clear();
  } else {
    sorted_.swap(scratch_);
  }
  return sorted_;
}

void SortedWindow::clear() {
  sorted_.clear();
  added_.clear();
  evicted_.clear();
}

}  // namespace rice
