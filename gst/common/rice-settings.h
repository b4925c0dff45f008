/* The instance data of every rice element, as in gst-plugins-rs: a Settings
 * struct holds the property values, written by set_property under
 * GST_OBJECT_LOCK and read by the streaming thread through a copy taken once
 * per frame (or once in start(), for properties that cannot change while
 * running); a State struct holds what one stream builds up, created in
 * start() and freed in stop() (a std::unique_ptr member, null outside a
 * stream).
 *
 * GObject allocates an instance as zeroed C memory, so instance_init
 * constructs these C++ members and finalize destroys them:
 *   rice_members_construct(&self->settings, &self->state);
 *   rice_members_destroy(&self->settings, &self->state); */
#pragma once

#include <gst/gst.h>

#include <new>

template <typename... Members>
void rice_members_construct(Members*... members) {
  (new (members) Members(), ...);
}

template <typename... Members>
void rice_members_destroy(Members*... members) {
  (members->~Members(), ...);
}

/* A copy of settings (a member of element), taken under the element's lock. */
template <typename Settings>
Settings rice_settings_copy(gpointer element, const Settings& settings) {
  GST_OBJECT_LOCK(element);
  Settings copy = settings;
  GST_OBJECT_UNLOCK(element);
  return copy;
}
