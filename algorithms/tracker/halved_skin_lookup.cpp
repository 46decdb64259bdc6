// The brick tables of skin bits, and the row loop over each format's layout.
#include "algorithms/tracker/halved_skin_lookup.hpp"

#include "algorithms/tracker/halved_skin_rows.hpp"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace handgrid::tracker {
namespace {

// Skin bits of every colour (c0, c1, c2), by brick (halved_skin_rows.hpp).
struct ColourTable {
  std::vector<std::uint64_t> bricks = std::vector<std::uint64_t>(kColourBrickCount, 0);

  void add(std::uint8_t c0, std::uint8_t c1, std::uint8_t c2, bool skin) {
    if (skin) bricks[colour_brick(c0, c1, c2)] |= std::uint64_t{1} << brick_bit(c0, c1, c2);
  }
};

ColourTable bgr_table(const SkinLookup& colours, bool& gate_holds) {
  ColourTable table;
  gate_holds = true;
  for (int b = 0; b < 256; ++b) {
    for (int g = 0; g < 256; ++g) {
      for (int r = 0; r < 256; ++r) {
        const auto b8 = static_cast<std::uint8_t>(b), g8 = static_cast<std::uint8_t>(g),
                   r8 = static_cast<std::uint8_t>(r);
        const bool skin = colours.is_skin(b8, g8, r8);
        if (skin && !red_chroma_gate(b8, g8, r8)) gate_holds = false;
        table.add(b8, g8, r8, skin);
      }
    }
  }
  return table;
}

// Every (Y, U, V) through cv::COLOR_YUV2BGR_YUYV, one V at a time: a 256 (U) x 512 image of
// pixel pairs Y Y sharing U and V.
ColourTable yuv_table(const SkinLookup& colours) {
  ColourTable table;
  cv::Mat yuyv(256, 512, CV_8UC2), bgr;
  for (int v = 0; v < 256; ++v) {
    for (int u = 0; u < 256; ++u) {
      std::uint8_t* row = yuyv.ptr<std::uint8_t>(u);
      for (int y = 0; y < 256; ++y) {
        row[4 * y] = row[4 * y + 2] = static_cast<std::uint8_t>(y);
        row[4 * y + 1] = static_cast<std::uint8_t>(u);
        row[4 * y + 3] = static_cast<std::uint8_t>(v);
      }
    }
    cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
    for (int u = 0; u < 256; ++u) {
      const std::uint8_t* row = bgr.ptr<std::uint8_t>(u);
      for (int y = 0; y < 256; ++y) {
        const std::uint8_t* p = row + 6 * y;
        table.add(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(u),
                  static_cast<std::uint8_t>(v), colours.is_skin(p[0], p[1], p[2]));
      }
    }
  }
  return table;
}

// Asks the caches for `bytes` bytes at `first`, one request per 64-byte line. The rows read the
// frame in two (BGR, YUYV) or four (I420) streams that restart at every output row, which the
// hardware prefetcher follows late: requesting the next output row's input while this one is
// computed took a third off the YUYV rows' time on frames streamed from memory.
void prefetch(const std::uint8_t* first, std::size_t bytes) {
  constexpr std::size_t kLine_bytes = 64;
  for (std::size_t at = 0; at < bytes; at += kLine_bytes) __builtin_prefetch(first + at);
}

}  // namespace

HalvedSkinLookup::HalvedSkinLookup(const SkinLookup& colours)
    : bgr_bricks_(bgr_table(colours, bgr_red_chroma_gate_).bricks),
      yuv_bricks_(yuv_table(colours).bricks),
      bgr_row_(skin_row_bgr),
      yuyv_row_(skin_row_yuyv),
      i420_row_(skin_row_i420),
      yuyv_unhalved_row_(scalar::skin_row_yuyv_unhalved),
      i420_unhalved_row_(scalar::skin_row_i420_unhalved),
      bgr_row_variant_(skin_row_variant()),
      yuv_row_variant_(skin_row_variant()) {
#if defined(__x86_64__)
  if (avx2::available()) {
    bgr_row_ = avx2::skin_row_bgr;
    yuyv_row_ = avx2::skin_row_yuyv;
    i420_row_ = avx2::skin_row_i420;
    yuyv_unhalved_row_ = avx2::skin_row_yuyv_unhalved;
    i420_unhalved_row_ = avx2::skin_row_i420_unhalved;
    bgr_row_variant_ = yuv_row_variant_ = "avx2";
    if (avx512::available()) {
      bgr_row_ = avx512::skin_row_bgr;
      bgr_row_variant_ = "avx512";
    }
  } else if (ssse3::available()) {
    bgr_row_ = ssse3::skin_row_bgr;
    bgr_row_variant_ = "ssse3";
  }
#endif
}

