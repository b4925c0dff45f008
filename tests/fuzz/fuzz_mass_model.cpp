// libFuzzer target: the mass model file (ricebatch mass-model-file=,
// lib/stats/mass_model.h), read, then used for a batch's mass figures.
#include "fuzz_support.h"
#include "stats/mass_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rice_fuzz::write_input("mass.yaml", data, size);
  RICE_FUZZ_EXPECT_CLEAR_ERROR(path, {
    rice::BatchParams p;
    p.mass_model = rice::load_mass_model(path);
    rice_fuzz::run_batch(p);
  });
  return 0;
}
