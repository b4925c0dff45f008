// rice-eval knn: ten-fold cross-validation of the K-NN posterior estimators
// (§2.6.3, §5.1) on any data set given as one CSV file per feature space, as
// the thesis's Exp. 5.1 (Tables 5.1, 5.2) and Exp. 5.5 (Table 5.4) do.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/json_writer.h"
#include "eval/cross_validation.h"
#include "knn/estimator_kind.h"
#include "../common/cli.h"
#include "eval/feature_csv.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

const char* kKnnUsage = "rice-eval knn [OPTION...] --feature [NAME=]FILE.csv [--feature ...]";
const char* kKnnDescription =
    "Ten-fold cross-validation of the K-NN posterior estimators of thesis §2.6.3 and\n"
    "§5.1 (PROP, WPROP and the tabulated ones), one K-NN system per feature file,\n"
    "their posteriors combined by eq. 2.37. Prints LP (mean natural log posterior of\n"
    "the true class, eq. 2.36), ACC, mean PRE and mean REC (%) per estimator and\n"
    "feature combination, as Tables 5.1 and 5.2.\n\n"
    "Each CSV row is `label,value[,value...]`; all files hold the same rows in the\n"
    "same order. Every class keeps as many rows as the smallest (equal priors).";

struct Reference {
  double lp = NAN, acc = NAN;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, sep)) out.push_back(part);
  return out;
}

// Canonical key of a feature combination: names sorted.
std::string combination_key(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  std::string key;
  for (const auto& n : names) key += (key.empty() ? "" : "+") + n;
  return key;
}

struct ReferenceTable {
  std::map<std::pair<std::string, std::string>, Reference> rows;  // (estimator, combination key)
  std::vector<std::string> combinations;                          // as written, first-seen order
};

ReferenceTable read_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("reference '" + path + "' cannot be opened");
  ReferenceTable t;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || line.rfind("estimator,", 0) == 0) continue;
    const auto f = split(line, ',');
    if (f.size() != 4) throw std::runtime_error("reference '" + path + "' line " + std::to_string(n) +
                                                ": expected estimator,features,lp,acc");
    const rice::KnnEstimator e = rice::knn_estimator_from_string(f[0]);
    Reference r;
    r.lp = std::strtod(f[2].c_str(), nullptr);
    r.acc = std::strtod(f[3].c_str(), nullptr);
    t.rows[{rice::to_string(e), combination_key(split(f[1], '+'))}] = r;
    if (std::find(t.combinations.begin(), t.combinations.end(), f[1]) == t.combinations.end())
      t.combinations.push_back(f[1]);
  }
  return t;
}

