// rice-labels: reads a folder of labelled kernel thumbnails (as ricesingles
// thumbnails-location writes and a person corrects by moving files) back into
// a labelled set: one CSV line per thumbnail, or a summary per label.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "common/cli.h"
#include "io/thumbnail_folder.h"
#include "length/kernel_measure.h"

namespace {

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rice-labels: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  rice::KernelMeasureParams params;
  bool summary = false;
  rice_cli::Options options(
      "rice-labels [OPTION...] DIR",
      "Reads a kernel thumbnail folder, DIR/<label>/f<frame>_o<id>.png (ricesingles\n"
      "thumbnails-location=DIR writes one per object in a folder per status; move files\n"
      "between folders, or into new ones such as broken/ or head/, to correct the labels;\n"
      "thesis Exp. 4.8, 5.4), and prints the labelled set as CSV: label, frame, id,\n"
      "length_mm (ROTATINGCALIPERS on pixel squares: a thumbnail has no grey levels), width_mm, area_mm2,\n"
      "perimeter_mm, path. Files that do not follow the naming pattern are listed on stderr and skipped.");
  options.real("pixels-per-mm", "V", &params.pixels_per_mm, "image scale of the thumbnails")
      .flag("summary", &summary, "print per label: count, mean length and width instead of the CSV");
  std::vector<std::string> positionals;
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, &positionals, &stop); rc != 0 || stop) return rc;
  if (!(params.pixels_per_mm > 0.0)) return options.error("--pixels-per-mm must be > 0");
  if (positionals.size() > 1) return options.error("unexpected argument '" + positionals[1] + "': give one folder");
  const std::string dir = positionals.empty() ? "" : positionals[0];
  if (dir.empty()) return fail("the thumbnail folder DIR is required (see --help)", 2);

  std::vector<std::string> skipped;
  std::vector<rice::LabelledThumbnail> thumbnails;
  try {
    thumbnails = rice::read_thumbnail_folder(dir, &skipped);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  for (const std::string& s : skipped) std::fprintf(stderr, "rice-labels: skipped '%s' (not f<frame>_o<id>.png)\n", s.c_str());

  struct LabelTotals {
    size_t count = 0;
    double length = 0.0, width = 0.0;
  };
  std::map<std::string, LabelTotals> totals;
  if (!summary) std::printf("label,frame,id,length_mm,width_mm,area_mm2,perimeter_mm,path\n");
  for (const rice::LabelledThumbnail& t : thumbnails) {
    const rice::Contour contour = rice::thumbnail_contour(t.mask);
    if (contour.empty()) {
      std::fprintf(stderr, "rice-labels: skipped '%s' (no object in the image)\n", t.path.c_str());
      continue;
    }
    const double area_px = cv::countNonZero(t.mask > 127);
    const rice::KernelMeasure m = rice::measure_kernel(contour, area_px, params);
    if (summary) {
      LabelTotals& l = totals[t.label];
      ++l.count;
      l.length += m.length_mm;
      l.width += m.width_mm;
    } else {
      std::printf("%s,%llu,%u,%.4f,%.4f,%.4f,%.4f,%s\n", t.label.c_str(), static_cast<unsigned long long>(t.frame),
                  t.id, m.length_mm, m.width_mm, m.area_mm2, m.perimeter_mm, t.path.c_str());
    }
  }
  if (summary) {
    std::printf("label,count,mean_length_mm,mean_width_mm\n");
    for (const auto& [label, l] : totals)
      std::printf("%s,%zu,%.4f,%.4f\n", label.c_str(), l.count, l.length / l.count, l.width / l.count);
  }
  return 0;
}
