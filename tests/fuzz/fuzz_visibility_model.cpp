// libFuzzer target: the visibility model file (ricebatch
// visibility-model-file=, lib/stats/visibility_model.h), read, then used for
// the Bayes correction of a batch as ricebatch uses it.
#include "fuzz_support.h"
#include "stats/visibility_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rice_fuzz::write_input("visibility.yaml", data, size);
  RICE_FUZZ_EXPECT_CLEAR_ERROR(path, {
    rice::BatchParams p;
    p.visibility = rice::load_visibility_model(path);
    p.bias_correction = rice::BiasCorrection::bayes;
    rice_fuzz::run_batch(p);
  });
  return 0;
}
