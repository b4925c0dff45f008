#pragma once

#include <gst/base/gstbasetransform.h>

G_BEGIN_DECLS
#define GST_TYPE_RICE_PUBLISH (gst_rice_publish_get_type())
G_DECLARE_FINAL_TYPE(GstRicePublish, gst_rice_publish, GST, RICE_PUBLISH, GstBaseTransform)
GST_ELEMENT_REGISTER_DECLARE(ricepublish);
G_END_DECLS