std::string fmt(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

int run_knn(int argc, char** argv) {
  std::vector<std::string> feature_names, feature_paths, combination_args, estimator_args;
  std::string reference_path;
  rice::CrossValidationParams params;
  bool json = false, markdown = false, all_combinations = false;
  // An integer option of at least min, stored in *target.
  auto integer = [](const char* name, int* target, int min) {
    return [name, target, min](const std::string& v) {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || v.empty() || n < min || n > 1000000)
        throw std::invalid_argument(std::string("--") + name + " needs an integer >= " + std::to_string(min) +
                                    ", not '" + v + "'");
      *target = static_cast<int>(n);
    };
  };
  rice_cli::Options options(kKnnUsage, kKnnDescription);
  options
      .custom("feature", "[NAME=]FILE",
              [&](const std::string& v) {
                const size_t eq = v.find('=');
                std::string path = eq == std::string::npos ? v : v.substr(eq + 1);
                std::string name = eq == std::string::npos ? "" : v.substr(0, eq);
                if (name.empty()) {
                  name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
                  name = name.substr(0, name.find('.'));
                }
                feature_names.push_back(name);
                feature_paths.push_back(path);
              },
              "a feature space (NAME defaults to the file name without directory and extension); repeat for each")
      .custom("k", "N", integer("k", &params.model.k, 1), "neighbours (default 3, Exp. 5.1)")
      .custom("folds", "N", integer("folds", &params.folds, 2), "cross-validation folds (default 10)")
      .custom("omega", "X",
              [&](const std::string& v) {
                char* end = nullptr;
                params.model.omega = std::strtod(v.c_str(), &end);
                if (*end || !(params.model.omega > 0 && params.model.omega < 1))
                  throw std::invalid_argument("--omega needs a number in (0, 1), not '" + v + "'");
              },
              "model-failure share (default 0.01, §5.1.6)")
      .custom("distance-bins", "N", integer("distance-bins", &params.model.tables.distance_bins, 1),
              "DISTANCE quantisation (default 10)")
      .texts("estimator", "NAME", &estimator_args,
             "an estimator (repeat; default all ten): PROP, WPROP, VOTINGSPLIT, RANK, DISTANCE, CONFMAT, "
             "DISTANCE+VOTINGSPLIT, RANK+VOTINGSPLIT, CONFMAT+RANK, CONFMAT+RANK+VOTINGSPLIT")
      .texts("combination", "A+B+...", &combination_args,
             "features combined (repeat; default: those of --reference, else each feature alone and all of them)")
      .flag("all-combinations", &all_combinations, "every non-empty subset of the features")
      .text("reference", "FILE.csv", &reference_path,
            "published figures (estimator,features,lp,acc) to print beside ours, e.g. "
            "tests/data/knn/thesis_table_5_1.csv")
      .flag("markdown", &markdown, "print a Markdown table")
      .flag("json", &json,
            "one JSON line per estimator and combination (fields estimator, features, k, lp, acc, pre, rec, tests)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  if (feature_paths.empty()) return options.error("give at least one --feature FILE.csv");
  if (json && markdown) return options.error("--json and --markdown exclude each other");

  try {
    std::vector<rice::KnnEstimator> estimators;
    for (const auto& e : estimator_args) estimators.push_back(rice::knn_estimator_from_string(e));
    if (estimators.empty()) estimators = rice::all_knn_estimators();

    ReferenceTable reference;
    if (!reference_path.empty()) reference = read_reference(reference_path);

    std::vector<rice::FeatureCsv> files;
    for (const auto& p : feature_paths) files.push_back(rice::read_feature_csv(p));
    std::vector<std::string> class_names;
    const std::vector<rice::LabelledVectors> spaces = rice::labelled_feature_spaces(files, &class_names);

    auto feature_index = [&](const std::string& name) {
      for (size_t i = 0; i < feature_names.size(); ++i)
        if (feature_names[i] == name) return static_cast<int>(i);
      throw std::invalid_argument("combination names feature '" + name + "', which no --feature defines");
    };
    std::vector<std::vector<int>> combinations;
    std::vector<std::string> combination_names;
    auto add_combination = [&](const std::string& spec) {
      std::vector<int> c;
      for (const auto& n : split(spec, '+')) c.push_back(feature_index(n));
      combinations.push_back(c);
      combination_names.push_back(spec);
    };
    for (const auto& c : combination_args) add_combination(c);
    if (all_combinations) {
      const size_t n = feature_names.size();
      if (n > 12) throw std::invalid_argument("--all-combinations allows at most 12 features");
      for (size_t mask = 1; mask < (size_t(1) << n); ++mask) {
        std::string spec;
        for (size_t i = 0; i < n; ++i)
          if (mask & (size_t(1) << i)) spec += (spec.empty() ? "" : "+") + feature_names[i];
        add_combination(spec);
      }
    }
    if (combinations.empty() && !reference.combinations.empty())
      for (const auto& c : reference.combinations) add_combination(c);
    if (combinations.empty()) {
      for (const auto& n : feature_names) add_combination(n);
      if (feature_names.size() > 1) {
        std::string all;
        for (const auto& n : feature_names) all += (all.empty() ? "" : "+") + n;
        add_combination(all);
      }
    }

    const std::vector<rice::CrossValidationScore> scores =
        rice::cross_validate(spaces, combinations, estimators, params);

    const bool with_reference = !reference.rows.empty();
    if (!json) {
      std::printf("%sK = %d, %d folds, Omega = %g, %zu classes, %zu test rows%s\n", markdown ? "" : "# ",
                  params.model.k, params.folds, params.model.omega, class_names.size(),
                  scores.empty() ? size_t(0) : scores.front().tests,
                  with_reference ? ("; thesis figures from " + reference_path).c_str() : "");
      if (markdown) {
        std::printf("\n| estimator | features | LP | ACC | PRE | REC |%s\n|---|---|---:|---:|---:|---:|%s\n",
                    with_reference ? " thesis LP | thesis ACC |" : "", with_reference ? "---:|---:|" : "");
      } else {
        std::printf("%-26s %-22s %8s %7s %7s %7s%s\n", "estimator", "features", "LP", "ACC", "PRE", "REC",
                    with_reference ? "  thesis LP  thesis ACC" : "");
      }
    }
    size_t row = 0;
    for (const rice::CrossValidationScore& s : scores) {
      const std::string& comb = combination_names[row++ % combinations.size()];
      const char* est = rice::to_string(s.estimator);
      Reference ref;
      const auto it = reference.rows.find({est, combination_key(split(comb, '+'))});
      if (it != reference.rows.end()) ref = it->second;
      if (json) {
        rice::JsonLineWriter w;
        w.field("estimator", est).field("features", comb).field("k", params.model.k);
        w.field("lp", s.lp).field("acc", s.acc).field("pre", s.pre).field("rec", s.rec);
        w.field("tests", static_cast<uint64_t>(s.tests));
        if (with_reference) w.field("thesis_lp", ref.lp).field("thesis_acc", ref.acc);
        std::printf("%s\n", w.str().c_str());
      } else if (markdown) {
        std::printf("| %s | %s | %s | %s | %s | %s |", est, comb.c_str(), fmt(s.lp, 3).c_str(), fmt(s.acc, 2).c_str(),
                    fmt(s.pre, 2).c_str(), fmt(s.rec, 2).c_str());
        if (with_reference) std::printf(" %s | %s |", fmt(ref.lp, 3).c_str(), fmt(ref.acc, 2).c_str());
        std::printf("\n");
      } else {
        std::printf("%-26s %-22s %8s %7s %7s %7s", est, comb.c_str(), fmt(s.lp, 3).c_str(), fmt(s.acc, 2).c_str(),
                    fmt(s.pre, 2).c_str(), fmt(s.rec, 2).c_str());
        if (with_reference) std::printf("  %9s  %10s", fmt(ref.lp, 3).c_str(), fmt(ref.acc, 2).c_str());
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval knn: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
