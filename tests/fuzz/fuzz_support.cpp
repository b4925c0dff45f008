#include "fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace rice_fuzz {

const std::string& work_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/rice-fuzz-XXXXXX";
    if (!mkdtemp(tmpl.data())) {
      std::perror("rice fuzz: mkdtemp");
      std::abort();
    }
    return tmpl;
  }();
  return dir;
}

std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "rice fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void require_names(const std::string& what, const std::string& path) {
  if (what.find(path) != std::string::npos) return;
  std::fprintf(stderr, "rice fuzz: the error does not name the file %s: %s\n", path.c_str(), what.c_str());
  std::abort();
}

void run_batch(const rice::BatchParams& params) {
  rice::BatchParams p = params;
  p.batch_grains = 0;
  rice::BatchAccumulator batch(p);
  batch.begin_frame(0, 1360, 1024);
  const double lengths_mm[] = {0.4, 2.1, 3.3, 4.9, 5.0, 6.2, 6.6, 7.1, 8.0, 11.9, 30.0};
  for (double l : lengths_mm) {
    rice::GrainSample g;
    g.length_mm = l;
    g.width_mm = 2.0;
    g.area_mm2 = 0.8 * l * 2.0;
    g.grain_class = l < p.threshold_mm ? rice::GrainClass::broken : rice::GrainClass::head;
    g.by_length_rule = true;
    g.bbox_width_px = l * 12.0;
    g.bbox_height_px = 24.0;
    batch.add_grain(g);
  }
  rice::FrameObjectCounts counts;
  counts.objects = counts.singles = 11;
  batch.add_counts(counts);
  batch.close_batch(true);
}

}  // namespace rice_fuzz