void HalvedSkinLookup::mask_half(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const {
  const cv::Size picture = picture_size(image, format);
  if (!has_layout(image, format) || picture.width % 2 != 0 || picture.height % 2 != 0) {
    throw std::invalid_argument("skin lookup: the image does not have the layout of its format");
  }
  mask.create(picture.height / 2, picture.width / 2, CV_8U);
  const int width = mask.cols;
  const SkinCells bgr{bgr_bricks_.data(), bgr_red_chroma_gate_};
  const SkinCells yuv{yuv_bricks_.data()};
  const std::uint8_t* y_plane = image.ptr<std::uint8_t>(0);
  const std::size_t luma = static_cast<std::size_t>(picture.width) * picture.height;
  for (int y = 0; y < mask.rows; ++y) {
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    if (y + 1 < mask.rows) {
      if (format == ImageFormat::i420) {
        const std::size_t next = static_cast<std::size_t>(y + 1) * width;
        prefetch(y_plane + 4 * next, 2 * static_cast<std::size_t>(picture.width));
        prefetch(y_plane + luma + next, static_cast<std::size_t>(width));
        prefetch(y_plane + luma + luma / 4 + next, static_cast<std::size_t>(width));
      } else {
        prefetch(image.ptr<std::uint8_t>(2 * y + 2), image.step[0]);
        prefetch(image.ptr<std::uint8_t>(2 * y + 3), image.step[0]);
      }
    }
    switch (format) {
      case ImageFormat::bgr:
        bgr_row_(image.ptr<std::uint8_t>(2 * y), image.ptr<std::uint8_t>(2 * y + 1), width, bgr,
                 out);
        break;
      case ImageFormat::yuyv:
        yuyv_row_(image.ptr<std::uint8_t>(2 * y), image.ptr<std::uint8_t>(2 * y + 1), width, yuv,
                  out);
        break;
      case ImageFormat::i420: {
        const std::uint8_t* u = y_plane + luma + static_cast<std::size_t>(y) * width;
        const std::uint8_t* v = u + luma / 4;
        i420_row_(y_plane + static_cast<std::size_t>(2 * y) * picture.width,
                  y_plane + static_cast<std::size_t>(2 * y + 1) * picture.width, u, v, width, yuv,
                  out);
        break;
      }
    }
  }
}

void HalvedSkinLookup::mask_yuv(const cv::Mat& image, ImageFormat format, cv::Mat& mask) const {
  if (format == ImageFormat::bgr || !has_layout(image, format)) {
    throw std::invalid_argument("skin lookup: mask_yuv takes a YUYV or I420 image");
  }
  const cv::Size picture = picture_size(image, format);
  mask.create(picture, CV_8U);
  const SkinCells yuv{yuv_bricks_.data()};
  const std::uint8_t* y_plane = image.ptr<std::uint8_t>(0);
  const std::size_t luma = static_cast<std::size_t>(picture.width) * picture.height;
  for (int row = 0; row < picture.height; ++row) {
    std::uint8_t* out = mask.ptr<std::uint8_t>(row);
    if (format == ImageFormat::yuyv) {
      yuyv_unhalved_row_(image.ptr<std::uint8_t>(row), picture.width, yuv, out);
      continue;
    }
    const std::uint8_t* u =
        y_plane + luma + static_cast<std::size_t>(row / 2) * (picture.width / 2);
    i420_unhalved_row_(y_plane + static_cast<std::size_t>(row) * picture.width, u, u + luma / 4,
                       picture.width, yuv, out);
  }
}

}  // namespace handgrid::tracker
