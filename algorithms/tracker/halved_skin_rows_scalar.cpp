// The reference definition of the fused halving and lookup rows, one output pixel at a time.
#include "algorithms/tracker/halved_skin_rows.hpp"

namespace handgrid::tracker::scalar {

void skin_row_bgr(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                  const SkinCells& table, std::uint8_t* mask) {
  for (int x = 0; x < width; ++x, top += 6, bottom += 6) {
    std::uint8_t c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = rounded_mean(top[k], bottom[k], top[k + 3], bottom[k + 3]);
    }
    mask[x] = skin_of(table, c[0], c[1], c[2]);
  }
}

void skin_row_yuyv(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                   const SkinCells& table, std::uint8_t* mask) {
  for (int x = 0; x < width; ++x, top += 4, bottom += 4) {
    const std::uint8_t y = rounded_mean(top[0], bottom[0], top[2], bottom[2]);
    const std::uint8_t u = rounded_mean(top[1], bottom[1]), v = rounded_mean(top[3], bottom[3]);
    mask[x] = skin_of(table, y, u, v);
  }
}

void skin_row_i420(const std::uint8_t* y_top, const std::uint8_t* y_bottom, const std::uint8_t* u,
                   const std::uint8_t* v, int width, const SkinCells& table, std::uint8_t* mask) {
  for (int x = 0; x < width; ++x) {
    const std::uint8_t y =
        rounded_mean(y_top[2 * x], y_bottom[2 * x], y_top[2 * x + 1], y_bottom[2 * x + 1]);
    mask[x] = skin_of(table, y, u[x], v[x]);
  }
}

void skin_row_yuyv_unhalved(const std::uint8_t* row, int width, const SkinCells& table,
                            std::uint8_t* mask) {
  for (int x = 0; x + 1 < width; x += 2, row += 4) {
    mask[x] = skin_of(table, row[0], row[1], row[3]);
    mask[x + 1] = skin_of(table, row[2], row[1], row[3]);
  }
}

void skin_row_i420_unhalved(const std::uint8_t* y, const std::uint8_t* u, const std::uint8_t* v,
                            int width, const SkinCells& table, std::uint8_t* mask) {
  for (int x = 0; x < width; ++x) mask[x] = skin_of(table, y[x], u[x / 2], v[x / 2]);
}

}  // namespace handgrid::tracker::scalar
