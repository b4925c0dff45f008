#!/usr/bin/env python3
"""The installed library holds the product only.

Reads what `meson install` would install (meson introspect --installed) and
checks that (1) no evaluation code is installed: nothing from lib/eval/ and
none of the headers that only our tools and tests use; (2) every installed
header's own includes ("...") resolve to installed headers, so no product
header reaches evaluation or uninstalled code.
Usage: test_installed_headers.py BUILD_DIR
"""
import json
import os
import re
import subprocess
import sys

EVALUATION = {"eval_scenes.h", "segmentation_metrics.h", "cross_validation.h", "feature_csv.h",
              "singles_error_model.h", "json_line_reader.h"}


def main():
    build = sys.argv[1]
    installed = json.loads(subprocess.check_output(["meson", "introspect", "--installed", build], text=True))
    headers = {src: dst for src, dst in installed.items() if src.endswith(".h")}
    failures = []
    lib_headers = {s: d for s, d in headers.items() if "/include/rice/" in d}
    if len(lib_headers) < 40:
        failures.append(f"only {len(lib_headers)} library headers listed as installed: is the list read right?")
    for src, dst in sorted(lib_headers.items()):
        if "/lib/eval/" in src or os.path.basename(src) in EVALUATION:
            failures.append(f"evaluation header installed: {src} -> {dst}")
    installed_sources = {os.path.realpath(s) for s in lib_headers}
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    for src in sorted(lib_headers):
        with open(src, encoding="utf-8") as f:
            text = f.read()
        for name in include.findall(text):
            target = os.path.realpath(os.path.join(os.path.dirname(src), name))
            if target not in installed_sources:
                failures.append(f"{src} includes \"{name}\", which is not an installed header")
    for src in sorted(lib_headers):
        print(f"installed: {os.path.relpath(src)} -> {lib_headers[src]}")
    if failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    print(f"{len(lib_headers)} installed library headers; none is evaluation code, all include only installed headers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
