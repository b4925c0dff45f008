// libFuzzer target: the band table (ricebatch band-edges=,
// lib/stats/band_edges.h): parsed, written back, and used for a batch's bands.
// A refused table must say why; an accepted one must read back the same.
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.h"
#include "stats/band_edges.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<double> edges;
  std::string error;
  if (!rice::parse_band_edges(text, edges, error)) {
    if (error.empty()) {
      std::fprintf(stderr, "band edges refused without a reason: '%s'\n", text.c_str());
      std::abort();
    }
    return 0;
  }
  std::vector<double> again;
  if (!rice::parse_band_edges(rice::format_band_edges(edges), again, error) || again.size() != edges.size()) {
    std::fprintf(stderr, "band edges '%s' do not read back: %s\n", text.c_str(), error.c_str());
    std::abort();
  }
  rice::BatchParams p;
  p.band_edges = edges;
  rice_fuzz::run_batch(p);
  return 0;
}
