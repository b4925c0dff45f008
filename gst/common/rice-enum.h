/* GEnum types built from the library's own tables of names, so that a
 * method's name is kept once (in lib/) and the element's enum follows it:
 * nick = the library's name, value name = "<THESIS NAME>: <summary>". */
#pragma once

#include <glib-object.h>

#include <string>
#include <vector>

/* Registers type_name once, with one value per entry of values (in order);
 * the GEnumValue table lives as long as the process, as GLib requires. */
template <typename E>
GType rice_enum_register(const char* type_name, const std::vector<E>& values, const char* (*nick)(E),
                         const char* (*thesis_name)(E), const char* (*summary)(E)) {
  auto* table = new GEnumValue[values.size() + 1];
  for (size_t i = 0; i < values.size(); ++i) {
    const std::string name = std::string(thesis_name(values[i])) + ": " + summary(values[i]);
    table[i] = {static_cast<gint>(values[i]), g_strdup(name.c_str()), g_strdup(nick(values[i]))};
  }
  table[values.size()] = {0, nullptr, nullptr};
  return g_enum_register_static(type_name, table);
}
