#include "api/render_raster.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>

#include "api/errors.hpp"

namespace rollres::api::raster {
namespace {

constexpr double kPointsPerPixel = 0.75;  // CSS: 96 px per inch, 72 pt per inch

// cairo's write callback: appends to the std::string behind `closure`. No exception crosses C.
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  } catch (...) {
    return CAIRO_STATUS_NO_MEMORY;
  }
}

struct Document {
  std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle{nullptr, g_object_unref};
  double width = 0, height = 0;
};

Document load(const std::string& svg) {
  GError* error = nullptr;
  Document d;
  d.handle.reset(rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!d.handle) {
    const std::string why = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    throw ApiError(ErrorCode::internal, "the plot could not be rendered: " + why);
  }
  if (!rsvg_handle_get_intrinsic_size_in_pixels(d.handle.get(), &d.width, &d.height) || !(d.width > 0 && d.height > 0))
    throw ApiError(ErrorCode::internal, "the plot has no size to render");
  return d;
}

void draw(const Document& d, cairo_surface_t* surface, double scale) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  const RsvgRectangle viewport{0, 0, d.width, d.height};
  GError* error = nullptr;
  const bool ok = rsvg_handle_render_document(d.handle.get(), cr, &viewport, &error);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  std::string why = error ? error->message : cairo_status_to_string(status);
  if (error) g_error_free(error);
  if (!ok || status != CAIRO_STATUS_SUCCESS) throw ApiError(ErrorCode::internal, "the plot could not be rendered: " + why);
}

}  // namespace

std::string png_from_svg(const std::string& svg, double scale) {
  const Document d = load(svg);
  const int w = static_cast<int>(std::ceil(d.width * scale)), h = static_cast<int>(std::ceil(d.height * scale));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  std::string out;
  try {
    draw(d, surface, scale);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append, &out);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw ApiError(ErrorCode::internal, std::string("the PNG could not be written: ") + cairo_status_to_string(status));
  return out;
}

std::string pdf_from_svg(const std::string& svg) {
  const Document d = load(svg);
  std::string out;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append, &out, d.width * kPointsPerPixel, d.height * kPointsPerPixel);
  try {
    draw(d, surface, kPointsPerPixel);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw ApiError(ErrorCode::internal, std::string("the PDF could not be written: ") + cairo_status_to_string(status));
  return out;
}

}  // namespace rollres::api::raster
