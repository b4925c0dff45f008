#include "length_definition.h"

#include <stdexcept>

namespace rice {

const char* to_string(LengthDefinition definition) {
  switch (definition) {
    case LengthDefinition::principal_axis: return "principal-axis";
    case LengthDefinition::parallel_principal_axis: return "parallel-principal-axis";
    case LengthDefinition::longest_chord: return "longest-chord";
    case LengthDefinition::longest_centroid_chord: return "longest-centroid-chord";
    case LengthDefinition::rotating_calipers: return "rotating-calipers";
    case LengthDefinition::bounding_box: return "bounding-box";
    case LengthDefinition::minimum_bounding_box: return "minimum-bounding-box";
  }
  return "unknown";
}

const char* thesis_name(LengthDefinition definition) {
  switch (definition) {
    case LengthDefinition::principal_axis: return "PRINCIPALAXIS";
    case LengthDefinition::parallel_principal_axis: return "PARALLELPRINCIPALAXIS";
    case LengthDefinition::longest_chord: return "LONGESTCHORD";
    case LengthDefinition::longest_centroid_chord: return "LONGESTCENTROIDCHORD";
    case LengthDefinition::rotating_calipers: return "ROTATINGCALIPERS";
    case LengthDefinition::bounding_box: return "BOUNDINGBOX";
    case LengthDefinition::minimum_bounding_box: return "MINIMUMBOUNDINGBOX";
  }
  return "UNKNOWN";
}

const char* summary(LengthDefinition definition) {
  switch (definition) {
    case LengthDefinition::principal_axis: return "major axis of the ellipse of inertia (thesis §2.4)";
    case LengthDefinition::parallel_principal_axis: return "boundary projected on the principal axis (thesis eq. 2.21-2.22)";
    case LengthDefinition::longest_chord: return "longest chord between boundary pixels";
    case LengthDefinition::longest_centroid_chord: return "longest boundary chord through the centroid";
    case LengthDefinition::rotating_calipers: return "Feret diameter";
    case LengthDefinition::bounding_box: return "longer side of the axis-aligned box";
    case LengthDefinition::minimum_bounding_box: return "longer side of the minimum-area rectangle";
  }
  return "unknown";
}

const std::vector<LengthDefinition>& all_length_definitions() {
  static const std::vector<LengthDefinition> all{
      LengthDefinition::principal_axis,         LengthDefinition::parallel_principal_axis,
      LengthDefinition::longest_chord,          LengthDefinition::longest_centroid_chord,
      LengthDefinition::rotating_calipers,      LengthDefinition::bounding_box,
      LengthDefinition::minimum_bounding_box,
  };
  return all;
}

LengthDefinition parse_length_definition(const std::string& name) {
  std::string accepted;
  for (LengthDefinition d : all_length_definitions()) {
    if (name == to_string(d)) return d;
    accepted += accepted.empty() ? "" : ", ";
    accepted += to_string(d);
  }
  throw std::invalid_argument("unknown length definition '" + name + "' (accepted: " + accepted + ")");
}

}  // namespace rice
