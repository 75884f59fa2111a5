#include "render/png_image.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

namespace brittle {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * image.height * 3)
    throw RunFailure("PNG " + path + ": image has no pixels or the wrong number of bytes");
  PendingFile pending(path);
  {
    FilePtr file(std::fopen(pending.temp_path().c_str(), "wb"));
    if (!file) throw RunFailure("cannot create " + pending.temp_path());
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, &info);
      throw RunFailure("libpng: out of memory writing " + path);
    }
    // libpng reports errors by longjmp; nothing with a destructor is created between here and
    // the end of the block except what is already owned above.
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw RunFailure("libpng: cannot write " + path);
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 9);
    png_write_info(png, info);
    for (int row = 0; row < image.height; ++row)
      png_write_row(png, const_cast<png_bytep>(image.pixels.data() + size_t(row) * image.width * 3));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.get()) != 0) throw RunFailure("cannot write " + pending.temp_path() + " (disk full?)");
  }
  pending.commit();
}

RgbImage read_png(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw RunFailure("cannot open " + path);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RunFailure("libpng: out of memory reading " + path);
  }
  // Allocated before setjmp so that nothing non-volatile in this frame changes after it.
  const auto image = std::make_unique<RgbImage>();
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RunFailure("libpng: cannot read " + path);
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int colour = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  bool ok = colour == PNG_COLOR_TYPE_RGB && depth == 8;
  if (ok) {
    *image = RgbImage(int(width), int(height));
    for (png_uint_32 row = 0; row < height; ++row) png_read_row(png, image->pixels.data() + size_t(row) * width * 3, nullptr);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw RunFailure(path + ": not an 8-bit RGB PNG");
  return std::move(*image);
}

}  // namespace brittle
