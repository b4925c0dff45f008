// Combining class posteriors estimated in separate feature spaces (eq. 2.37):
// under conditional independence, the normalised product.
#pragma once

#include <vector>

#include "posterior.h"

namespace rice {

// p(j) = prod_s p_s(j) / sum_c prod_s p_s(c), computed with logarithms so that
// many small factors do not underflow. One posterior is returned unchanged.
// Throws std::invalid_argument for no posteriors, posteriors of different
// sizes, or an entry that is not positive and finite (the estimators of
// §5.1 never give zeros, thanks to Omega).
Posterior combine_posteriors(const std::vector<Posterior>& per_feature_space);

}  // namespace rice
