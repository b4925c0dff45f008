// The seven length definitions of thesis §2.4 / §3.4, by name.
#pragma once

#include <string>
#include <vector>

namespace rice {

enum class LengthDefinition {
  principal_axis,           // PRINCIPALAXIS: major axis of the ellipse of inertia (§2.4)
  parallel_principal_axis,  // PARALLELPRINCIPALAXIS: boundary projected on the principal axis (eq. 2.21-2.22)
  longest_chord,            // LONGESTCHORD: longest chord between two boundary pixels
  longest_centroid_chord,   // LONGESTCENTROIDCHORD: longest boundary chord through the centroid
  rotating_calipers,        // ROTATINGCALIPERS: Feret diameter, widest caliper opening
  bounding_box,             // BOUNDINGBOX: longer side of the axis-aligned bounding box
  minimum_bounding_box,     // MINIMUMBOUNDINGBOX: longer side of the minimum-area enclosing rectangle
};

// The hyphenated name, e.g. "parallel-principal-axis" (the ricelength property's nick).
const char* to_string(LengthDefinition definition);

// The thesis's name, e.g. "PARALLELPRINCIPALAXIS".
const char* thesis_name(LengthDefinition definition);

// What the definition measures, in a few words (the element's enum descriptions).
const char* summary(LengthDefinition definition);

// Parses a hyphenated name (as to_string gives). Throws std::invalid_argument
// naming the accepted values for anything else.
LengthDefinition parse_length_definition(const std::string& name);

// All seven, in the order of thesis §3.4.
const std::vector<LengthDefinition>& all_length_definitions();

}  // namespace rice
