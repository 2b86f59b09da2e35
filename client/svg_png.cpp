#include "svg_png.hpp"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <stdexcept>

#include "unique_handle.hpp"

namespace scree::client {

namespace {

using Handle = UniqueHandle<RsvgHandle, g_object_unref>;
using Surface = UniqueHandle<cairo_surface_t, cairo_surface_destroy>;
using Cairo = UniqueHandle<cairo_t, cairo_destroy>;
using Error = UniqueHandle<GError, g_error_free>;

// cairo's image surfaces are limited to 32767 pixels a side.
constexpr double kMaxSidePx = 32767.0;

std::string message_of(GError* raw) {
  const Error error(raw);
  return error ? error->message : "unknown error";
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("PNG output: ") + what + ": " + cairo_status_to_string(status));
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string svg_to_png(std::string_view svg, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("PNG scale must be a positive number");
  GError* error = nullptr;
  const Handle handle(rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) throw std::runtime_error("the plot's SVG does not parse: " + message_of(error));
  double width = 0.0, height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height) || !(width > 0.0) || !(height > 0.0))
    throw std::runtime_error("the plot's SVG has no width and height in absolute units");
  const double width_px = std::ceil(width * scale), height_px = std::ceil(height * scale);
  if (width_px > kMaxSidePx || height_px > kMaxSidePx)
    throw std::runtime_error("the PNG would be " + std::to_string(static_cast<long long>(width_px)) + " x " +
                             std::to_string(static_cast<long long>(height_px)) + " pixels, more than 32767 a side");

  const Surface surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width_px), static_cast<int>(height_px)));
  check(cairo_surface_status(surface.get()), "image surface");
  const Cairo cr(cairo_create(surface.get()));
  check(cairo_status(cr.get()), "drawing context");
  // White paper under whatever the SVG leaves transparent; RGB24 has no alpha to keep.
  cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr.get());
  cairo_scale(cr.get(), scale, scale);
  const RsvgRectangle viewport{0.0, 0.0, width, height};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error))
    throw std::runtime_error("the plot's SVG does not render: " + message_of(error));
  check(cairo_status(cr.get()), "drawing");
  cairo_surface_flush(surface.get());

  std::string png;
  check(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &png), "encoding");
  return png;
}

}  // namespace scree::client
