#include "png_writer.hpp"

#include <png.h>

#include <cstdio>
#include <vector>

bool writePngRgba(const char* path, int width, int height, const unsigned char* pixels) {
  FILE* file = std::fopen(path, "wb");
  if (!file) {
    std::perror(path);
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool ok = false;
  if (info && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    std::vector<png_const_bytep> rows(static_cast<size_t>(height));
    const size_t stride = static_cast<size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
      rows[static_cast<size_t>(y)] = pixels + static_cast<size_t>(height - 1 - y) * stride;
    png_set_rows(png, info, const_cast<png_bytepp>(rows.data()));
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    ok = true;
  }
  if (!ok) std::fprintf(stderr, "%s: cannot write the PNG\n", path);
  png_destroy_write_struct(&png, info ? &info : nullptr);
  return std::fclose(file) == 0 && ok;
}
